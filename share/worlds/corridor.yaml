# An institutional corridor: 30 m long (x in [0, 30]), 2.2 m wide (y in [0, 2.2]),
# 2.5 m high, between two lobbies of 4.5 m x 5 m where the robot turns round
# (west lobby: x in [-4.5, 0], y in [-1.4, 3.6]; east lobby: x in [30, 34.5]).
# 12 IDENTICAL doors (frame, veneer leaf, kick plate, handle: the same textures),
# every 4 m on each side, staggered by 2 m (south wall x = 3, 7, 11, 19, 23, 27;
# north wall x = 5, 9, 13, 17, 21, 25). Half-way (x = 15) a fire door across the
# corridor, held open: dark red steel frame (jambs and a 0.4 m header), two red
# leaves with glass vision panels folded back against the walls. Plain painted
# walls (6 grey levels), a smooth glossy vinyl floor: one grey with slightly
# brighter (12 levels) soft bands under the ceiling lights, every 3 m. Only 4
# pictures, all in the lobbies or at the fire door; a lift (west lobby) and a
# door to the stairs (east lobby). Walls are 0.1 m thick, centred on the
# segments below. See share/worlds/README.md, "Realistic interiors".
# Taught paths: share/paths/corridor.yaml.
name: institutional corridor
ambient: 0.3
spawn: {x: 1.0, y: 0.9, yaw_deg: 0}

textures:
  # Matt paint, pale cream: 6 grey levels, blobs of ~1 m.
  paint:   {generator: noise, seed: 201, size: [1024, 512], color_a: [216, 214, 198], color_b: [210, 208, 192], scale: 2.0}
  # Glossy vinyl: no grain; the texture is 8 texels per 3 m along x (bilinear:
  # soft 1.1 m bright bands with 0.4 m ramps, centred under the lights at
  # x = 1.5 + 3k; the floor's min x = -5.25 puts them there). Along y the
  # floor spans rows of one colour only (tile 40 m, floor max y = 8.1).
  vinyl:   {generator: checker, size: [8, 8], cells: 2, color_a: [166, 164, 158], color_b: [154, 152, 146]}
  ceiling: {generator: noise, seed: 202, size: [512, 512], color_a: [236, 236, 232], color_b: [226, 226, 222], scale: 0.2}
  # Doors: one light-oak veneer, grey steel frames, steel kick plates, aluminium handles.
  door:    {generator: wood,  seed: 203, size: [256, 512], color_a: [196, 164, 124], color_b: [166, 134, 96], scale: 1.5}
  frame:   {generator: solid, size: [64, 64], color_a: [120, 122, 126]}
  steel:   {generator: noise, seed: 208, size: [256, 512], color_a: [190, 192, 196], color_b: [176, 178, 182], scale: 0.1}
  kick:    {generator: solid, size: [16, 16], color_a: [178, 178, 182]}
  handle:  {generator: solid, size: [16, 16], color_a: [205, 205, 210]}
  # Fire door: red steel (4 levels), dark red-brown frame, dark glass.
  fire:    {generator: noise, seed: 204, size: [256, 512], color_a: [150, 42, 36], color_b: [144, 38, 32], scale: 1.0}
  fireframe: {generator: solid, size: [64, 64], color_a: [96, 40, 36]}
  glass:   {generator: noise, seed: 205, size: [64, 256], color_a: [70, 78, 84], color_b: [50, 56, 62], scale: 1.0}
  # Lobby furniture: a wooden bench, a plant in a pot (dark green foliage).
  bench:   {generator: wood,  seed: 206, size: [512, 256], color_a: [170, 130, 90], color_b: [130, 95, 60], scale: 1.0}
  plant:   {generator: noise, seed: 207, size: [256, 256], color_a: [70, 110, 60], color_b: [30, 60, 30], scale: 0.2}
  # Pictures (4).
  klimt:   {file: klimt.png}
  notices: {generator: shapes, seed: 210, size: [512, 384], color_a: [235, 230, 215], color_b: [150, 110, 70]}
  plan:    {generator: shapes, seed: 211, size: [512, 384], color_a: [250, 250, 245], color_b: [60, 60, 80], scale: 0.5}
  sign:    {generator: shapes, seed: 212, size: [128, 128], color_a: [240, 240, 255], color_b: [20, 50, 150], scale: 0.6}

