# A flat of about 116 m2 (x in [0, 12], y in [0, 9.65]), 2.5 m high:
#   hallway (x 0-9.6, y 4.6-6.15, 1.45 m between the wall faces), the front
#     door at its west end, the utility room's door at its east end;
#   living room (south-west, x 0-6.6, y 0-4.6): a sofa facing the TV, a rug
#     and a coffee table in the middle, a bookshelf, two windows;
#   kitchen-diner (south-east, x 6.6-12, y 0-4.6): units along the west wall,
#     tall units, a dining table with four chairs, two windows;
#   bedroom (north-west, x 0-5.1, y 6.15-9.65): a double bed, bedside tables,
#     a wardrobe, a chest of drawers, a striped rug, a window;
#   bathroom (x 5.1-6.4) and utility room (x 9.6-12): closed (shut doors);
#   study (x 6.4-9.6, y 6.15-9.65): a desk, a bookshelf, a window.
# Doorways are 0.9 m between the wall ends, 0.85 m between the white linings,
# 2.05 m high, with architraves; no leaves (open doorways). Plain painted walls
# (6 grey levels; a warm grey wall behind the TV, a pale blue one in the
# bedroom), white skirting boards, an oak-look laminate floor (planks 19 cm x
# 1.28 m). Windows are bright areas (saturated glass in white frames) with
# radiators below, curtains in the living room and the bedroom. Identical
# objects in several places: the same window six times, the same interior
# door twice, the same bookshelf twice, the same print (klimt) twice.
# Rugs are boxes 1.2 cm high: the robot cannot drive over them (boxes are
# obstacles), so the paths go round them. Walls are 0.1 m thick, centred on
# the segments below. See share/worlds/README.md, "Realistic interiors".
# Taught paths: share/paths/flat.yaml.
name: flat
ambient: 0.4
spawn: {x: 1.0, y: 3.0, yaw_deg: -90}

