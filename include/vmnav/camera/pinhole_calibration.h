#pragma once
/// @file
/// A pinhole calibration in the form middleware camera drivers publish it
/// (ROS's sensor_msgs/CameraInfo: K, the distortion model and D), converted to
/// the unified camera model.

#include <array>
#include <string>
#include <vector>

#include "vmnav/camera/central_camera.h"

namespace vmnav {

/// A pinhole calibration: the fields of a sensor_msgs/CameraInfo that define the
/// intrinsics, with nothing of ROS in them.
struct PinholeCalibration {
  int width = 0;                ///< image width (px)
  int height = 0;               ///< image height (px)
  std::array<double, 9> K{};    ///< row-major [fx s u0; 0 fy v0; 0 0 1] (px)
  /// "plumb_bob" (D = k1, k2, p1, p2, k3) or "rational_polynomial" (D = k1, k2,
  /// p1, p2, k3, k4, k5, k6); empty with no or all-zero coefficients.
  std::string distortion_model;
  std::vector<double> D;        ///< distortion coefficients (dimensionless), in that order
  int binning_x = 0;            ///< 0 or 1: no binning (others are refused)
  int binning_y = 0;            ///< 0 or 1: no binning
  // Region of interest (px): all zero, or the full image (others are refused).
  int roi_x_offset = 0;  ///< (px) left edge of the region of interest
  int roi_y_offset = 0;  ///< (px) top edge of the region of interest
  int roi_width = 0;     ///< (px) 0, or the image width
  int roi_height = 0;    ///< (px) 0, or the image height
};

/// The CentralCamera (xi = 0) of a pinhole calibration: focal lengths, skew and
/// principal point from K, distortion k1, k2, p1, p2 from D. vmnav's model has
/// no k3..k6, so those must be zero; other distortion models (equidistant...),
/// binning, a partial region of interest, a K that is not upper triangular with
/// K[8] = 1, or bad intrinsics throw InputError naming `source` and the field.
/// An omnidirectional camera needs xi: give it a vmnav camera file instead.
CentralCamera cameraFromPinhole(const PinholeCalibration& calibration, const std::string& source = "camera_info");

}  // namespace vmnav
