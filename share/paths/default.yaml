# Taught paths of the default world (share/worlds/default.yaml). They form a
# strongly connected visual memory: the end pose of each path is exactly the
# start pose of the next one (P0 -> P1 -> P2 -> P0). Corners are rounded with
# arcs of `turn_radius`; every path stays at least 0.7 m from the walls' faces.
# Format: share/paths/README.md.
paths:
  # Room A -> corridor (eastbound lane y = 3.8) -> room B, ends heading north.
  - name: P0
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[2.0, 1.3], [3.4, 1.3], [3.4, 3.8], [9.5, 3.8], [9.5, 6.0]]
  # Loop in room B, back through the corridor (westbound lane y = 4.2) into room A.
  - name: P1
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[9.5, 6.0], [9.5, 7.0], [11.2, 7.0], [11.2, 2.0], [8.0, 2.0], [8.0, 4.2], [3.0, 4.2]]
  # U-turn in room A back to the start of P0 (heading east).
  - name: P2
    speed: 0.2
    turn_radius: 0.7
    waypoints: [[3.0, 4.2], [1.0, 4.2], [1.0, 1.3], [2.0, 1.3]]
