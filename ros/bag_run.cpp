#include "bag_run.h"

#include <cmath>
#include <filesystem>
#include <map>

#include <cv_bridge/cv_bridge.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include "ros_messages.h"
#include "vmnav/core/error.h"

namespace vmnav {

namespace {

const char* kImageType = "sensor_msgs/Image";
const char* kCompressedType = "sensor_msgs/CompressedImage";
const char* kOdometryType = "nav_msgs/Odometry";
const char* kCameraInfoType = "sensor_msgs/CameraInfo";

/// Opens a bag for reading; InputError when it cannot be.
void openBag(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "", "bag file not found");
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot read the bag: ") + e.what());
  }
}

/// The type of every topic of the bag.
std::map<std::string, std::string> topicTypes(const rosbag::Bag& bag) {
  std::map<std::string, std::string> types;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  return types;
}

/// Checks that `topic` is in the bag with one of `accepted` types, and has
/// messages; returns its type.
std::string checkTopic(const rosbag::Bag& bag, const std::string& path, const std::string& option,
                       const std::string& topic, const std::vector<std::string>& accepted) {
  const std::map<std::string, std::string> types = topicTypes(bag);
  auto it = types.find(topic);
  if (it == types.end()) {
    std::string held;
    for (const auto& [t, ty] : types) held += (held.empty() ? "" : ", ") + t + " (" + ty + ")";
    throw InputError(path, option, "no topic '" + topic + "' in the bag; it holds: " + (held.empty() ? "none" : held));
  }
  bool ok = false;
  std::string want;
  for (const std::string& a : accepted) {
    ok = ok || it->second == a;
    want += (want.empty() ? "" : " or ") + a;
  }
  if (!ok) throw InputError(path, option, "topic '" + topic + "' is " + it->second + ", not " + want);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  if (view.size() == 0) throw InputError(path, option, "topic '" + topic + "' has no message");
  return it->second;
}

/// A message's stamp (s), or the time it was recorded when the driver left it zero.
double stampOf(const std_msgs::Header& header, const ros::Time& recorded) {
  return ros_messages::stampOr(header, recorded);
}

using ros_messages::yawOf;

std::vector<Odometry> readPoses(const rosbag::Bag& bag, const std::string& path, const std::string& option,
                                const std::string& topic) {
  checkTopic(bag, path, option, topic, {kOdometryType});
  std::vector<Odometry> poses;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    nav_msgs::Odometry::ConstPtr o = m.instantiate<nav_msgs::Odometry>();
    if (!o) throw InputError(path, option, "message " + std::to_string(poses.size()) + " of '" + topic +
                                               "' is not a " + kOdometryType);
    const auto& p = o->pose.pose;
    poses.push_back({stampOf(o->header, m.getTime()), {p.position.x, p.position.y, yawOf(p.orientation)}});
  }
  return poses;
}

}  // namespace

void BagRunOptions::validate() const {
  std::string bad;
  if (image_topic.empty()) bad += "image_topic: must be given; ";
  if (expected_width < 0) bad += "expected_width: must be >= 0, got " + std::to_string(expected_width) + "; ";
  if (!std::isfinite(segment_start) || segment_start < 0)
    bad += "segment_start: must be finite and >= 0 s, got " + formatValue(segment_start) + "; ";
  if (std::isnan(segment_end) || !(segment_end > segment_start))
    bad += "segment_end: must be after segment_start, got " + formatValue(segment_end) + "; ";
  if (expected_height < 0) bad += "expected_height: must be >= 0, got " + std::to_string(expected_height) + "; ";
  if (!bad.empty()) throw InputError("BagRunOptions", "", bad.substr(0, bad.size() - 2));
}

struct BagRun::Impl {
  std::string path;
  BagRunOptions options;
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> images;
  rosbag::View::iterator it;
  bool compressed = false;
  int count = 0;
  int index = 0;
  std::optional<OdometryTrack> odometry;
};

