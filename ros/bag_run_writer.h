#pragma once
/// @file
/// Writing a robot run to a ROS 1 bag (rosbag::Bag, no rosmaster): mono8
/// images, odometry, camera_info, and a ground-truth pose for evaluation. What
/// BagRun reads back. The header holds nothing of ROS.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/robot/drive.h"

namespace vmnav {

/// The topics a BagRunWriter writes.
struct BagRunTopics {
  std::string image = "/camera/image_raw";          ///< sensor_msgs/Image, mono8
  std::string odometry = "/odom";                   ///< nav_msgs/Odometry, frame `odom`, child `base_link`
  std::string camera_info = "/camera/camera_info";  ///< sensor_msgs/CameraInfo (perspective cameras only)
  std::string truth = "/ground_truth";              ///< nav_msgs/Odometry, frame `world`: evaluation only
  /// Throws InputError naming every empty or duplicated topic.
  void validate() const;
};

/// Writes one run to `<path>.part` (LZ4-compressed chunks), renamed to `path` by
/// close(): a bag that is there is complete. Every message's header stamp and its record time in the
/// bag are the time given (s, > 0: a zero stamp reads as unset).
class BagRunWriter {
 public:
  /// Opens `<path>.part` for writing (throws InputError when it cannot).
  BagRunWriter(const std::string& path, const BagRunTopics& topics = {});
  /// Removes `<path>.part` when close() was not called.
  ~BagRunWriter();
  BagRunWriter(const BagRunWriter&) = delete;
  BagRunWriter& operator=(const BagRunWriter&) = delete;

  /// An 8-bit gray image at time `t` (s).
  void writeImage(double t, const cv::Mat& gray);
  /// The odometry `o` (its own timestamp, s).
  void writeOdometry(const Odometry& o);
  /// The camera_info of a perspective camera at time `t` (s): K, plumb_bob D =
  /// (k1, k2, p1, p2, 0). Returns false, writing nothing, for a camera with xi != 0
  /// (CameraInfo has no xi).
  bool writeCameraInfo(double t, const CentralCamera& camera);
  /// A ground-truth pose `wPr` (m, m, rad) at time `t` (s), on the truth topic.
  void writeTruth(double t, const PlanarPose& wPr);
  /// Closes the bag and renames it to its path.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