defaults: {wall_height: 2.5, wall_thickness: 0.1}

walls:
  # Corridor
  - {from: [0, 0], to: [30, 0], texture: paint, tile: [4, 2.5]}
  - {from: [30, 2.2], to: [0, 2.2], texture: paint, tile: [4, 2.5]}
  # West lobby
  - {from: [0, 0], to: [0, -1.4], texture: paint, tile: [4, 2.5]}
  - {from: [0, -1.4], to: [-4.5, -1.4], texture: paint, tile: [4, 2.5]}
  - {from: [-4.5, -1.4], to: [-4.5, 3.6], texture: paint, tile: [4, 2.5]}
  - {from: [-4.5, 3.6], to: [0, 3.6], texture: paint, tile: [4, 2.5]}
  - {from: [0, 3.6], to: [0, 2.2], texture: paint, tile: [4, 2.5]}
  # East lobby
  - {from: [30, 2.2], to: [30, 3.6], texture: paint, tile: [4, 2.5]}
  - {from: [30, 3.6], to: [34.5, 3.6], texture: paint, tile: [4, 2.5]}
  - {from: [34.5, 3.6], to: [34.5, -1.4], texture: paint, tile: [4, 2.5]}
  - {from: [34.5, -1.4], to: [30, -1.4], texture: paint, tile: [4, 2.5]}
  - {from: [30, -1.4], to: [30, 0], texture: paint, tile: [4, 2.5]}

floor: {texture: vinyl, tile: [3, 40], min: [-5.25, -1.9], max: [35.25, 8.1]}
ceiling: {texture: ceiling, tile: 1.2, height: 2.5, brightness: 1.3}

