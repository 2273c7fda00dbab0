# A straight corridor, 14 m long (x in [0, 14]) and 2.2 m wide (y in [0, 2.2]),
# closed at both ends, for long straight routes (share/paths/corridor_straight.yaml).
# Every wall has its own texture; posters alternate on both sides.
name: long corridor
ambient: 0.45
spawn: {x: 1.5, y: 1.1, yaw_deg: 0}
textures:
  left1:   {generator: shapes, seed: 51, size: [2048, 768], color_a: [200, 185, 150], color_b: [60, 50, 45]}
  left2:   {generator: shapes, seed: 56, size: [2048, 768], color_a: [190, 200, 150], color_b: [50, 60, 45]}
  right1:  {generator: shapes, seed: 52, size: [2048, 768], color_a: [150, 175, 205], color_b: [40, 50, 70]}
  right2:  {generator: shapes, seed: 57, size: [2048, 768], color_a: [180, 160, 205], color_b: [50, 40, 70]}
  ends:    {generator: brick,  seed: 53, size: [1024, 1024], color_a: [165, 75, 55], color_b: [200, 195, 185], scale: 0.6}
  floor:   {generator: tiles,  seed: 54, size: [1024, 1024], color_a: [200, 190, 175], color_b: [45, 45, 50]}
  ceiling: {generator: noise,  seed: 55, size: [512, 512], color_a: [235, 235, 230], color_b: [120, 120, 125], scale: 0.5}
  klimt:   {file: klimt.png}
  solvay:  {file: solvay.png}
  p1: {generator: shapes, seed: 61, size: [512, 512], color_a: [240, 240, 240], color_b: [20, 20, 20]}
  p2: {generator: shapes, seed: 62, size: [512, 512], color_a: [250, 220, 60], color_b: [30, 30, 120]}
  p3: {generator: shapes, seed: 63, size: [512, 512], color_a: [230, 90, 70], color_b: [20, 40, 30]}
  p4: {generator: noise,  seed: 64, size: [512, 512], color_a: [255, 255, 255], color_b: [0, 0, 0], scale: 0.5}
defaults: {wall_height: 2.5, wall_thickness: 0.1}
walls:
  - {from: [0, 2.2], to: [7, 2.2], texture: left1, tile: [7, 2.5]}
  - {from: [7, 2.2], to: [14, 2.2], texture: left2, tile: [7, 2.5]}
  - {from: [14, 0], to: [7, 0], texture: right2, tile: [7, 2.5]}
  - {from: [7, 0], to: [0, 0], texture: right1, tile: [7, 2.5]}
  - {from: [0, 0], to: [0, 2.2], texture: ends, tile: 2.5}
  - {from: [14, 2.2], to: [14, 0], texture: ends, tile: 2.5}
floor: {texture: floor, tile: 1.6}
ceiling: {texture: ceiling, tile: 2.0, height: 2.5}
posters:
  - {texture: klimt,  center: [3.0, 2.145, 1.0],  facing_deg: -90, size: [0.9, 0.9]}
  - {texture: p1,     center: [5.5, 0.055, 0.9],  facing_deg: 90,  size: [0.8, 0.8]}
  - {texture: solvay, center: [8.0, 2.145, 1.0],  facing_deg: -90, size: [1.3, 0.9]}
  - {texture: p2,     center: [10.5, 0.055, 0.9], facing_deg: 90,  size: [0.8, 0.8]}
  - {texture: p3,     center: [12.5, 2.145, 0.9], facing_deg: -90, size: [0.8, 0.8]}
  - {texture: p4,     center: [13.945, 1.1, 1.0], facing_deg: 180, size: [1.0, 1.0]}
lights:
  - {position: [2.5, 1.1, 2.4], intensity: 0.5, range: 3.0}
  - {position: [7.0, 1.1, 2.4], intensity: 0.5, range: 3.0}
  - {position: [11.5, 1.1, 2.4], intensity: 0.5, range: 3.0}
