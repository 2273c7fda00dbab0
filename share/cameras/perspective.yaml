# vmnav camera: a 640x480 gray perspective camera with a ~87 deg diagonal field
# of view (like the paper's 1/3" VGA sensor and miniature lens), mounted 0.30 m
# above the axle midpoint, 0.10 m forward, looking forward.
vmnav_camera: 1
name: perspective
intrinsics:
  image_width: 640
  image_height: 480
  xi: 0.0            # pinhole
  gx: 421.5          # px: diagonal half-FOV atan(400/421.5) = 43.5 deg
  gy: 421.5          # px
  s: 0.0
  u0: 319.5          # px (pixel centres at integers)
  v0: 239.5          # px
  distortion: [0.0, 0.0, 0.0, 0.0]
rMc:
  translation: [0.10, 0.0, 0.30]            # m, camera centre in the robot frame
  rotation: [0, 0, 1,  -1, 0, 0,  0, -1, 0] # row-major rRc: z_c = x_r, x_c = -y_r, y_c = -z_r
