#pragma once
// A robot run recorded in a ROS 1 bag on the command line, shared by
// vmnav-teach and vmnav-navigate: --bag, --image-topic, --odom-topic. The bag
// library (ros/bag_run.h) is linked only when vmnav is built with ROS
// (VMNAV_WITH_ROSBAG); otherwise --bag exits with 2, saying so. Header-only,
// private to apps/.

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vmnav/core/error.h"

#ifdef VMNAV_WITH_ROSBAG
#include "bag_run.h"
#endif

namespace vmnav::app {

/// True when this build reads bags.
constexpr bool kWithRosbag =
#ifdef VMNAV_WITH_ROSBAG
    true;
#else
    false;
#endif

/// The bag options of one app.
struct BagArgs {
  std::vector<std::string> bags;  ///< the bag files (teach: one path each)
  std::string image_topic = "/camera/image_raw";  ///< sensor_msgs/Image or CompressedImage
  std::string odom_topic;   ///< nav_msgs/Odometry; empty: none
  std::string camera_info_topic;  ///< sensor_msgs/CameraInfo; empty: the --camera's intrinsics

  /// Adds the options to `cli`; `several`: --bag may be repeated.
  void add(CLI::App& cli, bool several, const std::string& bag_help) {
    auto* o = cli.add_option("--bag", bags, bag_help);
    if (!several) o->expected(1);
    cli.add_option("--image-topic", image_topic, "with --bag: the image topic (sensor_msgs/Image or "
                                                 "sensor_msgs/CompressedImage)")
        ->capture_default_str();
    cli.add_option("--odom-topic", odom_topic,
                   "with --bag: the odometry topic (nav_msgs/Odometry, x, y and yaw of pose.pose, stamped on the "
                   "images' clock); default: none");
    cli.add_option("--camera-info-topic", camera_info_topic,
                   "with --bag: take the intrinsics from the first sensor_msgs/CameraInfo of this topic (pinhole, "
                   "plumb_bob with k3 = 0); rMc stays --camera's");
  }
  /// True when --bag was given.
  bool given() const { return !bags.empty(); }
  /// Throws InputError when this build has no bag support (vmnav built without ROS 1).
  void requireSupport() const {
    if (given() && !kWithRosbag)
      throw InputError("--bag", "", "vmnav was built without ROS 1 (rosbag): rebuild with ROS 1 installed "
                                     "(scripts/setup.sh) and VMNAV_BUILD_ROS=ON, or give --images");
  }
  /// The name of the path a bag holds: its file name without the extension.
  static std::string pathName(const std::string& bag) { return std::filesystem::path(bag).stem().string(); }
};

}  // namespace vmnav::app