textures:
  # Walls: matt emulsion, off-white (6 grey levels, blobs of ~1 m); a warm grey
  # accent wall behind the TV and a pale blue one in the bedroom (6 levels each).
  paint:     {generator: noise, seed: 401, size: [1024, 512], color_a: [232, 229, 222], color_b: [226, 223, 216], scale: 2.0}
  paint_l:   {generator: noise, seed: 402, size: [1024, 512], color_a: [200, 194, 186], color_b: [194, 188, 180], scale: 2.0}
  paint_b:   {generator: noise, seed: 403, size: [1024, 512], color_a: [204, 214, 222], color_b: [198, 208, 216], scale: 2.0}
  lintel:    {generator: solid, size: [64, 64], color_a: [229, 226, 219]}
  # White satin woodwork: skirting boards, linings, architraves, window frames.
  skirting:  {generator: solid, size: [16, 16], color_a: [242, 241, 236]}
  trim:      {generator: solid, size: [16, 16], color_a: [242, 241, 236]}
  winframe:  {generator: solid, size: [16, 16], color_a: [240, 240, 238]}
  # Oak-look laminate: planks of 19 cm x 1.28 m (8 a tile), 12 levels between
  # the colours, a soft grain, the joints slightly darker.
  laminate:  {generator: wood, seed: 404, size: [1024, 1024], color_a: [180, 145, 104], color_b: [166, 133, 94], scale: 0.753}
  ceiling:   {generator: noise, seed: 405, size: [512, 512], color_a: [240, 240, 236], color_b: [234, 234, 230], scale: 2.0}
  # Windows: the glass is a near-white area that saturates (brightness 1.6),
  # as a camera exposed for the room sees it.
  window:    {generator: noise, seed: 406, size: [128, 128], color_a: [252, 252, 252], color_b: [236, 240, 244], scale: 1.0}
  # Radiators: white panels with 32 vertical ribs (2.5-3 cm, 14 levels).
  radiator:  {generator: checker, size: [64, 8], cells: 32, color_a: [238, 238, 234], color_b: [224, 224, 220]}
  # Curtains: folds as soft vertical streaks (a 64 x 8 px noise stretched).
  curtain:   {generator: noise, seed: 407, size: [64, 8], color_a: [150, 160, 170], color_b: [120, 130, 140], scale: 0.1}
  curtain_b: {generator: noise, seed: 408, size: [64, 8], color_a: [210, 200, 184], color_b: [180, 170, 154], scale: 0.1}
  # Doors: white painted interior doors (4 levels), a dark veneer front door, steel levers.
  intdoor:   {generator: noise, seed: 409, size: [256, 512], color_a: [238, 237, 232], color_b: [234, 233, 228], scale: 1.0}
  frontdoor: {generator: wood, seed: 410, size: [256, 512], color_a: [120, 86, 60], color_b: [92, 64, 44], scale: 1.5}
  handle:    {generator: solid, size: [16, 16], color_a: [170, 170, 175]}
  # Furniture: oak veneer (22 levels), white laminate fronts (4 levels) with dark
  # gaps, a fine blue-grey sofa fabric (10 levels), book spines (44 levels), a
  # duvet (14 levels), a grey fabric headboard, a terracotta pot, foliage.
  oak:       {generator: wood, seed: 411, size: [512, 512], color_a: [198, 162, 118], color_b: [174, 140, 100], scale: 1.0}
  white:     {generator: noise, seed: 412, size: [256, 256], color_a: [238, 238, 236], color_b: [234, 234, 232], scale: 1.0}
  gap:       {generator: solid, size: [16, 16], color_a: [110, 110, 108]}
  worktop:   {generator: solid, size: [16, 16], color_a: [70, 70, 72]}
  splash:    {generator: checker, size: [96, 96], cells: 6, color_a: [240, 240, 238], color_b: [232, 232, 230]}
  fabric:    {generator: noise, seed: 413, size: [256, 256], color_a: [98, 106, 120], color_b: [88, 96, 110], scale: 0.05}
  books:     {generator: wood, seed: 414, size: [512, 512], color_a: [176, 150, 120], color_b: [122, 106, 100], scale: 0.2}
  duvet:     {generator: noise, seed: 415, size: [512, 512], color_a: [232, 230, 224], color_b: [218, 216, 210], scale: 0.5}
  headboard: {generator: noise, seed: 416, size: [256, 256], color_a: [142, 138, 132], color_b: [132, 128, 122], scale: 0.05}
  pot:       {generator: solid, size: [16, 16], color_a: [176, 96, 64]}
  plant:     {generator: noise, seed: 417, size: [256, 256], color_a: [70, 120, 64], color_b: [34, 64, 34], scale: 0.15}
  coats:     {generator: noise, seed: 418, size: [256, 256], color_a: [84, 84, 92], color_b: [50, 52, 60], scale: 0.4}
  tv:        {generator: noise, seed: 419, size: [256, 128], color_a: [28, 30, 34], color_b: [18, 20, 24], scale: 1.0}
  frame:     {generator: solid, size: [16, 16], color_a: [40, 40, 42]}
  # Rugs: a mottled wool rug (28 levels) and a striped cotton rug (16 stripes a metre, 30 levels).
  rug_l:     {generator: noise, seed: 420, size: [512, 512], color_a: [160, 132, 110], color_b: [128, 104, 88], scale: 0.3}
  rug_b:     {generator: checker, size: [8, 64], cells: 16, color_a: [220, 212, 196], color_b: [176, 184, 196]}
  # Pictures: few.
  klimt:     {file: klimt.png}
  solvay:    {file: solvay.png}
  calendar:  {generator: shapes, seed: 421, size: [200, 300], color_a: [245, 245, 240], color_b: [160, 60, 50], scale: 0.5}
  map:       {generator: shapes, seed: 422, size: [400, 300], color_a: [236, 232, 214], color_b: [90, 110, 140], scale: 0.6}

defaults: {wall_height: 2.5, wall_thickness: 0.1}