posters:
  # --- Doors (all identical) ---
  # door, south wall, x = 3
  - {texture: frame,  center: [3, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [3, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [3, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [2.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, south wall, x = 7
  - {texture: frame,  center: [7, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [7, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [7, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [6.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, south wall, x = 11
  - {texture: frame,  center: [11, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [11, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [11, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [10.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, south wall, x = 19
  - {texture: frame,  center: [19, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [19, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [19, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [18.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, south wall, x = 23
  - {texture: frame,  center: [23, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [23, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [23, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [22.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, south wall, x = 27
  - {texture: frame,  center: [27, 0.054, 1.06], facing_deg: 90, size: [1.0, 2.12]}
  - {texture: door,   center: [27, 0.057, 1.03], facing_deg: 90, size: [0.9, 2.06]}
  - {texture: kick,   center: [27, 0.06, 0.13], facing_deg: 90, size: [0.86, 0.22]}
  - {texture: handle, center: [26.64, 0.06, 1.0],  facing_deg: 90, size: [0.14, 0.03]}
  # door, north wall, x = 5
  - {texture: frame,  center: [5, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [5, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [5, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [5.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # door, north wall, x = 9
  - {texture: frame,  center: [9, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [9, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [9, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [9.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # door, north wall, x = 13
  - {texture: frame,  center: [13, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [13, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [13, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [13.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # door, north wall, x = 17
  - {texture: frame,  center: [17, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [17, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [17, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [17.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # door, north wall, x = 21
  - {texture: frame,  center: [21, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [21, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [21, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [21.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # door, north wall, x = 25
  - {texture: frame,  center: [25, 2.146, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [25, 2.143, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [25, 2.14, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [25.36, 2.14, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # east lobby: the door to the stairs (the same door again), north wall
  - {texture: frame,  center: [32.6, 3.546, 1.06], facing_deg: -90, size: [1.0, 2.12]}
  - {texture: door,   center: [32.6, 3.543, 1.03], facing_deg: -90, size: [0.9, 2.06]}
  - {texture: kick,   center: [32.6, 3.54, 0.13], facing_deg: -90, size: [0.86, 0.22]}
  - {texture: handle, center: [32.96, 3.54, 1.0],  facing_deg: -90, size: [0.14, 0.03]}
  # west lobby: the lift, south wall (brushed steel doors in a steel frame)
  - {texture: frame, center: [-2.25, -1.346, 1.1],  facing_deg: 90, size: [1.3, 2.2]}
  - {texture: steel, center: [-2.25, -1.343, 1.05], facing_deg: 90, size: [1.1, 2.1]}
  - {texture: frame, center: [-2.25, -1.340, 1.05], facing_deg: 90, size: [0.01, 2.1]}
  - {texture: frame, center: [-1.45, -1.346, 1.2],  facing_deg: 90, size: [0.08, 0.16]}
  # --- Fire door header (x = 15, both faces), above the jambs ---
  - {texture: fireframe, center: [14.94, 1.1, 2.3], facing_deg: 180, size: [2.1, 0.4]}
  - {texture: fireframe, center: [15.06, 1.1, 2.3], facing_deg: 0,   size: [2.1, 0.4]}
  # Vision panels of the open leaves (on their corridor faces)
  - {texture: glass, center: [15.55, 0.104, 1.45], facing_deg: 90,  size: [0.22, 0.8]}
  - {texture: glass, center: [15.55, 2.096, 1.45], facing_deg: -90, size: [0.22, 0.8]}
  # --- Pictures (4) ---
  - {texture: sign,    center: [14.3, 2.145, 1.6],  facing_deg: -90, size: [0.2, 0.2]}    # "fire door keep shut"
  - {texture: notices, center: [-4.445, 1.1, 1.4],  facing_deg: 0,   size: [1.2, 0.9]}    # west lobby
  - {texture: klimt,   center: [-2.25, 3.545, 1.4], facing_deg: -90, size: [0.8, 0.8]}    # west lobby
  - {texture: plan,    center: [34.445, 1.1, 1.4],  facing_deg: 180, size: [1.0, 0.75]}   # east lobby: floor plan

boxes:
  # Fire door jambs: steel frame, 8 cm proud of the wall faces
  - {center: [15, 0.09], size: [0.12, 0.08, 2.1], texture: fireframe, tile: 0.5}
  - {center: [15, 2.11], size: [0.12, 0.08, 2.1], texture: fireframe, tile: 0.5}
  # Fire door leaves, held open flat against the walls (east of the frame)
  - {center: [15.51, 0.075], size: [0.9, 0.05, 2.05], texture: fire, tile: [0.9, 2.05]}
  - {center: [15.51, 2.125], size: [0.9, 0.05, 2.05], texture: fire, tile: [0.9, 2.05]}
  # Lobbies: a bench (west), a plant pot (east)
  - {center: [-2.25, 3.3], size: [1.6, 0.4, 0.45], texture: bench, tile: 1.0}
  - {center: [33.8, -0.9], size: [0.45, 0.45, 1.1], texture: plant, tile: 0.5}

lights:
  # Corridor: every 3 m on its centre line, over the floor's bright bands
  - {position: [1.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [4.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [7.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [10.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [13.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [16.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [19.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [22.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [25.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [28.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  # Lobbies
  - {position: [-1.5, -0.2, 2.3], intensity: 0.5, range: 2.0}
  - {position: [-1.5, 2.4, 2.3], intensity: 0.5, range: 2.0}
  - {position: [-3.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
  - {position: [31.5, -0.2, 2.3], intensity: 0.5, range: 2.0}
  - {position: [31.5, 2.4, 2.3], intensity: 0.5, range: 2.0}
  - {position: [33.5, 1.1, 2.3], intensity: 0.5, range: 2.0}
