#include "bag_run_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <cv_bridge/cv_bridge.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include "ros_messages.h"
#include "vmnav/core/error.h"

namespace vmnav {

namespace {

ros::Time rosTime(double t) {
  if (!(t > 0.0) || !std::isfinite(t)) throw InputError("bag", "stamp", "must be finite and > 0 s, got " + formatValue(t));
  return ros::Time(t);
}

nav_msgs::Odometry odometryMessage(double t, const PlanarPose& p, const std::string& frame, const std::string& child) {
  nav_msgs::Odometry m;
  m.header.stamp = rosTime(t);
  m.header.frame_id = frame;
  m.child_frame_id = child;
  m.pose.pose.position.x = p.x;
  m.pose.pose.position.y = p.y;
  m.pose.pose.orientation.z = std::sin(0.5 * p.yaw);
  m.pose.pose.orientation.w = std::cos(0.5 * p.yaw);
  return m;
}

}  // namespace

void BagRunTopics::validate() const {
  std::string bad;
  const std::pair<const char*, const std::string*> all[] = {
      {"image", &image}, {"odometry", &odometry}, {"camera_info", &camera_info}, {"truth", &truth}};
  for (std::size_t i = 0; i < 4; ++i) {
    if (all[i].second->empty()) bad += std::string(all[i].first) + ": must not be empty; ";
    for (std::size_t j = 0; j < i; ++j)
      if (*all[i].second == *all[j].second && !all[i].second->empty())
        bad += std::string(all[i].first) + ": '" + *all[i].second + "' is also " + all[j].first + "; ";
  }
  if (!bad.empty()) throw InputError("BagRunTopics", "", bad.substr(0, bad.size() - 2));
}

struct BagRunWriter::Impl {
  std::string path, part;
  BagRunTopics topics;
  rosbag::Bag bag;
  bool closed = false;
};

BagRunWriter::BagRunWriter(const std::string& path, const BagRunTopics& topics) : impl_(std::make_unique<Impl>()) {
  topics.validate();
  impl_->path = path;
  impl_->part = path + ".part";
  impl_->topics = topics;
  try {
    impl_->bag.open(impl_->part, rosbag::bagmode::Write);
    impl_->bag.setCompression(rosbag::compression::LZ4);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot write the bag: ") + e.what());
  }
}

BagRunWriter::~BagRunWriter() {
  if (impl_->closed) return;
  try {
    impl_->bag.close();
  } catch (...) {
  }
  std::error_code ec;
  std::filesystem::remove(impl_->part, ec);
}

void BagRunWriter::writeImage(double t, const cv::Mat& gray) {
  cv_bridge::CvImage image;
  image.header.stamp = rosTime(t);
  image.header.frame_id = "camera";
  image.encoding = sensor_msgs::image_encodings::MONO8;
  image.image = gray;
  impl_->bag.write(impl_->topics.image, image.header.stamp, *image.toImageMsg());
}

void BagRunWriter::writeOdometry(const Odometry& o) {
  nav_msgs::Odometry m = odometryMessage(o.timestamp, o.oPr, "odom", "base_link");
  impl_->bag.write(impl_->topics.odometry, m.header.stamp, m);
}

bool BagRunWriter::writeCameraInfo(double t, const CentralCamera& camera) {
  if (!camera.isPerspective()) return false;
  const sensor_msgs::CameraInfo m = ros_messages::cameraInfoOf(camera, rosTime(t));
  impl_->bag.write(impl_->topics.camera_info, m.header.stamp, m);
  return true;
}

void BagRunWriter::writeTruth(double t, const PlanarPose& wPr) {
  nav_msgs::Odometry m = odometryMessage(t, wPr, "world", "base_link");
  impl_->bag.write(impl_->topics.truth, m.header.stamp, m);
}

void BagRunWriter::close() {
  if (impl_->closed) return;
  impl_->bag.close();
  std::error_code ec;
  std::filesystem::rename(impl_->part, impl_->path, ec);
  if (ec) throw InputError(impl_->path, "", "cannot rename " + impl_->part + ": " + ec.message());
  impl_->closed = true;
}

}  // namespace vmnav
