# The default vmnav world, after the paper's Fig. 2: two rooms joined by a
# corridor, 12 m x 8 m overall. Room A: x in [0, 5], y in [0, 8]; corridor:
# x in [5, 7], y in [3, 5] (2 m wide); room B: x in [7, 12], y in [0, 8].
# Walls are 2.5 m high, 0.1 m thick, centred on the segments below (their faces
# are 0.05 m from the lines). Every surface is textured; posters are 5 mm in
# front of the wall faces. Format: share/worlds/README.md.
name: two rooms and a corridor
ambient: 0.45
spawn: {x: 2.0, y: 1.3, yaw_deg: 0}

textures:
  # Real photographs (share/textures/LICENSE.md).
  klimt:  {file: klimt.png}
  solvay: {file: solvay.png}
  # Walls: generated, each wall its own picture, one repeat per wall (about 300 px/m).
  a_south:  {generator: shapes, seed: 11, size: [1536, 768], color_a: [205, 185, 150], color_b: [70, 55, 45]}
  a_west:   {generator: brick,  seed: 12, size: [2048, 640], color_a: [165, 75, 55], color_b: [200, 195, 185], scale: 0.6}
  a_north:  {generator: shapes, seed: 13, size: [1536, 768], color_a: [150, 175, 205], color_b: [40, 50, 70]}
  a_east1:  {generator: wood,   seed: 14, size: [1024, 768], color_a: [190, 140, 90], color_b: [70, 45, 25]}
  a_east2:  {generator: wood,   seed: 24, size: [1024, 768], color_a: [180, 145, 100], color_b: [60, 45, 30]}
  corr_s:   {generator: shapes, seed: 15, size: [1024, 1024], color_a: [160, 200, 160], color_b: [40, 60, 40]}
  corr_n:   {generator: shapes, seed: 25, size: [1024, 1024], color_a: [150, 190, 170], color_b: [30, 50, 45]}
  b_south:  {generator: brick,  seed: 16, size: [1536, 768], color_a: [200, 170, 90], color_b: [90, 85, 80], scale: 0.7}
  b_east:   {generator: shapes, seed: 17, size: [2048, 640], color_a: [190, 150, 200], color_b: [55, 40, 60]}
  b_north:  {generator: shapes, seed: 18, size: [1536, 768], color_a: [210, 200, 140], color_b: [60, 70, 90]}
  b_west1:  {generator: wood,   seed: 19, size: [1024, 768], color_a: [170, 150, 120], color_b: [60, 50, 40], scale: 0.8}
  b_west2:  {generator: wood,   seed: 29, size: [1024, 768], color_a: [160, 150, 130], color_b: [50, 50, 45], scale: 0.8}
  floor:    {generator: tiles,  seed: 20, size: [1024, 1024], color_a: [200, 190, 175], color_b: [45, 45, 50]}
  ceiling:  {generator: noise,  seed: 21, size: [512, 512], color_a: [235, 235, 230], color_b: [120, 120, 125], scale: 0.5}
  crate:    {generator: wood,   seed: 22, size: [512, 512], color_a: [185, 150, 100], color_b: [80, 55, 30], scale: 0.75}
  # Posters: generated high-contrast pictures, all different.
  poster1:  {generator: shapes, seed: 31, size: [512, 512], color_a: [240, 240, 240], color_b: [20, 20, 20]}
  poster2:  {generator: shapes, seed: 32, size: [512, 512], color_a: [250, 220, 60], color_b: [30, 30, 120]}
  poster3:  {generator: shapes, seed: 33, size: [512, 512], color_a: [230, 90, 70], color_b: [20, 40, 30]}
  poster4:  {generator: noise,  seed: 34, size: [512, 512], color_a: [255, 255, 255], color_b: [0, 0, 0], scale: 0.5}
  poster5:  {generator: shapes, seed: 35, size: [512, 512], color_a: [120, 220, 250], color_b: [60, 20, 10]}
  poster6:  {generator: brick,  seed: 36, size: [512, 512], color_a: [60, 60, 200], color_b: [250, 250, 250], scale: 0.7}
  poster7:  {generator: shapes, seed: 37, size: [512, 512], color_a: [250, 250, 250], color_b: [120, 0, 60]}
  poster8:  {generator: shapes, seed: 38, size: [512, 512], color_a: [220, 250, 200], color_b: [10, 10, 60]}
  poster9:  {generator: noise,  seed: 39, size: [512, 512], color_a: [250, 230, 200], color_b: [40, 10, 0], scale: 0.4}
  poster10: {generator: shapes, seed: 40, size: [512, 512], color_a: [250, 200, 220], color_b: [0, 50, 50]}
  poster11: {generator: shapes, seed: 41, size: [512, 512], color_a: [255, 255, 200], color_b: [20, 20, 20]}
  poster12: {generator: shapes, seed: 42, size: [512, 512], color_a: [200, 255, 255], color_b: [90, 0, 0]}
  poster13: {generator: shapes, seed: 43, size: [512, 512], color_a: [255, 180, 80], color_b: [0, 0, 80]}
  poster14: {generator: tiles,  seed: 44, size: [512, 512], color_a: [255, 255, 255], color_b: [0, 0, 0], scale: 0.35}
  poster15: {generator: shapes, seed: 45, size: [512, 512], color_a: [240, 240, 255], color_b: [50, 20, 70]}

