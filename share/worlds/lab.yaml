# A light-industrial lab and store, 26 m x 15 m (x in [0, 26], y in [0, 15]),
# 4.8 m high, one hall:
#   store (south-west, x 0-15, y 0-6): four rows of back-to-back shelving (rows
#     A-D, running north-south, 1.2 m deep, 4 m long) and wall shelving, with
#     2.4 m aisles between them and a 1.8 m cross aisle along the south wall;
#     rows A, B and C are IDENTICAL (the same loads in the same bays), so aisles
#     1 (x 4.3-6.7) and 2 (x 7.9-10.3) look alike;
#   main aisle (y 6-9, x 0-26): open floor, steel columns on its north edge
#     (x = 3.5, 10.5, 17.5, 24.5) with banded guards, the same door with the same
#     exit sign at both ends;
#   lab (north, y 9-15): two IDENTICAL CNC machining centres, a lathe, a tool
#     cabinet, three identical electrical cabinets, a workbench island, a lab
#     bench, a robot cell and a fume cupboard;
#   goods-in (south-east, x 16-26, y 0-6): a roller shutter, two identical
#     pallets of cartons, a stretch-wrapped pallet, a packing table.
# Plain painted walls (6 grey levels) with a grey dado, a power-floated concrete
# floor of low contrast, a profiled steel roof deck, high-bay lights at 4.4 m in
# a 6.5 m x 4.5 m grid. Signs are few and small. Walls are 0.2 m thick, centred
# on the segments below (faces 0.1 m from the lines).
# See share/worlds/README.md, "Realistic interiors". Taught paths: share/paths/lab.yaml.
name: lab and store
ambient: 0.3
spawn: {x: 5.5, y: 3.0, yaw_deg: 90}

