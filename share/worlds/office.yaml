# An office floor, 24 m x 12 m: a corridor along x (y in [5, 7.2], 2.2 m wide,
# x in [0, 24]) with three rooms off it through 1.8 m door openings:
#   room A, open-plan office, south-west: x in [0, 9],  y in [0, 5], lit (4 lights)
#   room C, archive, south-east:          x in [15, 24], y in [0, 5], DIM: no light of its own
#   room B, meeting room, north:          x in [6, 18],  y in [7.2, 12], lit (3 lights)
# The rest of the floor (x 9-15 south, x 0-6 and 18-24 north) is closed: its
# doors on the corridor are shut (door posters). Walls are 2.6 m high (the
# ceiling) and 0.1 m thick, centred on the segments below (faces 0.05 m from the
# lines); door openings have jambs (thin boxes) and a lintel from 2.1 m up
# (posters of the wall paint on both faces, and the frame's head).
# Textures follow photographs of real offices, not a feature detector's wishes:
# matt paint varying by a few grey levels, a carpet of fine low-contrast grain,
# wood and grey metal furniture, and only 7 pictures (two of them the SAME print,
# in rooms A and B). See share/worlds/README.md, "Realistic interiors".
# Taught paths: share/paths/office.yaml.
name: office floor
ambient: 0.25
spawn: {x: 2.0, y: 2.0, yaw_deg: 0}

textures:
  # Matt emulsion paint: 6 grey levels between the two colours, blobs of ~1 m
  # (roller marks), everywhere but the meeting room's accent wall.
  paint:    {generator: noise, seed: 101, size: [1024, 512], color_a: [226, 222, 212], color_b: [220, 216, 206], scale: 2.0}
  paint_b:  {generator: noise, seed: 102, size: [1024, 512], color_a: [198, 208, 192], color_b: [192, 202, 186], scale: 2.0}
  lintel:   {generator: solid, size: [64, 64], color_a: [223, 219, 209]}
  # Carpet tiles: blue-grey, 12 grey levels between the colours, grain of 2-8 mm.
  carpet:   {generator: noise, seed: 103, size: [512, 512], color_a: [118, 120, 128], color_b: [106, 108, 116], scale: 0.06}
  # Ceiling tiles: white, 10 levels, fine grain.
  ceiling:  {generator: noise, seed: 104, size: [512, 512], color_a: [236, 236, 232], color_b: [226, 226, 222], scale: 0.2}
  # Doors and frames: one light-oak veneer (moderate grain, 30 levels), grey
  # painted steel frames, aluminium handles. All shut doors are identical.
  door:     {generator: wood,  seed: 105, size: [256, 512], color_a: [196, 164, 124], color_b: [166, 134, 96], scale: 1.5}
  frame:    {generator: solid, size: [64, 64], color_a: [150, 150, 148]}
  handle:   {generator: solid, size: [16, 16], color_a: [205, 205, 210]}
  # Furniture.
  desk:     {generator: wood,  seed: 106, size: [512, 512], color_a: [206, 178, 140], color_b: [182, 152, 114], scale: 1.0}
  table:    {generator: wood,  seed: 107, size: [512, 512], color_a: [124, 90, 64], color_b: [100, 72, 50], scale: 1.0}
  metal:    {generator: noise, seed: 108, size: [256, 256], color_a: [186, 188, 190], color_b: [178, 180, 182], scale: 0.5}
  binders:  {generator: wood,  seed: 109, size: [512, 512], color_a: [150, 120, 90], color_b: [90, 80, 75], scale: 0.25}
  # Pictures: the only high-contrast surfaces, and few.
  klimt:    {file: klimt.png}
  solvay:   {file: solvay.png}
  notices:  {generator: shapes, seed: 110, size: [512, 384], color_a: [235, 230, 215], color_b: [150, 110, 70]}
  event:    {generator: shapes, seed: 111, size: [384, 512], color_a: [240, 240, 240], color_b: [30, 60, 140]}
  chart:    {generator: shapes, seed: 112, size: [512, 384], color_a: [250, 250, 245], color_b: [40, 40, 40], scale: 0.5}
  board:    {generator: noise, seed: 113, size: [512, 384], color_a: [244, 244, 242], color_b: [236, 236, 234], scale: 0.5}

defaults: {wall_height: 2.6, wall_thickness: 0.1}

