#pragma once
// A node's camera intrinsics from the robot's camera_info topic, written once
// for the navigate and teach nodes: with ~use_camera_info, the first
// sensor_msgs/CameraInfo on `camera_info` within ~camera_info_wait seconds.

#include <optional>
#include <string>

#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/CameraInfo.h>

#include "ros_messages.h"
#include "vmnav/camera/central_camera.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/core/error.h"

namespace vmnav::ros_node {

/// The camera of the first CameraInfo on `camera_info` (resolved by `nh`) when
/// the private parameter ~use_camera_info (of `pnh`) is true; nullopt when it
/// is false. Throws InputError naming the topic when none comes within
/// ~camera_info_wait (s, default 5).
inline std::optional<CentralCamera> cameraFromCameraInfo(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  bool use_camera_info = false;
  double camera_info_wait = 5.0;
  pnh.param("use_camera_info", use_camera_info, false);
  pnh.param("camera_info_wait", camera_info_wait, 5.0);
  if (!use_camera_info) return std::nullopt;
  const std::string topic = nh.resolveName("camera_info");
  const auto info = ros::topic::waitForMessage<sensor_msgs::CameraInfo>("camera_info", nh,
                                                                        ros::Duration(camera_info_wait));
  if (!info)
    throw InputError(topic, "", "no CameraInfo within ~camera_info_wait = " + std::to_string(camera_info_wait) + " s");
  return cameraFromPinhole(ros_messages::calibrationOf(*info), topic);
}

}  // namespace vmnav::ros_node