textures:
  # Walls: matt white emulsion on blockwork (6 levels, blobs of ~1 m), a grey dado.
  paint:    {generator: noise, seed: 301, size: [1024, 512], color_a: [226, 226, 221], color_b: [220, 220, 215], scale: 2.0}
  dado:     {generator: solid, size: [16, 16], color_a: [172, 176, 178]}
  # Power-floated concrete: 12 levels, a fine grain of 2-13 mm (sand, pores).
  concrete: {generator: noise, seed: 302, size: [1024, 1024], color_a: [160, 158, 152], color_b: [148, 146, 140], scale: 0.1}
  # Profiled steel roof deck: soft bands 12 levels apart, 0.3 m pitch.
  deck:     {generator: checker, size: [8, 32], cells: 16, color_a: [212, 214, 216], color_b: [200, 202, 204]}
  # Shelving: blue uprights, orange beams; loads: kraft cartons (a grid of
  # 0.48 m x 0.35 m cartons, 9 levels between neighbours), binders (spines of
  # 5 cm, 39 levels), blue plastic bins (0.4 m x 0.35 m, 12 levels).
  upright:  {generator: solid, size: [16, 16], color_a: [40, 84, 150]}
  beam:     {generator: solid, size: [16, 16], color_a: [226, 110, 30]}
  cartons:  {generator: checker, size: [256, 256], cells: 8, color_a: [176, 142, 100], color_b: [166, 133, 93]}
  binders:  {generator: wood, seed: 303, size: [512, 512], color_a: [140, 122, 104], color_b: [90, 84, 86], scale: 0.25}
  bins:     {generator: checker, size: [128, 128], cells: 4, color_a: [60, 92, 160], color_b: [50, 80, 144]}
  # Columns and guards: grey steel; guards banded yellow/black (16 bands of 12.5 cm per 2 m).
  column:   {generator: solid, size: [16, 16], color_a: [120, 126, 134]}
  hazard:   {generator: checker, size: [8, 64], cells: 16, color_a: [232, 190, 40], color_b: [40, 40, 40]}
  # Machines: light grey and green-grey hammer paint (6 levels), dark glass,
  # control panels, dark plinths; a red tool cabinet, an orange robot.
  machine:  {generator: noise, seed: 304, size: [512, 512], color_a: [204, 206, 200], color_b: [198, 200, 194], scale: 1.0}
  machine_g: {generator: noise, seed: 305, size: [512, 512], color_a: [136, 156, 142], color_b: [130, 150, 136], scale: 1.0}
  glass:    {generator: noise, seed: 306, size: [256, 256], color_a: [74, 82, 88], color_b: [56, 62, 68], scale: 1.0}
  panel:    {generator: shapes, seed: 307, size: [128, 160], color_a: [120, 122, 130], color_b: [40, 40, 46], scale: 0.3}
  plinth:   {generator: solid, size: [16, 16], color_a: [64, 66, 70]}
  toolcab:  {generator: noise, seed: 308, size: [256, 256], color_a: [168, 44, 38], color_b: [160, 40, 34], scale: 1.0}
  robot:    {generator: noise, seed: 309, size: [256, 256], color_a: [236, 128, 30], color_b: [226, 120, 26], scale: 1.0}
  red:      {generator: solid, size: [16, 16], color_a: [190, 30, 30]}
  # Benches: blue-grey steel, beech worktop edges, drawer fronts (grey, black handles);
  # the lab bench white.
  bench:    {generator: noise, seed: 310, size: [512, 512], color_a: [112, 124, 140], color_b: [106, 118, 134], scale: 1.0}
  labbench: {generator: noise, seed: 311, size: [512, 512], color_a: [222, 222, 218], color_b: [214, 214, 210], scale: 1.0}
  beech:    {generator: wood, seed: 312, size: [512, 64], color_a: [206, 170, 126], color_b: [186, 150, 108], scale: 1.0}
  drawers:  {generator: solid, size: [16, 16], color_a: [128, 138, 152]}
  # Goods-in: wooden pallets, stretch-wrapped cartons, a steel roller shutter
  # (horizontal slats: 44 bands, 12 levels), steel door frames and leaves.
  pallet:   {generator: wood, seed: 313, size: [512, 64], color_a: [190, 160, 118], color_b: [150, 124, 88], scale: 1.0}
  wrap:     {generator: noise, seed: 314, size: [256, 256], color_a: [196, 184, 164], color_b: [180, 168, 150], scale: 0.5}
  shutter:  {generator: checker, size: [22, 88], cells: 44, color_a: [186, 190, 194], color_b: [174, 178, 182]}
  frame:    {generator: solid, size: [16, 16], color_a: [110, 112, 116]}
  door:     {generator: noise, seed: 315, size: [256, 512], color_a: [150, 160, 170], color_b: [144, 154, 164], scale: 1.0}
  handle:   {generator: solid, size: [16, 16], color_a: [40, 40, 42]}
  # Signs: few and small, high contrast, as real ones are.
  exit:     {generator: shapes, seed: 316, size: [256, 100], color_a: [240, 250, 240], color_b: [0, 140, 70], scale: 0.5}
  extsign:  {generator: shapes, seed: 317, size: [128, 128], color_a: [250, 240, 240], color_b: [200, 20, 20], scale: 0.6}
  warning:  {generator: shapes, seed: 318, size: [128, 112], color_a: [250, 210, 20], color_b: [20, 20, 20], scale: 0.6}
  ppe:      {generator: shapes, seed: 319, size: [100, 120], color_a: [240, 240, 250], color_b: [20, 70, 160], scale: 0.6}
  forklift: {generator: shapes, seed: 320, size: [300, 400], color_a: [250, 214, 30], color_b: [20, 20, 20], scale: 0.7}
  notices:  {generator: shapes, seed: 321, size: [512, 384], color_a: [235, 230, 215], color_b: [150, 110, 70]}
  plan:     {generator: shapes, seed: 322, size: [400, 300], color_a: [250, 250, 245], color_b: [60, 60, 80], scale: 0.5}
  sign_a:   {generator: shapes, seed: 323, size: [200, 140], color_a: [245, 245, 245], color_b: [30, 30, 30], scale: 1.2}
  sign_b:   {generator: shapes, seed: 324, size: [200, 140], color_a: [245, 245, 245], color_b: [30, 30, 30], scale: 1.2}
  sign_c:   {generator: shapes, seed: 325, size: [200, 140], color_a: [245, 245, 245], color_b: [30, 30, 30], scale: 1.2}
  sign_d:   {generator: shapes, seed: 326, size: [200, 140], color_a: [245, 245, 245], color_b: [30, 30, 30], scale: 1.2}

