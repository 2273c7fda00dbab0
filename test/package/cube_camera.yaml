# vmnav camera for the 384x288 ViSP "cube" image sequence (visp-images-data):
# a perspective camera, focal length scaled from share/cameras/perspective.yaml.
vmnav_camera: 1
name: cube_sequence
intrinsics:
  image_width: 384
  image_height: 288
  xi: 0.0
  gx: 252.9          # px
  gy: 252.9          # px
  s: 0.0
  u0: 191.5          # px
  v0: 143.5          # px
  distortion: [0.0, 0.0, 0.0, 0.0]
rMc:
  translation: [0.10, 0.0, 0.30]            # m
  rotation: [0, 0, 1,  -1, 0, 0,  0, -1, 0] # row-major rRc, camera looking forward
