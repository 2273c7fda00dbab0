# Taught paths of the lab and store (share/worlds/lab.yaml). They form a
# strongly connected visual memory: the end pose of each path is exactly the
# start pose of the next one (P0 -> P1 -> P2 -> P3 -> P0). The main aisle is
# taught in both directions: eastbound lane y = 7.4 (P0), westbound lane
# y = 7.8 (P1, P2, P3), 0.4 m apart. The two storage aisles driven (aisle 1,
# x = 5.5, northbound in P0; aisle 2, x = 9.1, southbound in P3) look alike:
# rows A, B and C carry the same loads. Every path stays at least 0.8 m from
# wall faces, shelving, columns, machines and pallets. Format: share/paths/README.md.
paths:
  # Storage aisle 1 northbound -> main aisle eastbound -> into goods-in.
  - name: P0
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[5.5, 3.0], [5.5, 7.4], [21.0, 7.4], [21.0, 3.0]]
  # Goods-in: past the roller shutter and round the two pallets, main aisle westbound.
  - name: P1
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[21.0, 3.0], [21.0, 1.3], [24.8, 1.3], [24.8, 7.8], [16.0, 7.8]]
  # Main aisle westbound -> a loop round the workbench island in the lab -> main aisle westbound.
  - name: P2
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[16.0, 7.8], [14.5, 7.8], [14.5, 13.1], [8.0, 13.1], [8.0, 10.1], [12.9, 10.1], [12.9, 7.8], [10.0, 7.8]]
  # Main aisle westbound -> storage aisle 2 southbound -> cross aisle westbound -> aisle 1 to the start of P0.
  - name: P3
    speed: 0.2
    turn_radius: 0.8
    waypoints: [[10.0, 7.8], [9.1, 7.8], [9.1, 1.0], [5.5, 1.0], [5.5, 3.0]]
