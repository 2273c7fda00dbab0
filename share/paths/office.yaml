# Taught paths of the office floor (share/worlds/office.yaml). They form a
# strongly connected visual memory: the end pose of each path is exactly the
# start pose of the next one (P0 -> P1 -> P2 -> P3 -> P0). The corridor is taught
# in both directions: eastbound lane y = 5.9 (P0), westbound lane y = 6.3 (P1,
# P2, P3), 0.4 m apart. Door openings are crossed on their centre line, both
# ways (P0 and P3 through door A at x = 7, P0 and P1 through door C at x = 17,
# P2 twice through door B at x = 12). Every path stays at least 0.8 m from wall
# faces, door jambs and furniture. Format: share/paths/README.md.
paths:
  # Room A -> door A -> corridor eastbound -> door C -> into the dim room C.
  - name: P0
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[2.0, 2.0], [7.0, 2.0], [7.0, 5.9], [17.0, 5.9], [17.0, 3.0]]
  # Loop in room C round the sorting table, out through door C, corridor westbound.
  - name: P1
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[17.0, 3.0], [17.0, 1.4], [22.5, 1.4], [22.5, 3.6], [17.0, 3.6], [17.0, 6.3], [14.0, 6.3]]
  # Corridor westbound -> door B -> loop round the meeting table -> door B -> corridor westbound.
  - name: P2
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[14.0, 6.3], [12.0, 6.3], [12.0, 10.9], [7.4, 10.9], [7.4, 8.4], [12.0, 8.4], [12.0, 6.3], [9.5, 6.3]]
  # Corridor westbound -> door A -> round room A back to the start of P0 (heading east).
  - name: P3
    speed: 0.2
    turn_radius: 0.6
    waypoints: [[9.5, 6.3], [7.0, 6.3], [7.0, 3.2], [1.2, 3.2], [1.2, 2.0], [2.0, 2.0]]