defaults: {wall_height: 2.5, wall_thickness: 0.1}

walls:
  # Room A
  - {from: [0, 0], to: [5, 0], texture: a_south, tile: [5, 2.5]}
  - {from: [5, 0], to: [5, 3], texture: a_east1, tile: [3.33, 2.5]}
  - {from: [5, 5], to: [5, 8], texture: a_east2, tile: [3.33, 2.5]}
  - {from: [5, 8], to: [0, 8], texture: a_north, tile: [5, 2.5]}
  - {from: [0, 8], to: [0, 0], texture: a_west, tile: [8, 2.5]}
  # Corridor (overlapping the rooms' walls at its ends)
  - {from: [4.95, 3], to: [7.05, 3], texture: corr_s, tile: 2.5}
  - {from: [7.05, 5], to: [4.95, 5], texture: corr_n, tile: 2.5}
  # Room B
  - {from: [7, 0], to: [12, 0], texture: b_south, tile: [5, 2.5]}
  - {from: [12, 0], to: [12, 8], texture: b_east, tile: [8, 2.5]}
  - {from: [12, 8], to: [7, 8], texture: b_north, tile: [5, 2.5]}
  - {from: [7, 8], to: [7, 5], texture: b_west1, tile: [3.33, 2.5]}
  - {from: [7, 3], to: [7, 0], texture: b_west2, tile: [3.33, 2.5]}

floor: {texture: floor, tile: 1.6}
ceiling: {texture: ceiling, tile: 2.0, height: 2.5}

posters:
  # Room A
  - {texture: klimt,   center: [2.0, 0.055, 1.0],   facing_deg: 90,  size: [1.0, 1.0]}
  - {texture: poster1, center: [4.0, 0.055, 0.9],   facing_deg: 90,  size: [0.8, 0.8]}
  - {texture: solvay,  center: [0.055, 2.5, 1.0],   facing_deg: 0,   size: [1.45, 1.0]}
  - {texture: poster2, center: [0.055, 5.5, 0.9],   facing_deg: 0,   size: [0.9, 0.9]}
  - {texture: poster3, center: [1.5, 7.945, 1.0],   facing_deg: -90, size: [1.0, 0.8]}
  - {texture: poster4, center: [3.5, 7.945, 0.9],   facing_deg: -90, size: [0.8, 0.8]}
  - {texture: poster5, center: [4.945, 1.5, 0.9],   facing_deg: 180, size: [0.9, 0.9]}
  - {texture: poster6, center: [4.945, 6.5, 1.0],   facing_deg: 180, size: [1.0, 0.8]}
  # Corridor
  - {texture: poster7, center: [6.0, 3.055, 0.9],   facing_deg: 90,  size: [0.8, 0.7]}
  - {texture: poster8, center: [6.0, 4.945, 0.9],   facing_deg: -90, size: [0.8, 0.7]}
  # Room B
  - {texture: poster9,  center: [7.055, 1.5, 1.0],  facing_deg: 0,   size: [0.9, 0.9]}
  - {texture: poster10, center: [7.055, 6.5, 1.0],  facing_deg: 0,   size: [0.9, 0.9]}
  - {texture: poster11, center: [9.0, 0.055, 1.0],  facing_deg: 90,  size: [1.0, 0.8]}
  - {texture: poster12, center: [11.0, 0.055, 0.9], facing_deg: 90,  size: [0.8, 0.8]}
  - {texture: poster13, center: [11.945, 2.5, 1.0], facing_deg: 180, size: [1.0, 1.0]}
  - {texture: poster14, center: [11.945, 5.5, 0.9], facing_deg: 180, size: [0.8, 0.8]}
  - {texture: poster15, center: [9.5, 7.945, 1.0],  facing_deg: -90, size: [1.2, 0.9]}

boxes:
  - {center: [2.0, 6.5], size: [0.6, 0.6, 0.8], yaw_deg: 20, texture: crate, tile: 0.6}
  - {center: [4.3, 7.3], size: [0.5, 0.8, 0.5], yaw_deg: 0, texture: crate, tile: 0.6}
  - {center: [4.4, 0.6], size: [0.5, 0.5, 0.6], yaw_deg: 10, texture: crate, tile: 0.6}
  - {center: [7.6, 7.4], size: [0.5, 0.5, 0.7], yaw_deg: -15, texture: crate, tile: 0.6}
  - {center: [8.2, 0.6], size: [0.6, 0.4, 0.5], yaw_deg: 5, texture: crate, tile: 0.6}

lights:
  - {position: [2.5, 2.0, 2.4], intensity: 0.6, range: 3.0}
  - {position: [2.5, 6.0, 2.4], intensity: 0.6, range: 3.0}
  - {position: [6.0, 4.0, 2.4], intensity: 0.5, range: 2.5}
  - {position: [9.5, 2.0, 2.4], intensity: 0.6, range: 3.0}
  - {position: [9.5, 6.0, 2.4], intensity: 0.6, range: 3.0}