walls:
  # Outer walls
  - {from: [0, 0], to: [9, 0], texture: paint, tile: [4, 2.6]}         # room A south
  - {from: [0, 7.2], to: [0, 0], texture: paint, tile: [4, 2.6]}       # room A west, corridor's west end
  - {from: [15, 0], to: [24, 0], texture: paint, tile: [4, 2.6]}       # room C south
  - {from: [24, 0], to: [24, 7.2], texture: paint, tile: [4, 2.6]}     # room C east, corridor's east end
  # Rooms A and C, towards the closed middle block (x 9-15)
  - {from: [9, 0], to: [9, 5], texture: paint, tile: [4, 2.6]}         # room A east
  - {from: [15, 5], to: [15, 0], texture: paint, tile: [4, 2.6]}       # room C west
  # Corridor, south wall: openings of door A (x 6.1-7.9) and door C (x 16.1-17.9)
  - {from: [0, 5], to: [6.1, 5], texture: paint, tile: [4, 2.6]}
  - {from: [7.9, 5], to: [16.1, 5], texture: paint, tile: [4, 2.6]}
  - {from: [17.9, 5], to: [24, 5], texture: paint, tile: [4, 2.6]}
  # Corridor, north wall: opening of door B (x 11.1-12.9)
  - {from: [0, 7.2], to: [11.1, 7.2], texture: paint, tile: [4, 2.6]}
  - {from: [12.9, 7.2], to: [24, 7.2], texture: paint, tile: [4, 2.6]}
  # Room B (its north wall is a pale green accent wall)
  - {from: [6, 7.2], to: [6, 12], texture: paint, tile: [4, 2.6]}
  - {from: [6, 12], to: [18, 12], texture: paint_b, tile: [4, 2.6]}
  - {from: [18, 12], to: [18, 7.2], texture: paint, tile: [4, 2.6]}

floor: {texture: carpet, tile: 0.5}
ceiling: {texture: ceiling, tile: 1.2, height: 2.6, brightness: 1.4}

posters:
  # --- Pictures (7) ---
  # The same Klimt print twice: room A (east wall) and room B (north wall).
  - {texture: klimt,   center: [8.945, 3.6, 1.4],   facing_deg: 180, size: [0.8, 0.8]}
  - {texture: klimt,   center: [12.0, 11.945, 1.4], facing_deg: -90, size: [0.8, 0.8]}
  # Corridor: a framed photograph, a notice board, an event poster.
  - {texture: solvay,  center: [8.5, 7.145, 1.5],   facing_deg: -90, size: [1.0, 0.69]}
  - {texture: notices, center: [13.5, 5.055, 1.4],  facing_deg: 90,  size: [1.2, 0.9]}
  - {texture: event,   center: [16.0, 7.145, 1.45], facing_deg: -90, size: [0.6, 0.8]}
  # Room C (dim): a wall chart. Room B: a whiteboard (plain, in an aluminium frame).
  - {texture: chart,   center: [20.0, 0.055, 1.4],  facing_deg: 90,  size: [0.8, 0.6]}
  - {texture: frame,   center: [6.053, 9.65, 1.35], facing_deg: 0,   size: [1.86, 1.26]}
  - {texture: board,   center: [6.056, 9.65, 1.35], facing_deg: 0,   size: [1.8, 1.2]}
  # --- Shut doors of the closed parts (all identical) ---
  # shut door, north wall x = 3 (corridor side)
  - {texture: frame,  center: [3, 7.146, 1.06],  facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [3, 7.143, 1.03],  facing_deg: -90, size: [0.9, 2.06]}
  - {texture: handle, center: [3.36, 7.14, 1.0],   facing_deg: -90, size: [0.14, 0.03]}
  # shut door, south wall x = 11 (corridor side)
  - {texture: frame,  center: [11, 5.054, 1.06],  facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [11, 5.057, 1.03],  facing_deg: 90, size: [0.9, 2.06]}
  - {texture: handle, center: [10.64, 5.06, 1.0],   facing_deg: 90, size: [0.14, 0.03]}
  # shut door, north wall x = 21 (corridor side)
  - {texture: frame,  center: [21, 7.146, 1.06],  facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [21, 7.143, 1.03],  facing_deg: -90, size: [0.9, 2.06]}
  - {texture: handle, center: [21.36, 7.14, 1.0],   facing_deg: -90, size: [0.14, 0.03]}
  # --- Door openings ---
  # door A (room A): lintel above the opening (wall paint, both faces) and the frame's head
  - {texture: lintel, center: [7, 5.05, 2.35], facing_deg: 90,  size: [1.8, 0.5]}
  - {texture: lintel, center: [7, 4.95, 2.35], facing_deg: -90, size: [1.8, 0.5]}
  - {texture: frame,  center: [7, 5.061, 2.13], facing_deg: 90,  size: [1.8, 0.06]}
  - {texture: frame,  center: [7, 4.939, 2.13], facing_deg: -90, size: [1.8, 0.06]}
  # door C (room C): lintel above the opening (wall paint, both faces) and the frame's head
  - {texture: lintel, center: [17, 5.05, 2.35], facing_deg: 90,  size: [1.8, 0.5]}
  - {texture: lintel, center: [17, 4.95, 2.35], facing_deg: -90, size: [1.8, 0.5]}
  - {texture: frame,  center: [17, 5.061, 2.13], facing_deg: 90,  size: [1.8, 0.06]}
  - {texture: frame,  center: [17, 4.939, 2.13], facing_deg: -90, size: [1.8, 0.06]}
  # door B (room B): lintel above the opening (wall paint, both faces) and the frame's head
  - {texture: lintel, center: [12, 7.25, 2.35], facing_deg: 90,  size: [1.8, 0.5]}
  - {texture: lintel, center: [12, 7.15, 2.35], facing_deg: -90, size: [1.8, 0.5]}
  - {texture: frame,  center: [12, 7.261, 2.13], facing_deg: 90,  size: [1.8, 0.06]}
  - {texture: frame,  center: [12, 7.139, 2.13], facing_deg: -90, size: [1.8, 0.06]}

