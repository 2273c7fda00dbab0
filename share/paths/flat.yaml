# Taught paths of the flat (share/worlds/flat.yaml). They form a strongly
# connected visual memory: the end pose of each path is exactly the start pose
# of the next one (P0 -> P1 -> P2 -> P3 -> P0). The hallway is taught in both
# directions: eastbound lane y = 5.175 (P0, P2), westbound lane y = 5.575 (P1,
# P2), 0.4 m apart, each 0.525 m from a wall face. Every doorway (0.85 m
# between its linings) is crossed straight on its centre line: the arcs of
# 0.5 m end or begin beyond the linings. Elsewhere every path stays at least
# 0.5 m from wall faces and furniture (rugs included: they are boxes).
# Format: share/paths/README.md.
paths:
  # Living room: round the sofa, rug and coffee table -> living room door ->
  # hallway eastbound -> kitchen door.
  - name: P0
    speed: 0.2
    turn_radius: 0.5
    waypoints: [[1.0, 3.0], [1.0, 0.75], [5.5, 0.75], [5.5, 5.175], [8.6, 5.175], [8.6, 3.9]]
  # Kitchen: round the dining table -> kitchen door -> hallway westbound -> bedroom door.
  - name: P1
    speed: 0.2
    turn_radius: 0.5
    waypoints: [[8.6, 3.9], [8.6, 0.75], [11.2, 0.75], [11.2, 3.75], [8.6, 3.75], [8.6, 5.575], [2.9, 5.575], [2.9, 6.6]]
  # Bedroom loop (between the bed and the wardrobe) -> hallway eastbound -> study
  # loop -> hallway westbound -> living room door.
  - name: P2
    speed: 0.2
    turn_radius: 0.5
    waypoints: [[2.9, 6.6], [2.9, 8.9], [3.95, 8.9], [3.95, 7.3], [2.9, 7.3], [2.9, 5.175], [7.3, 5.175], [7.3, 8.9], [8.35, 8.9], [8.35, 7.3], [7.3, 7.3], [7.3, 5.575], [5.5, 5.575], [5.5, 4.2]]
  # Living room: from the door along the TV side of the room to the start of P0.
  - name: P3
    speed: 0.2
    turn_radius: 0.5
    waypoints: [[5.5, 4.2], [5.5, 3.55], [1.0, 3.55], [1.0, 3.0]]