walls:
  # Outer walls (the living room's west wall and the bedroom's north wall are accent walls)
  - {from: [0, 0], to: [12, 0], texture: paint, tile: [4, 2.5]}
  - {from: [12, 0], to: [12, 9.65], texture: paint, tile: [4, 2.5]}
  - {from: [12, 9.65], to: [5.1, 9.65], texture: paint, tile: [4, 2.5]}
  - {from: [5.1, 9.65], to: [0, 9.65], texture: paint_b, tile: [4, 2.5]}
  - {from: [0, 9.65], to: [0, 4.6], texture: paint, tile: [4, 2.5]}
  - {from: [0, 4.6], to: [0, 0], texture: paint_l, tile: [4, 2.5]}
  # Hallway, south wall: openings of the living room door (x 5.05-5.95) and the kitchen door (x 8.15-9.05)
  - {from: [0, 4.6], to: [5.05, 4.6], texture: paint, tile: [4, 2.5]}
  - {from: [5.95, 4.6], to: [8.15, 4.6], texture: paint, tile: [4, 2.5]}
  - {from: [9.05, 4.6], to: [12, 4.6], texture: paint, tile: [4, 2.5]}
  # Hallway, north wall: openings of the bedroom door (x 2.45-3.35) and the study door (x 6.85-7.75)
  - {from: [0, 6.15], to: [2.45, 6.15], texture: paint, tile: [4, 2.5]}
  - {from: [3.35, 6.15], to: [6.85, 6.15], texture: paint, tile: [4, 2.5]}
  - {from: [7.75, 6.15], to: [9.6, 6.15], texture: paint, tile: [4, 2.5]}
  # Partitions
  - {from: [6.6, 0], to: [6.6, 4.6], texture: paint, tile: [4, 2.5]}       # living room / kitchen
  - {from: [5.1, 6.15], to: [5.1, 9.65], texture: paint, tile: [4, 2.5]}   # bedroom / bathroom
  - {from: [6.4, 6.15], to: [6.4, 9.65], texture: paint, tile: [4, 2.5]}   # bathroom / study
  - {from: [9.6, 4.6], to: [9.6, 9.65], texture: paint, tile: [4, 2.5]}    # hallway end, study / utility room

floor: {texture: laminate, tile: [1.52, 1.28]}
ceiling: {texture: ceiling, tile: 2.0, height: 2.5, brightness: 1.2}