BagRun::BagRun(const std::string& path, const BagRunOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  Impl& d = *impl_;
  d.path = path;
  d.options = options;
  openBag(d.bag, path);
  d.compressed =
      checkTopic(d.bag, path, "--image-topic", options.image_topic, {kImageType, kCompressedType}) == kCompressedType;
  if (!options.odometry_topic.empty())
    d.odometry.emplace(readPoses(d.bag, path, "--odom-topic", options.odometry_topic),
                       path + " " + options.odometry_topic);
  const bool whole = options.segment_start == 0.0 && std::isinf(options.segment_end);
  if (whole) {
    d.images = std::make_unique<rosbag::View>(d.bag, rosbag::TopicQuery(options.image_topic));
  } else {
    rosbag::View all(d.bag);
    const ros::Time begin = all.getBeginTime();
    const double span = (all.getEndTime() - begin).toSec();
    const ros::Time from = begin + ros::Duration(options.segment_start);
    const ros::Time to = std::isinf(options.segment_end) || options.segment_end > span
                             ? all.getEndTime()
                             : begin + ros::Duration(options.segment_end);
    d.images = std::make_unique<rosbag::View>(d.bag, rosbag::TopicQuery(options.image_topic), from, to);
    if (d.images->size() == 0)
      throw InputError(path, "--segments",
                       "no image on '" + options.image_topic + "' between " + formatValue(options.segment_start) +
                           " s and " + formatValue(options.segment_end) + " s (the bag spans " + formatValue(span) +
                           " s)");
  }
  d.count = static_cast<int>(d.images->size());
  d.it = d.images->begin();
}

BagRun::~BagRun() = default;

std::optional<Frame> BagRun::next() {
  Impl& d = *impl_;
  if (d.it == d.images->end()) return std::nullopt;
  const rosbag::MessageInstance& m = *d.it;
  const std::string what = "image " + std::to_string(d.index) + " of '" + d.options.image_topic + "'";
  Frame f;
  f.index = d.index;
  cv_bridge::CvImagePtr cv;
  try {
    if (d.compressed) {
      sensor_msgs::CompressedImage::ConstPtr c = m.instantiate<sensor_msgs::CompressedImage>();
      if (!c) throw InputError(d.path, "--image-topic", what + " is not a " + std::string(kCompressedType));
      f.timestamp = stampOf(c->header, m.getTime());
      cv = cv_bridge::toCvCopy(c, sensor_msgs::image_encodings::MONO8);
    } else {
      sensor_msgs::Image::ConstPtr i = m.instantiate<sensor_msgs::Image>();
      if (!i) throw InputError(d.path, "--image-topic", what + " is not a " + std::string(kImageType));
      f.timestamp = stampOf(i->header, m.getTime());
      cv = cv_bridge::toCvCopy(i, sensor_msgs::image_encodings::MONO8);
    }
  } catch (const cv_bridge::Exception& e) {
    throw InputError(d.path, "--image-topic", what + ": cannot convert to mono8: " + e.what());
  } catch (const cv::Exception& e) {
    throw InputError(d.path, "--image-topic", what + ": cannot decode: " + e.what());
  }
  f.image = cv->image;
  const int w = d.options.expected_width, h = d.options.expected_height;
  if ((w > 0 && f.image.cols != w) || (h > 0 && f.image.rows != h))
    throw InputError(d.path, "--image-topic", what + " at " + formatValue(f.timestamp) + " s is " +
                                                  std::to_string(f.image.cols) + "x" + std::to_string(f.image.rows) +
                                                  ", the camera's size is " + std::to_string(w) + "x" +
                                                  std::to_string(h));
  ++d.it;
  ++d.index;
  return f;
}

const std::string& BagRun::path() const { return impl_->path; }
int BagRun::imageCount() const { return impl_->count; }
const std::optional<OdometryTrack>& BagRun::odometry() const { return impl_->odometry; }

std::vector<Odometry> readBagPoses(const std::string& path, const std::string& topic, const std::string& option) {
  rosbag::Bag bag;
  openBag(bag, path);
  return readPoses(bag, path, option, topic);
}

}  // namespace vmnav

namespace vmnav {

PinholeCalibration readBagCameraInfo(const std::string& path, const std::string& topic) {
  rosbag::Bag bag;
  openBag(bag, path);
  checkTopic(bag, path, "--camera-info-topic", topic, {kCameraInfoType});
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  sensor_msgs::CameraInfo::ConstPtr info = view.begin()->instantiate<sensor_msgs::CameraInfo>();
  if (!info) throw InputError(path, "--camera-info-topic", "first message is not a " + std::string(kCameraInfoType));
  PinholeCalibration c;
  c.width = static_cast<int>(info->width);
  c.height = static_cast<int>(info->height);
  std::copy(info->K.begin(), info->K.end(), c.K.begin());
  c.distortion_model = info->distortion_model;
  c.D = info->D;
  c.binning_x = static_cast<int>(info->binning_x);
  c.binning_y = static_cast<int>(info->binning_y);
  c.roi_x_offset = static_cast<int>(info->roi.x_offset);
  c.roi_y_offset = static_cast<int>(info->roi.y_offset);
  c.roi_width = static_cast<int>(info->roi.width);
  c.roi_height = static_cast<int>(info->roi.height);
  return c;
}

}  // namespace vmnav
