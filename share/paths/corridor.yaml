# Taught paths of the institutional corridor (share/worlds/corridor.yaml). They
# form a strongly connected visual memory: the end pose of each path is exactly
# the start pose of the next one (P0 -> P1 -> P2 -> P3 -> P0). The corridor is
# taught in both directions: eastbound lane y = 0.9 (P0, P1), westbound lane
# y = 1.3 (P1, P2, P3), 0.4 m apart, both 0.85 m from the wall faces; the
# robot turns round in the lobbies (arcs of 0.7 m). Every path stays at least
# 0.75 m from wall faces, the fire door and the furniture.
# Format: share/paths/README.md.
paths:
  # Eastbound lane, the first half of the corridor (12 m, 3 identical doors a side).
  - name: P0
    speed: 0.2
    turn_radius: 0.7
    waypoints: [[1.0, 0.9], [13.0, 0.9]]
  # Eastbound through the fire door, round the east lobby, westbound to x = 26.
  - name: P1
    speed: 0.2
    turn_radius: 0.7
    waypoints: [[13.0, 0.9], [33.0, 0.9], [33.0, 2.8], [31.0, 2.8], [31.0, 1.3], [26.0, 1.3]]
  # Westbound lane, back through the fire door to x = 4.
  - name: P2
    speed: 0.2
    turn_radius: 0.7
    waypoints: [[26.0, 1.3], [4.0, 1.3]]
  # Westbound into the west lobby, round it, eastbound to the start of P0.
  - name: P3
    speed: 0.2
    turn_radius: 0.7
    waypoints: [[4.0, 1.3], [-3.5, 1.3], [-3.5, -0.6], [-1.0, -0.6], [-1.0, 0.9], [1.0, 0.9]]