boxes:
  # Door jambs (grey steel frames), 2.1 m high, 1 cm proud of the wall faces.
  - {center: [6.125, 5], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door A (room A) jamb
  - {center: [7.875, 5], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door A (room A) jamb
  - {center: [16.125, 5], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door C (room C) jamb
  - {center: [17.875, 5], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door C (room C) jamb
  - {center: [11.125, 7.2], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door B (room B) jamb
  - {center: [12.875, 7.2], size: [0.05, 0.12, 2.1], texture: frame, tile: 0.5}   # door B (room B) jamb
  # Room A: two desks along the south wall, cabinets along the north and east walls.
  - {center: [3.0, 0.45], size: [1.4, 0.7, 0.75], texture: desk, tile: 1.0}
  - {center: [4.7, 0.45], size: [1.4, 0.7, 0.75], texture: desk, tile: 1.0}
  - {center: [2.5, 4.675], size: [1.0, 0.45, 1.2], texture: metal, tile: 1.0}
  - {center: [4.0, 4.675], size: [0.8, 0.45, 1.0], texture: metal, tile: 1.0}
  - {center: [8.65, 1.0], size: [0.5, 1.2, 1.3], texture: metal, tile: 1.0}
  # Room B: meeting table inside the taught loop, a sideboard on the east wall.
  - {center: [9.7, 9.65], size: [2.8, 0.9, 0.74], texture: table, tile: 1.0}
  - {center: [17.7, 9.5], size: [0.45, 1.6, 0.9], texture: table, tile: 1.0}
  # Room C: shelves of binders (east wall), a cabinet (west wall), a sorting table.
  - {center: [23.65, 2.5], size: [0.5, 1.8, 1.9], texture: binders, tile: [1.8, 1.9]}
  - {center: [15.35, 2.0], size: [0.5, 1.2, 1.2], texture: metal, tile: 1.0}
  - {center: [19.75, 2.5], size: [2.0, 0.6, 0.75], texture: desk, tile: 1.0}

lights:
  # Room A
  - {position: [2.25, 1.5, 2.3], intensity: 0.6, range: 2.5}
  - {position: [6.75, 1.5, 2.3], intensity: 0.6, range: 2.5}
  - {position: [2.25, 3.6, 2.3], intensity: 0.6, range: 2.5}
  - {position: [6.75, 3.6, 2.3], intensity: 0.6, range: 2.5}
  # Corridor (with room B's, their light reaches room C through the walls:
  # 0.18 on its floor on average, up to 0.45 by its door; room A gets 0.65)
  - {position: [2.0, 6.1, 2.3], intensity: 0.55, range: 2.5}
  - {position: [7.0, 6.1, 2.3], intensity: 0.55, range: 2.5}
  - {position: [12.0, 6.1, 2.3], intensity: 0.55, range: 2.5}
  - {position: [16.5, 6.1, 2.3], intensity: 0.55, range: 2.5}
  - {position: [21.0, 6.1, 2.3], intensity: 0.55, range: 2.5}
  # Room B
  - {position: [8.5, 9.6, 2.3], intensity: 0.6, range: 2.5}
  - {position: [12.0, 9.6, 2.3], intensity: 0.6, range: 2.5}
  - {position: [15.5, 9.6, 2.3], intensity: 0.6, range: 2.5}
  # Room C: no light (the archive's lights are off).
