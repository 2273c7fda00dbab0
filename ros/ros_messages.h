#pragma once
// Conversions between ROS 1 messages and vmnav's types, shared by the nodes
// (navigate, teach, sim) and the bag library: header-only, private to ros/.

#include <cmath>
#include <cstdint>

#include <geometry_msgs/Quaternion.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <std_msgs/Header.h>

#include "vmnav/camera/central_camera.h"
#include "vmnav/camera/pinhole_calibration.h"

namespace vmnav::ros_messages {

/// Yaw (rad) of a quaternion, about z.
inline double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// A message's stamp (s), or `fallback` when the driver leaves it zero.
inline double stampOr(const std_msgs::Header& header, const ros::Time& fallback) {
  return header.stamp.isZero() ? fallback.toSec() : header.stamp.toSec();
}

/// The calibration a CameraInfo message states (for cameraFromPinhole()).
inline PinholeCalibration calibrationOf(const sensor_msgs::CameraInfo& info) {
  PinholeCalibration c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  for (int i = 0; i < 9; ++i) c.K[i] = info.K[i];
  c.distortion_model = info.distortion_model;
  c.D = info.D;
  c.binning_x = static_cast<int>(info.binning_x);
  c.binning_y = static_cast<int>(info.binning_y);
  c.roi_x_offset = static_cast<int>(info.roi.x_offset);
  c.roi_y_offset = static_cast<int>(info.roi.y_offset);
  c.roi_width = static_cast<int>(info.roi.width);
  c.roi_height = static_cast<int>(info.roi.height);
  return c;
}

/// The CameraInfo of a perspective camera (plumb_bob; CameraInfo has no xi, so
/// call it for perspective cameras only), stamped `stamp`, frame "camera".
inline sensor_msgs::CameraInfo cameraInfoOf(const CentralCamera& camera, const ros::Time& stamp) {
  const CentralCameraParameters& p = camera.parameters();
  sensor_msgs::CameraInfo m;
  m.header.stamp = stamp;
  m.header.frame_id = "camera";
  m.width = static_cast<std::uint32_t>(p.width);
  m.height = static_cast<std::uint32_t>(p.height);
  m.distortion_model = "plumb_bob";
  m.D = {p.distortion.k1, p.distortion.k2, p.distortion.p1, p.distortion.p2, 0.0};
  m.K = {p.gx, p.s, p.u0, 0.0, p.gy, p.v0, 0.0, 0.0, 1.0};
  m.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.P = {p.gx, p.s, p.u0, 0.0, 0.0, p.gy, p.v0, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

}  // namespace vmnav::ros_messages