defaults: {wall_height: 4.8, wall_thickness: 0.2}

walls:
  - {from: [0, 0], to: [26, 0], texture: paint, tile: [4, 4.8]}     # south
  - {from: [26, 0], to: [26, 15], texture: paint, tile: [4, 4.8]}   # east
  - {from: [26, 15], to: [0, 15], texture: paint, tile: [4, 4.8]}   # north
  - {from: [0, 15], to: [0, 0], texture: paint, tile: [4, 4.8]}     # west

floor: {texture: concrete, tile: 1.0}
ceiling: {texture: deck, tile: [2.0, 2.4], height: 4.8, brightness: 1.2}

posters:
  # row A: beams, west face
  - {texture: beam, center: [3.084, 2.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 2.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 2.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 2.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 4.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 4.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 4.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [3.084, 4.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  # row A: beams, east face
  - {texture: beam, center: [4.316, 2.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 2.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 2.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 2.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 4.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 4.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 4.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [4.316, 4.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: sign_a, center: [3.7, 5.946, 1.95], facing_deg: 90, size: [0.5, 0.35]}   # row A: aisle sign on the north end
  # row B: beams, west face
  - {texture: beam, center: [6.684, 2.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 2.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 2.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 2.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 4.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 4.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 4.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [6.684, 4.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  # row B: beams, east face
  - {texture: beam, center: [7.916, 2.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 2.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 2.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 2.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 4.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 4.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 4.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [7.916, 4.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: sign_b, center: [7.3, 5.946, 1.95], facing_deg: 90, size: [0.5, 0.35]}   # row B: aisle sign on the north end
  # row C: beams, west face
  - {texture: beam, center: [10.284, 2.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 2.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 2.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 2.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 4.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 4.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 4.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [10.284, 4.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  # row C: beams, east face
  - {texture: beam, center: [11.516, 2.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 2.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 2.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 2.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 4.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 4.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 4.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [11.516, 4.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: sign_c, center: [10.9, 5.946, 1.95], facing_deg: 90, size: [0.5, 0.35]}   # row C: aisle sign on the north end
  # row D: beams, west face
  - {texture: beam, center: [13.884, 2.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 2.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 2.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 2.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 4.9, 0.04], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 4.9, 0.74], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 4.9, 1.44], facing_deg: 180, size: [1.92, 0.08]}
  - {texture: beam, center: [13.884, 4.9, 2.14], facing_deg: 180, size: [1.92, 0.08]}
  # row D: beams, east face
  - {texture: beam, center: [15.116, 2.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 2.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 2.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 2.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 4.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 4.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 4.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [15.116, 4.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: sign_d, center: [14.5, 5.946, 1.95], facing_deg: 90, size: [0.5, 0.35]}   # row D: aisle sign on the north end
  # wall shelving: beams
  - {texture: beam, center: [0.716, 2.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 2.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 2.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 2.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 4.9, 0.04], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 4.9, 0.74], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 4.9, 1.44], facing_deg: 0, size: [1.92, 0.08]}
  - {texture: beam, center: [0.716, 4.9, 2.14], facing_deg: 0, size: [1.92, 0.08]}
  # The same 'protective equipment required' sign on two columns (north faces)
  - {texture: ppe, center: [10.5, 9.206, 1.7], facing_deg: 90, size: [0.25, 0.3]}
  - {texture: ppe, center: [17.5, 9.206, 1.7], facing_deg: 90, size: [0.25, 0.3]}
  # CNC machining centre (west): front (window, control panel, plinth, warning sign)
  - {texture: glass, center: [3, 12.895, 1.35], facing_deg: -90, size: [1.1, 0.75]}
  - {texture: panel, center: [4.05, 12.895, 1.45], facing_deg: -90, size: [0.45, 0.6]}
  - {texture: plinth, center: [3.2, 12.895, 0.075], facing_deg: -90, size: [2.4, 0.15]}
  - {texture: warning, center: [2.3, 12.895, 1.95], facing_deg: -90, size: [0.25, 0.22]}
  # CNC machining centre (east), the same machine: front (window, control panel, plinth, warning sign)
  - {texture: glass, center: [22, 12.895, 1.35], facing_deg: -90, size: [1.1, 0.75]}
  - {texture: panel, center: [23.05, 12.895, 1.45], facing_deg: -90, size: [0.45, 0.6]}
  - {texture: plinth, center: [22.2, 12.895, 0.075], facing_deg: -90, size: [2.4, 0.15]}
  - {texture: warning, center: [21.3, 12.895, 1.95], facing_deg: -90, size: [0.25, 0.22]}
  # lathe: chuck guard window, control panel, plinth
  - {texture: glass, center: [5.9, 13.895, 1.15], facing_deg: -90, size: [0.6, 0.4]}
  - {texture: panel, center: [7.4, 13.895, 1.2], facing_deg: -90, size: [0.3, 0.4]}
  - {texture: plinth, center: [6.5, 13.895, 0.075], facing_deg: -90, size: [2.6, 0.15]}
  - {texture: handle, center: [9.5, 14.395, 1], facing_deg: -90, size: [0.03, 0.25]}
  # electrical cabinets: handles and the same high-voltage sign on each
  - {texture: handle, center: [11.3, 14.395, 1.1], facing_deg: -90, size: [0.03, 0.2]}
  - {texture: warning, center: [11, 14.395, 1.6], facing_deg: -90, size: [0.2, 0.18]}
  - {texture: frame, center: [11, 14.397, 1], facing_deg: -90, size: [0.004, 1.96]}
  - {texture: handle, center: [12.1, 14.395, 1.1], facing_deg: -90, size: [0.03, 0.2]}
  - {texture: warning, center: [11.8, 14.395, 1.6], facing_deg: -90, size: [0.2, 0.18]}
  - {texture: frame, center: [11.8, 14.397, 1], facing_deg: -90, size: [0.004, 1.96]}
  - {texture: handle, center: [12.9, 14.395, 1.1], facing_deg: -90, size: [0.03, 0.2]}
  - {texture: warning, center: [12.6, 14.395, 1.6], facing_deg: -90, size: [0.2, 0.18]}
  - {texture: frame, center: [12.6, 14.397, 1], facing_deg: -90, size: [0.004, 1.96]}
  # workbenches: worktop edges and drawer units
  - {texture: beech, center: [11.3, 10.995, 0.875], facing_deg: -90, size: [4, 0.05]}
  - {texture: drawers, center: [9.8, 10.994, 0.45], facing_deg: -90, size: [0.6, 0.7]}
  - {texture: handle, center: [9.8, 10.992, 0.74], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 10.992, 0.58], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 10.992, 0.4], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 10.992, 0.18], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: drawers, center: [12.8, 10.994, 0.45], facing_deg: -90, size: [0.6, 0.7]}
  - {texture: handle, center: [12.8, 10.992, 0.74], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 10.992, 0.58], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 10.992, 0.4], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 10.992, 0.18], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: beech, center: [11.3, 12.205, 0.875], facing_deg: 90, size: [4, 0.05]}
  - {texture: drawers, center: [9.8, 12.206, 0.45], facing_deg: 90, size: [0.6, 0.7]}
  - {texture: handle, center: [9.8, 12.208, 0.74], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 12.208, 0.58], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 12.208, 0.4], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [9.8, 12.208, 0.18], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: drawers, center: [12.8, 12.206, 0.45], facing_deg: 90, size: [0.6, 0.7]}
  - {texture: handle, center: [12.8, 12.208, 0.74], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 12.208, 0.58], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 12.208, 0.4], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: handle, center: [12.8, 12.208, 0.18], facing_deg: 90, size: [0.3, 0.02]}
  - {texture: drawers, center: [16.4, 14.144, 0.45], facing_deg: -90, size: [0.6, 0.7]}
  - {texture: handle, center: [16.4, 14.142, 0.74], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [16.4, 14.142, 0.58], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [16.4, 14.142, 0.4], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [16.4, 14.142, 0.18], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: drawers, center: [18.8, 14.144, 0.45], facing_deg: -90, size: [0.6, 0.7]}
  - {texture: handle, center: [18.8, 14.142, 0.74], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [18.8, 14.142, 0.58], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [18.8, 14.142, 0.4], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: handle, center: [18.8, 14.142, 0.18], facing_deg: -90, size: [0.3, 0.02]}
  - {texture: glass, center: [24.995, 11.25, 1.35], facing_deg: 180, size: [1.3, 0.7]}   # fume cupboard sash
  - {texture: plinth, center: [24.995, 11.25, 0.45], facing_deg: 180, size: [1.5, 0.9]}   # fume cupboard base cabinet
  - {texture: pallet, center: [22.9, 2.396, 0.075], facing_deg: -90, size: [1.2, 0.15]}
  - {texture: pallet, center: [22.9, 3.404, 0.075], facing_deg: 90, size: [1.2, 0.15]}
  - {texture: pallet, center: [22.296, 2.9, 0.075], facing_deg: 180, size: [1, 0.15]}
  - {texture: pallet, center: [23.504, 2.9, 0.075], facing_deg: 0, size: [1, 0.15]}
  - {texture: pallet, center: [22.9, 4.396, 0.075], facing_deg: -90, size: [1.2, 0.15]}
  - {texture: pallet, center: [22.9, 5.404, 0.075], facing_deg: 90, size: [1.2, 0.15]}
  - {texture: pallet, center: [22.296, 4.9, 0.075], facing_deg: 180, size: [1, 0.15]}
  - {texture: pallet, center: [23.504, 4.9, 0.075], facing_deg: 0, size: [1, 0.15]}
  - {texture: beech, center: [17.5, 1.995, 0.875], facing_deg: -90, size: [2, 0.05]}
  - {texture: beech, center: [17.5, 2.905, 0.875], facing_deg: 90, size: [2, 0.05]}
  # --- Walls ---
  # personnel door (west wall), exit sign above
  - {texture: frame, center: [0.104, 8, 1.08], facing_deg: 0, size: [1.1, 2.16]}
  - {texture: door, center: [0.107, 8, 1.05], facing_deg: 0, size: [1, 2.1]}
  - {texture: handle, center: [0.11, 7.6, 1.05], facing_deg: 0, size: [0.15, 0.03]}
  - {texture: exit, center: [0.104, 8, 2.42], facing_deg: 0, size: [0.4, 0.16]}
  # the same door and exit sign on the east wall
  - {texture: frame, center: [25.896, 8, 1.08], facing_deg: 180, size: [1.1, 2.16]}
  - {texture: door, center: [25.893, 8, 1.05], facing_deg: 180, size: [1, 2.1]}
  - {texture: handle, center: [25.89, 8.4, 1.05], facing_deg: 180, size: [0.15, 0.03]}
  - {texture: exit, center: [25.896, 8, 2.42], facing_deg: 180, size: [0.4, 0.16]}
  # roller shutter (south wall, x 21.5-24.5) in steel guides, with its head box
  - {texture: shutter, center: [23, 0.106, 1.75], facing_deg: 90, size: [3, 3.5]}
  - {texture: frame, center: [21.45, 0.104, 1.8], facing_deg: 90, size: [0.1, 3.6]}
  - {texture: frame, center: [24.55, 0.104, 1.8], facing_deg: 90, size: [0.1, 3.6]}
  - {texture: frame, center: [23, 0.104, 3.8], facing_deg: 90, size: [3.2, 0.4]}
  # fire extinguisher signs (the same sign twice), notice board, evacuation plan, forklift warning
  - {texture: extsign, center: [0.104, 9, 1.9], facing_deg: 0, size: [0.2, 0.2]}
  - {texture: extsign, center: [25.896, 9, 1.9], facing_deg: 180, size: [0.2, 0.2]}
  - {texture: notices, center: [0.105, 11.5, 1.75], facing_deg: 0, size: [1.2, 0.9]}
  - {texture: plan, center: [25.895, 5, 1.6], facing_deg: 180, size: [0.6, 0.45]}
  - {texture: forklift, center: [18.5, 0.105, 1.7], facing_deg: 90, size: [0.6, 0.8]}
  # grey dado, 1.2 m high, round the hall (left out at the doors and the shutter)
  - {texture: dado, center: [10.725, 0.103, 0.6], facing_deg: 90, size: [21.25, 1.2]}
  - {texture: dado, center: [25.275, 0.103, 0.6], facing_deg: 90, size: [1.25, 1.2]}
  - {texture: dado, center: [13, 14.897, 0.6], facing_deg: -90, size: [25.8, 1.2]}
  - {texture: dado, center: [0.103, 3.775, 0.6], facing_deg: 0, size: [7.35, 1.2]}
  - {texture: dado, center: [0.103, 11.725, 0.6], facing_deg: 0, size: [6.35, 1.2]}
  - {texture: dado, center: [25.897, 3.775, 0.6], facing_deg: 180, size: [7.35, 1.2]}
  - {texture: dado, center: [25.897, 11.725, 0.6], facing_deg: 180, size: [6.35, 1.2]}

boxes:
  # Shelving: bays 2 m long, 2.2 m high, 0.6 m deep a side, loads as boxes;
  # blue uprights every 2 m (1 cm proud of the faces, 4 cm beyond the row ends).
  - {center: [3.4, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row A, south bay, west side
  - {center: [4, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row A, south bay, east side
  - {center: [3.4, 4.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # row A, north bay, west side
  - {center: [4, 4.9], size: [0.6, 2, 2.2], texture: bins, tile: [1.6, 1.4]}   # row A, north bay, east side
  - {center: [3.7, 1.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [3.7, 3.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [3.7, 5.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [7, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row B, south bay, west side
  - {center: [7.6, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row B, south bay, east side
  - {center: [7, 4.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # row B, north bay, west side
  - {center: [7.6, 4.9], size: [0.6, 2, 2.2], texture: bins, tile: [1.6, 1.4]}   # row B, north bay, east side
  - {center: [7.3, 1.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [7.3, 3.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [7.3, 5.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [10.6, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row C, south bay, west side
  - {center: [11.2, 2.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row C, south bay, east side
  - {center: [10.6, 4.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # row C, north bay, west side
  - {center: [11.2, 4.9], size: [0.6, 2, 2.2], texture: bins, tile: [1.6, 1.4]}   # row C, north bay, east side
  - {center: [10.9, 1.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [10.9, 3.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [10.9, 5.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [14.2, 2.9], size: [0.6, 2, 2.2], texture: bins, tile: [1.6, 1.4]}   # row D, south bay, west side
  - {center: [14.8, 2.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # row D, south bay, east side
  - {center: [14.2, 4.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # row D, north bay, west side
  - {center: [14.8, 4.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # row D, north bay, east side
  - {center: [14.5, 1.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [14.5, 3.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [14.5, 5.9], size: [1.22, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [0.4, 2.9], size: [0.6, 2, 2.2], texture: binders, tile: [0.6, 0.7]}   # wall shelving, west wall
  - {center: [0.4, 4.9], size: [0.6, 2, 2.2], texture: cartons, tile: [3.84, 2.8]}   # wall shelving, west wall
  - {center: [0.405, 1.9], size: [0.61, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [0.405, 3.9], size: [0.61, 0.08, 2.25], texture: upright, tile: 1}
  - {center: [0.405, 5.9], size: [0.61, 0.08, 2.25], texture: upright, tile: 1}
  # Steel columns on the main aisle's north edge, with yellow/black banded guards
  - {center: [3.5, 9], size: [0.3, 0.3, 4.8], texture: column, tile: [1, 4.8]}
  - {center: [3.5, 9], size: [0.4, 0.4, 1], texture: hazard, tile: [0.4, 2]}
  - {center: [10.5, 9], size: [0.3, 0.3, 4.8], texture: column, tile: [1, 4.8]}
  - {center: [10.5, 9], size: [0.4, 0.4, 1], texture: hazard, tile: [0.4, 2]}
  - {center: [17.5, 9], size: [0.3, 0.3, 4.8], texture: column, tile: [1, 4.8]}
  - {center: [17.5, 9], size: [0.4, 0.4, 1], texture: hazard, tile: [0.4, 2]}
  - {center: [24.5, 9], size: [0.3, 0.3, 4.8], texture: column, tile: [1, 4.8]}
  - {center: [24.5, 9], size: [0.4, 0.4, 1], texture: hazard, tile: [0.4, 2]}
  # Lab area: two IDENTICAL CNC machining centres (north wall, x 2-4.4 and 21-23.4)
  - {center: [3.2, 13.8], size: [2.4, 1.8, 2.3], texture: machine, tile: 1.2}   # CNC machining centre (west)
  - {center: [22.2, 13.8], size: [2.4, 1.8, 2.3], texture: machine, tile: 1.2}   # CNC machining centre (east), the same machine
  - {center: [6.5, 14.35], size: [2.6, 0.9, 1.5], texture: machine_g, tile: 1.2}   # lathe (north wall)
  - {center: [9.1, 14.65], size: [1, 0.5, 1.8], texture: toolcab, tile: 1}   # tool cabinet (red)
  # three IDENTICAL electrical cabinets (north wall)
  - {center: [11, 14.65], size: [0.8, 0.5, 2], texture: machine, tile: 1.2}
  - {center: [11.8, 14.65], size: [0.8, 0.5, 2], texture: machine, tile: 1.2}
  - {center: [12.6, 14.65], size: [0.8, 0.5, 2], texture: machine, tile: 1.2}
  # workbench island: two benches back to back (steel drawers, beech tops)
  - {center: [11.3, 11.3], size: [4, 0.6, 0.9], texture: bench, tile: 1}
  - {center: [11.3, 11.9], size: [4, 0.6, 0.9], texture: bench, tile: 1}
  # east lab: a lab bench (north wall), a robot cell (table, robot on its pedestal), a fume cupboard (east wall)
  - {center: [17.6, 14.525], size: [4, 0.75, 0.9], texture: labbench, tile: 1}
  - {center: [17.7, 11.4], size: [1.4, 1.2, 0.85], texture: bench, tile: 1}
  - {center: [18.7, 11.4], size: [0.4, 0.4, 1.4], texture: robot, tile: 0.5}
  - {center: [25.45, 11.25], size: [0.9, 1.5, 2.4], texture: machine, tile: 1.2}
  # Goods-in: two IDENTICAL pallets of cartons, a stretch-wrapped pallet, a packing table, dock bollards
  - {center: [22.9, 2.9], size: [1.2, 1, 1.4], texture: cartons, tile: [3.84, 2.8]}
  - {center: [22.9, 4.9], size: [1.2, 1, 1.4], texture: cartons, tile: [3.84, 2.8]}
  - {center: [17.6, 4.8], size: [1.2, 1, 1.6], texture: wrap, tile: 1}
  - {center: [17.5, 2.45], size: [2, 0.9, 0.9], texture: bench, tile: 1}
  - {center: [21.2, 0.3], size: [0.2, 0.2, 1.1], texture: hazard, tile: [0.2, 2]}
  - {center: [24.8, 0.3], size: [0.2, 0.2, 1.1], texture: hazard, tile: [0.2, 2]}
  # fire extinguishers by the two doors
  - {center: [0.3, 9], size: [0.2, 0.2, 0.6], texture: red, tile: 0.5}
  - {center: [25.7, 9], size: [0.2, 0.2, 0.6], texture: red, tile: 0.5}

lights:
  # High-bay luminaires at 4.4 m, a 6.5 m x 4.5 m grid
  - {position: [3.25, 3.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [9.75, 3.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [16.25, 3.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [22.75, 3.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [3.25, 8, 4.4], intensity: 0.4, range: 4.5}
  - {position: [9.75, 8, 4.4], intensity: 0.4, range: 4.5}
  - {position: [16.25, 8, 4.4], intensity: 0.4, range: 4.5}
  - {position: [22.75, 8, 4.4], intensity: 0.4, range: 4.5}
  - {position: [3.25, 12.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [9.75, 12.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [16.25, 12.5, 4.4], intensity: 0.4, range: 4.5}
  - {position: [22.75, 12.5, 4.4], intensity: 0.4, range: 4.5}
