#pragma once
/// @file
/// A robot run recorded in a ROS 1 bag: its camera images as an ImageSource,
/// its odometry as an OdometryTrack, its camera_info, other poses. The header
/// holds nothing of ROS: the apps include it when vmnav is built with ROS
/// (VMNAV_WITH_ROSBAG).

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/robot/odometry_track.h"

namespace vmnav {

/// Which topics of a bag make the run, and the checks on its images.
struct BagRunOptions {
  /// The camera images: sensor_msgs/Image (any encoding cv_bridge turns into
  /// mono8) or sensor_msgs/CompressedImage. Required.
  std::string image_topic;
  /// The wheel odometry: nav_msgs/Odometry (x, y and the yaw of `pose.pose`, on
  /// the images' clock). Empty: the run has no odometry.
  std::string odometry_topic;
  /// The span of the bag read, in seconds after its first message by record
  /// time (as `rosbag play --start` and `--duration`): the images recorded in
  /// [segment_start, segment_end] (robot/run_segments.h). The odometry is read
  /// whole. Default: the whole bag.
  double segment_start = 0.0;
  double segment_end = std::numeric_limits<double>::infinity();  ///< see segment_start (s)
  int expected_width = 0;   ///< when > 0, every image must have this width (px)
  int expected_height = 0;  ///< when > 0, every image must have this height (px)
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Reads a run from a bag with rosbag::View. Every message is stamped with its
/// header's stamp, or its record time in the bag when the stamp is zero (unset);
/// images come in the bag's time order. The constructor checks the bag and the
/// topics, and reads the odometry; it throws InputError,
/// naming the bag, the topic option and the value, on a bag that cannot be
/// opened, a topic the bag does not hold (the message lists those it holds), a
/// topic of another type, a topic without messages, odometry stamps that do not
/// increase, a segment that holds no image. An image that cannot be converted to mono8 or has the wrong size
/// throws InputError from next(), naming its index and stamp.
class BagRun : public ImageSource {
 public:
  /// Opens `path` and checks it against `options` (validated here).
  BagRun(const std::string& path, const BagRunOptions& options);
  ~BagRun() override;
  BagRun(const BagRun&) = delete;
  BagRun& operator=(const BagRun&) = delete;

  /// The next image (8-bit gray), in time order; nullopt after the last one.
  std::optional<Frame> next() override;
  /// The bag file.
  const std::string& path() const;
  /// Number of images on the image topic.
  int imageCount() const;
  /// The odometry, when `odometry_topic` was given.
  const std::optional<OdometryTrack>& odometry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The planar poses of a nav_msgs/Odometry topic of bag `path` (x, y and the yaw
/// of `pose.pose`; stamps as in BagRun), in time order: e.g. a ground-truth pose
/// recorded beside the run, for evaluation only. `option` names the topic's
/// option in error messages; throws InputError as BagRun does.
std::vector<Odometry> readBagPoses(const std::string& path, const std::string& topic,
                                   const std::string& option = "--odom-topic");

/// The first message of the sensor_msgs/CameraInfo topic `topic` of bag `path`
/// (for cameraFromPinhole()); throws InputError as BagRun does, naming
/// `--camera-info-topic`.
PinholeCalibration readBagCameraInfo(const std::string& path, const std::string& topic);

}  // namespace vmnav
