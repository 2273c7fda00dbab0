# vmnav camera: a paraboloid-like catadioptric sensor (unified model, xi = 1),
# 640x640, 360 deg of azimuth. The mirror's viewpoint is 0.45 m above the axle
# midpoint, the sensor axis points down (the image centre sees the robot).
# Rays from 55 deg below the horizon (the robot and the camera itself: the dark
# centre) up to 30 deg above the horizon (the mirror's rim) are seen.
vmnav_camera: 1
name: catadioptric
intrinsics:
  image_width: 640
  image_height: 640
  xi: 1.0            # parabolic mirror
  gx: 173.2          # px: 30 deg above the horizon lands 300 px from the centre
  gy: 173.2          # px
  s: 0.0
  u0: 319.5          # px
  v0: 319.5          # px
  distortion: [0.0, 0.0, 0.0, 0.0]
  min_elevation_deg: -55.0
  max_elevation_deg: 30.0
rMc:
  translation: [0.0, 0.0, 0.45]              # m
  rotation: [0, -1, 0,  -1, 0, 0,  0, 0, -1] # row-major rRc: z_c = -z_r, x_c = -y_r, y_c = -x_r