posters:
  # living room door: lintel above the opening and architraves, both faces
  - {texture: lintel, center: [5.5, 4.652, 2.275], facing_deg: 90, size: [0.9, 0.45]}
  - {texture: trim, center: [5.015, 4.654, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [5.985, 4.654, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [5.5, 4.654, 2.085], facing_deg: 90, size: [1.04, 0.07]}
  - {texture: lintel, center: [5.5, 4.548, 2.275], facing_deg: -90, size: [0.9, 0.45]}
  - {texture: trim, center: [5.015, 4.546, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [5.985, 4.546, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [5.5, 4.546, 2.085], facing_deg: -90, size: [1.04, 0.07]}
  # kitchen door: lintel above the opening and architraves, both faces
  - {texture: lintel, center: [8.6, 4.652, 2.275], facing_deg: 90, size: [0.9, 0.45]}
  - {texture: trim, center: [8.115, 4.654, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [9.085, 4.654, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [8.6, 4.654, 2.085], facing_deg: 90, size: [1.04, 0.07]}
  - {texture: lintel, center: [8.6, 4.548, 2.275], facing_deg: -90, size: [0.9, 0.45]}
  - {texture: trim, center: [8.115, 4.546, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [9.085, 4.546, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [8.6, 4.546, 2.085], facing_deg: -90, size: [1.04, 0.07]}
  # bedroom door: lintel above the opening and architraves, both faces
  - {texture: lintel, center: [2.9, 6.202, 2.275], facing_deg: 90, size: [0.9, 0.45]}
  - {texture: trim, center: [2.415, 6.204, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [3.385, 6.204, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [2.9, 6.204, 2.085], facing_deg: 90, size: [1.04, 0.07]}
  - {texture: lintel, center: [2.9, 6.098, 2.275], facing_deg: -90, size: [0.9, 0.45]}
  - {texture: trim, center: [2.415, 6.096, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [3.385, 6.096, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [2.9, 6.096, 2.085], facing_deg: -90, size: [1.04, 0.07]}
  # study door: lintel above the opening and architraves, both faces
  - {texture: lintel, center: [7.3, 6.202, 2.275], facing_deg: 90, size: [0.9, 0.45]}
  - {texture: trim, center: [6.815, 6.204, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [7.785, 6.204, 1.06], facing_deg: 90, size: [0.07, 2.12]}
  - {texture: trim, center: [7.3, 6.204, 2.085], facing_deg: 90, size: [1.04, 0.07]}
  - {texture: lintel, center: [7.3, 6.098, 2.275], facing_deg: -90, size: [0.9, 0.45]}
  - {texture: trim, center: [6.815, 6.096, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [7.785, 6.096, 1.06], facing_deg: -90, size: [0.07, 2.12]}
  - {texture: trim, center: [7.3, 6.096, 2.085], facing_deg: -90, size: [1.04, 0.07]}
  # --- Shut doors: bathroom and utility room (the same white door), the front door ---
  # bathroom door (hallway, north wall)
  - {texture: trim, center: [5.75, 6.096, 1.06], facing_deg: -90, size: [0.94, 2.12]}
  - {texture: intdoor, center: [5.75, 6.093, 1.02], facing_deg: -90, size: [0.8, 2.04]}
  - {texture: handle, center: [6.07, 6.09, 1], facing_deg: -90, size: [0.12, 0.025]}
  # utility room door (hallway, east end)
  - {texture: trim, center: [9.546, 5.375, 1.06], facing_deg: 180, size: [0.94, 2.12]}
  - {texture: intdoor, center: [9.543, 5.375, 1.02], facing_deg: 180, size: [0.8, 2.04]}
  - {texture: handle, center: [9.54, 5.695, 1], facing_deg: 180, size: [0.12, 0.025]}
  # front door (hallway, west end)
  - {texture: trim, center: [0.054, 5.375, 1.06], facing_deg: 0, size: [0.94, 2.12]}
  - {texture: frontdoor, center: [0.057, 5.375, 1.02], facing_deg: 0, size: [0.8, 2.04]}
  - {texture: handle, center: [0.06, 5.695, 1], facing_deg: 0, size: [0.12, 0.025]}
  # --- Windows: bright areas (saturated), white frames, radiators below; all identical ---
  # living room, south wall, west window
  - {texture: winframe, center: [1.7, 0.054, 1.55], facing_deg: 90, size: [1.32, 1.42]}
  - {texture: window, center: [1.7, 0.056, 1.55], facing_deg: 90, size: [1.2, 1.3], brightness: 1.6}
  - {texture: winframe, center: [1.7, 0.058, 1.55], facing_deg: 90, size: [0.06, 1.3]}
  - {texture: radiator, center: [1.7, 0.054, 0.425], facing_deg: 90, size: [1, 0.55]}
  - {texture: curtain, center: [0.98, 0.062, 1.2], facing_deg: 90, size: [0.35, 2.3]}
  - {texture: curtain, center: [2.42, 0.062, 1.2], facing_deg: 90, size: [0.35, 2.3]}
  # living room, south wall, east window
  - {texture: winframe, center: [4.5, 0.054, 1.55], facing_deg: 90, size: [1.32, 1.42]}
  - {texture: window, center: [4.5, 0.056, 1.55], facing_deg: 90, size: [1.2, 1.3], brightness: 1.6}
  - {texture: winframe, center: [4.5, 0.058, 1.55], facing_deg: 90, size: [0.06, 1.3]}
  - {texture: radiator, center: [4.5, 0.054, 0.425], facing_deg: 90, size: [1, 0.55]}
  - {texture: curtain, center: [3.78, 0.062, 1.2], facing_deg: 90, size: [0.35, 2.3]}
  - {texture: curtain, center: [5.22, 0.062, 1.2], facing_deg: 90, size: [0.35, 2.3]}
  # kitchen, south wall
  - {texture: winframe, center: [10, 0.054, 1.55], facing_deg: 90, size: [1.32, 1.42]}
  - {texture: window, center: [10, 0.056, 1.55], facing_deg: 90, size: [1.2, 1.3], brightness: 1.6}
  - {texture: winframe, center: [10, 0.058, 1.55], facing_deg: 90, size: [0.06, 1.3]}
  - {texture: radiator, center: [10, 0.054, 0.425], facing_deg: 90, size: [1, 0.55]}
  # kitchen, east wall
  - {texture: winframe, center: [11.946, 2.2, 1.55], facing_deg: 180, size: [1.32, 1.42]}
  - {texture: window, center: [11.944, 2.2, 1.55], facing_deg: 180, size: [1.2, 1.3], brightness: 1.6}
  - {texture: winframe, center: [11.942, 2.2, 1.55], facing_deg: 180, size: [0.06, 1.3]}
  - {texture: radiator, center: [11.946, 2.2, 0.425], facing_deg: 180, size: [1, 0.55]}
  # bedroom, north wall
  - {texture: winframe, center: [3.7, 9.596, 1.55], facing_deg: -90, size: [1.12, 1.42]}
  - {texture: window, center: [3.7, 9.594, 1.55], facing_deg: -90, size: [1, 1.3], brightness: 1.6}
  - {texture: winframe, center: [3.7, 9.592, 1.55], facing_deg: -90, size: [0.06, 1.3]}
  - {texture: radiator, center: [3.7, 9.596, 0.425], facing_deg: -90, size: [0.8, 0.55]}
  - {texture: curtain_b, center: [3.08, 9.588, 1.2], facing_deg: -90, size: [0.35, 2.3]}
  - {texture: curtain_b, center: [4.32, 9.588, 1.2], facing_deg: -90, size: [0.35, 2.3]}
  # study, north wall
  - {texture: winframe, center: [8, 9.596, 1.55], facing_deg: -90, size: [1.12, 1.42]}
  - {texture: window, center: [8, 9.594, 1.55], facing_deg: -90, size: [1, 1.3], brightness: 1.6}
  - {texture: winframe, center: [8, 9.592, 1.55], facing_deg: -90, size: [0.06, 1.3]}
  - {texture: radiator, center: [8, 9.596, 0.425], facing_deg: -90, size: [0.8, 0.55]}
  # --- Pictures: the SAME print (klimt) in the living room (east wall) and the bedroom (over the bed) ---
  - {texture: klimt, center: [6.545, 2.2, 1.5], facing_deg: 180, size: [0.8, 0.8]}
  - {texture: klimt, center: [1.3, 9.595, 1.6], facing_deg: -90, size: [0.8, 0.8]}
  - {texture: solvay, center: [4.3, 6.095, 1.5], facing_deg: -90, size: [0.8, 0.55]}   # hallway: a framed photograph
  - {texture: calendar, center: [10.6, 4.545, 1.5], facing_deg: -90, size: [0.3, 0.45]}   # kitchen: a calendar
  - {texture: map, center: [8.7, 6.205, 1.5], facing_deg: 90, size: [0.6, 0.45]}   # study: a print
  - {texture: tv, center: [0.056, 2.2, 1.15], facing_deg: 0, size: [1.1, 0.65]}   # living room: the TV on the west wall
  - {texture: frame, center: [0.054, 2.2, 1.15], facing_deg: 0, size: [1.14, 0.69]}
  # --- Skirting boards: white, 8 cm high, round each room (stopped at door trims) ---
  - {texture: skirting, center: [3.3, 0.053, 0.04], facing_deg: 90, size: [6.5, 0.08]}
  - {texture: skirting, center: [0.053, 2.3, 0.04], facing_deg: 0, size: [4.5, 0.08]}
  - {texture: skirting, center: [6.547, 2.3, 0.04], facing_deg: 180, size: [4.5, 0.08]}
  - {texture: skirting, center: [2.515, 4.547, 0.04], facing_deg: -90, size: [4.93, 0.08]}
  - {texture: skirting, center: [6.285, 4.547, 0.04], facing_deg: -90, size: [0.53, 0.08]}
  - {texture: skirting, center: [9.3, 0.053, 0.04], facing_deg: 90, size: [5.3, 0.08]}
  - {texture: skirting, center: [6.653, 2.3, 0.04], facing_deg: 0, size: [4.5, 0.08]}
  - {texture: skirting, center: [11.947, 2.3, 0.04], facing_deg: 180, size: [4.5, 0.08]}
  - {texture: skirting, center: [7.365, 4.547, 0.04], facing_deg: -90, size: [1.43, 0.08]}
  - {texture: skirting, center: [10.535, 4.547, 0.04], facing_deg: -90, size: [2.83, 0.08]}
  - {texture: skirting, center: [2.515, 4.653, 0.04], facing_deg: 90, size: [4.93, 0.08]}
  - {texture: skirting, center: [7.05, 4.653, 0.04], facing_deg: 90, size: [2.06, 0.08]}
  - {texture: skirting, center: [9.335, 4.653, 0.04], facing_deg: 90, size: [0.43, 0.08]}
  - {texture: skirting, center: [1.215, 6.097, 0.04], facing_deg: -90, size: [2.33, 0.08]}
  - {texture: skirting, center: [4.35, 6.097, 0.04], facing_deg: -90, size: [1.86, 0.08]}
  - {texture: skirting, center: [6.5, 6.097, 0.04], facing_deg: -90, size: [0.56, 0.08]}
  - {texture: skirting, center: [8.685, 6.097, 0.04], facing_deg: -90, size: [1.73, 0.08]}
  - {texture: skirting, center: [0.053, 4.777, 0.04], facing_deg: 0, size: [0.255, 0.08]}
  - {texture: skirting, center: [0.053, 5.973, 0.04], facing_deg: 0, size: [0.255, 0.08]}
  - {texture: skirting, center: [9.547, 4.777, 0.04], facing_deg: 180, size: [0.255, 0.08]}
  - {texture: skirting, center: [9.547, 5.973, 0.04], facing_deg: 180, size: [0.255, 0.08]}
  - {texture: skirting, center: [2.55, 9.597, 0.04], facing_deg: -90, size: [5, 0.08]}
  - {texture: skirting, center: [0.053, 7.9, 0.04], facing_deg: 0, size: [3.4, 0.08]}
  - {texture: skirting, center: [5.047, 7.9, 0.04], facing_deg: 180, size: [3.4, 0.08]}
  - {texture: skirting, center: [1.215, 6.203, 0.04], facing_deg: 90, size: [2.33, 0.08]}
  - {texture: skirting, center: [4.235, 6.203, 0.04], facing_deg: 90, size: [1.63, 0.08]}
  - {texture: skirting, center: [8, 9.597, 0.04], facing_deg: -90, size: [3.1, 0.08]}
  - {texture: skirting, center: [6.453, 7.9, 0.04], facing_deg: 0, size: [3.4, 0.08]}
  - {texture: skirting, center: [9.547, 7.9, 0.04], facing_deg: 180, size: [3.4, 0.08]}
  - {texture: skirting, center: [6.615, 6.203, 0.04], facing_deg: 90, size: [0.33, 0.08]}
  - {texture: skirting, center: [8.685, 6.203, 0.04], facing_deg: 90, size: [1.73, 0.08]}
  # --- Furniture fronts: gaps (dark lines) and handles ---
  - {texture: gap, center: [7.254, 0.7, 0.45], facing_deg: 0, size: [0.004, 0.8]}
  - {texture: gap, center: [7.254, 1.3, 0.45], facing_deg: 0, size: [0.004, 0.8]}
  - {texture: gap, center: [7.254, 1.9, 0.45], facing_deg: 0, size: [0.004, 0.8]}
  - {texture: gap, center: [7.254, 2.5, 0.45], facing_deg: 0, size: [0.004, 0.8]}
  - {texture: gap, center: [7.254, 3.1, 0.45], facing_deg: 0, size: [0.004, 0.8]}
  - {texture: gap, center: [7.254, 1.9, 0.7], facing_deg: 0, size: [2.4, 0.004]}
  - {texture: handle, center: [7.256, 1, 0.78], facing_deg: 0, size: [0.14, 0.02]}
  - {texture: handle, center: [7.256, 1.6, 0.78], facing_deg: 0, size: [0.14, 0.02]}
  - {texture: handle, center: [7.256, 2.2, 0.78], facing_deg: 0, size: [0.14, 0.02]}
  - {texture: handle, center: [7.256, 2.8, 0.78], facing_deg: 0, size: [0.14, 0.02]}
  - {texture: worktop, center: [7.256, 1.625, 0.88], facing_deg: 0, size: [3.15, 0.04]}
  - {texture: worktop, center: [7.625, 0.656, 0.88], facing_deg: 90, size: [0.75, 0.04]}
  - {texture: gap, center: [7.625, 0.654, 0.45], facing_deg: 90, size: [0.004, 0.8]}
  - {texture: gap, center: [7.304, 3.9, 1.05], facing_deg: 0, size: [0.004, 2.08]}
  - {texture: gap, center: [7.304, 3.6, 0.85], facing_deg: 0, size: [0.58, 0.004]}
  - {texture: handle, center: [7.306, 3.85, 1.2], facing_deg: 0, size: [0.02, 0.3]}
  - {texture: handle, center: [7.306, 3.95, 1.2], facing_deg: 0, size: [0.02, 0.3]}
  - {texture: splash, center: [6.654, 0.36, 1.2], facing_deg: 0, size: [0.62, 0.6]}
  - {texture: splash, center: [6.654, 0.98, 1.2], facing_deg: 0, size: [0.62, 0.6]}
  - {texture: splash, center: [6.654, 1.6, 1.2], facing_deg: 0, size: [0.62, 0.6]}
  - {texture: splash, center: [6.654, 2.22, 1.2], facing_deg: 0, size: [0.62, 0.6]}
  - {texture: splash, center: [6.654, 2.84, 1.2], facing_deg: 0, size: [0.62, 0.6]}
  - {texture: gap, center: [4.456, 7.1, 1.1], facing_deg: 180, size: [0.004, 2.16]}
  - {texture: gap, center: [4.456, 7.6, 1.1], facing_deg: 180, size: [0.004, 2.16]}
  - {texture: gap, center: [4.456, 8.1, 1.1], facing_deg: 180, size: [0.004, 2.16]}
  - {texture: handle, center: [4.454, 7.05, 1.1], facing_deg: 180, size: [0.02, 0.3]}
  - {texture: handle, center: [4.454, 7.15, 1.1], facing_deg: 180, size: [0.02, 0.3]}
  - {texture: handle, center: [4.454, 8.05, 1.1], facing_deg: 180, size: [0.02, 0.3]}
  - {texture: handle, center: [4.454, 8.15, 1.1], facing_deg: 180, size: [0.02, 0.3]}
  - {texture: gap, center: [0.9, 6.654, 0.3], facing_deg: 90, size: [1.18, 0.004]}
  - {texture: gap, center: [0.9, 6.654, 0.57], facing_deg: 90, size: [1.18, 0.004]}
  - {texture: handle, center: [0.9, 6.656, 0.16], facing_deg: 90, size: [0.2, 0.02]}
  - {texture: handle, center: [0.9, 6.656, 0.44], facing_deg: 90, size: [0.2, 0.02]}
  - {texture: handle, center: [0.9, 6.656, 0.71], facing_deg: 90, size: [0.2, 0.02]}
  - {texture: gap, center: [0.8, 4.954, 0.5], facing_deg: 90, size: [0.004, 0.96]}

boxes:
  # living room door: opening x 5.05-5.95 in the wall y = 4.6, white linings
  - {center: [5.062, 4.6], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  - {center: [5.938, 4.6], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  # kitchen door: opening x 8.15-9.05 in the wall y = 4.6, white linings
  - {center: [8.162, 4.6], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  - {center: [9.037, 4.6], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  # bedroom door: opening x 2.45-3.35 in the wall y = 6.15, white linings
  - {center: [2.462, 6.15], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  - {center: [3.337, 6.15], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  # study door: opening x 6.85-7.75 in the wall y = 6.15, white linings
  - {center: [6.862, 6.15], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  - {center: [7.737, 6.15], size: [0.025, 0.12, 2.05], texture: trim, tile: 0.5}
  # Living room: TV unit, rug with a coffee table, sofa facing the TV, bookshelf, plant
  - {center: [0.25, 2.2], size: [0.4, 1.6, 0.5], texture: oak, tile: 1}   # TV unit
  - {center: [2.35, 2.15], size: [1.6, 1.6, 0.012], texture: rug_l, tile: 1.6}   # rug (1.2 cm high)
  - {center: [2.35, 2.15], size: [0.7, 0.6, 0.42], texture: oak, tile: 1}   # coffee table
  - {center: [3.65, 2.15], size: [0.7, 1.34, 0.42], texture: fabric, tile: 0.7}   # sofa: seat
  - {center: [4.1, 2.15], size: [0.2, 1.7, 0.85], texture: fabric, tile: 0.7}   # sofa: back
  - {center: [3.65, 1.39], size: [0.7, 0.18, 0.62], texture: fabric, tile: 0.7}   # sofa: arm
  - {center: [3.65, 2.91], size: [0.7, 0.18, 0.62], texture: fabric, tile: 0.7}   # sofa: arm
  - {center: [2.8, 4.4], size: [0.8, 0.3, 2], texture: books, tile: [0.8, 0.4]}   # bookshelf (the same as the study's)
  - {center: [6.25, 0.35], size: [0.4, 0.4, 0.45], texture: pot, tile: 0.5}   # plant: pot
  - {center: [6.25, 0.35], size: [0.36, 0.36, 1.25], texture: plant, tile: 0.5}   # plant: foliage
  # Kitchen-diner: units along the west wall (and round the corner), tall units, dining table, 4 chairs
  - {center: [6.95, 1.625], size: [0.6, 3.15, 0.9], texture: white, tile: 1}   # base units, west wall
  - {center: [7.625, 0.35], size: [0.75, 0.6, 0.9], texture: white, tile: 1}   # base units, south wall
  - {center: [6.975, 3.9], size: [0.65, 1.2, 2.1], texture: white, tile: 1}   # tall units: fridge-freezer, oven housing
  - {center: [9.9, 2.25], size: [1.4, 0.8, 0.75], texture: oak, tile: 1}   # dining table
  - {center: [9.55, 1.6], size: [0.42, 0.42, 0.45], texture: oak, tile: 1}   # chair (seat)
  - {center: [9.55, 1.417], size: [0.4, 0.045, 0.9], texture: oak, tile: 1}   # chair (back)
  - {center: [9.55, 2.9], size: [0.42, 0.42, 0.45], texture: oak, tile: 1}   # chair (seat)
  - {center: [9.55, 3.083], size: [0.4, 0.045, 0.9], texture: oak, tile: 1}   # chair (back)
  - {center: [10.25, 1.6], size: [0.42, 0.42, 0.45], texture: oak, tile: 1}   # chair (seat)
  - {center: [10.25, 1.417], size: [0.4, 0.045, 0.9], texture: oak, tile: 1}   # chair (back)
  - {center: [10.25, 2.9], size: [0.42, 0.42, 0.45], texture: oak, tile: 1}   # chair (seat)
  - {center: [10.25, 3.083], size: [0.4, 0.045, 0.9], texture: oak, tile: 1}   # chair (back)
  # Hallway: shoe cabinet, coats on hooks
  - {center: [0.8, 4.8], size: [1, 0.3, 1], texture: white, tile: 1}
  - {center: [0.75, 5.925], size: [0.9, 0.35, 1.7], texture: coats, tile: 0.6}
  # Bedroom: bed (headboard on the north wall), two bedside tables, wardrobe, chest of drawers, rug
  - {center: [1.3, 8.5], size: [1.6, 2, 0.5], texture: duvet, tile: 1}   # bed
  - {center: [1.3, 9.55], size: [1.7, 0.1, 1.05], texture: headboard, tile: 0.8}   # headboard
  - {center: [0.25, 9.275], size: [0.4, 0.45, 0.5], texture: oak, tile: 1}   # bedside table
  - {center: [2.375, 9.325], size: [0.45, 0.45, 0.5], texture: oak, tile: 1}   # bedside table
  - {center: [4.755, 7.6], size: [0.59, 2, 2.2], texture: white, tile: 1}   # wardrobe (east wall)
  - {center: [0.9, 6.425], size: [1.2, 0.45, 0.85], texture: white, tile: 1}   # chest of drawers
  - {center: [1.35, 7.1], size: [1.7, 0.5, 0.012], texture: rug_b, tile: [1.7, 1]}   # striped rug (1.2 cm high)
  # Study: desk (east wall), bookshelf (the same as the living room's)
  - {center: [9.21, 7.7], size: [0.68, 1.4, 0.75], texture: oak, tile: 1}   # desk
  - {center: [6.6, 7.6], size: [0.3, 0.8, 2], texture: books, tile: [0.8, 0.4]}   # bookshelf

lights:
  # ceiling lights (one or two a room) at 2.3 m
  - {position: [3.0, 2.2, 2.3], intensity: 0.35, range: 2.5}     # living room
  - {position: [9.9, 2.25, 2.3], intensity: 0.35, range: 2.5}    # kitchen, over the table
  - {position: [7.8, 1.5, 2.3], intensity: 0.3, range: 2.5}      # kitchen, over the units
  - {position: [2.5, 5.375, 2.3], intensity: 0.3, range: 2.0}    # hallway
  - {position: [7.0, 5.375, 2.3], intensity: 0.3, range: 2.0}    # hallway
  - {position: [2.6, 7.9, 2.3], intensity: 0.3, range: 2.5}      # bedroom
  - {position: [8.0, 7.9, 2.3], intensity: 0.3, range: 2.5}      # study
  # daylight: one light 0.75 m inside each window, at its centre height
  - {position: [1.7, 0.8, 1.55], intensity: 0.3, range: 2.0}
  - {position: [4.5, 0.8, 1.55], intensity: 0.3, range: 2.0}
  - {position: [10.0, 0.8, 1.55], intensity: 0.3, range: 2.0}
  - {position: [11.2, 2.2, 1.55], intensity: 0.3, range: 2.0}
  - {position: [3.7, 8.85, 1.55], intensity: 0.25, range: 2.0}
  - {position: [8.0, 8.85, 1.55], intensity: 0.25, range: 2.0}
