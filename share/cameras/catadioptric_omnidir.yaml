%YAML:1.0
---
# The catadioptric preset's intrinsics in the cv::omnidir calibration format.
image_width: 640
image_height: 640
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 173.2, 0., 319.5, 0., 173.2, 319.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ 0., 0., 0., 0. ]
xi: 1.0
min_elevation_deg: -55.0
max_elevation_deg: 30.0
