// The navigate node's own time per image, around Navigator::step, without a
// master: what vmnav_navigate_node does between an image arriving and its
// Twist leaving (ros/navigate_node.cpp), on a small memory of random texture
// (the perspective camera, 640x480), single-threaded (cv::setNumThreads(1)).
//   build/ros/vmnav_bench_ros_node
// BM_NodeFrame, per image: the sensor_msgs/Image deserialized from its wire
// bytes, converted by cv_bridge (toCvShare, mono8), the odometry sample,
// NavigationSession::onOdometry and onImage (the navigator's step in it), the
// status line, the Twist and the status serialized as publish() does. Counters:
// over_step_median_ms / over_step_p90_ms: that time minus the step's own
// (NavigationStepReport::frame_ms), the node's added latency; step_median_ms.
// BM_ImageConversion: deserialization and cv_bridge alone.
#include <benchmark/benchmark.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/navigation_session.h"
#include "vmnav/tracking/feature_detector.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

/// Three key images of random texture, 0.6 m apart (as the ROS tests' memory).
struct Fixture {
  vmnav::CameraRig rig = vmnav::loadCameraRig("perspective");
  vmnav::VisualMemory memory{rig};
  std::vector<cv::Mat> images;
  Fixture() {
    cv::setNumThreads(1);
    std::vector<vmnav::KeyImage> keys(3);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      cv::Mat img(rig.camera.height(), rig.camera.width(), CV_8UC1);
      cv::RNG rng(300 + static_cast<int>(i));
      rng.fill(img, cv::RNG::UNIFORM, 0, 255);
      cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
      keys[i].image = img;
      keys[i].features = vmnav::detectFeatures(img, rig.camera.fieldOfViewMask());
      keys[i].dk = 5.0 - 0.6 * static_cast<double>(i);
      keys[i].dk_estimated = true;
      if (i > 0) keys[i].odo_from_previous = {0.6, 0.0, 0.0};
      images.push_back(img);
    }
    memory.addPath("P0", keys);
  }
};

/// The wire bytes of a mono8 image message of `img` stamped `t` (s).
std::vector<std::uint8_t> imageBytes(const cv::Mat& img, double t) {
  cv_bridge::CvImage cv;
  cv.header.stamp = ros::Time(t);
  cv.encoding = sensor_msgs::image_encodings::MONO8;
  cv.image = img;
  const sensor_msgs::ImagePtr m = cv.toImageMsg();
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(*m));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, *m);
  return bytes;
}

/// The image received: deserialized from `bytes` (what the subscriber's
/// transport does before the callback).
sensor_msgs::ImagePtr receive(std::vector<std::uint8_t>& bytes) {
  auto m = boost::make_shared<sensor_msgs::Image>();
  ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, *m);
  return m;
}

template <class M>
std::size_t publish(const M& m, std::vector<std::uint8_t>& buffer) {
  buffer.resize(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ros::serialization::serialize(out, m);
  return buffer.size();
}

void BM_NodeFrame(benchmark::State& state) {
  static Fixture fx;
  vmnav::NavigationSession session(fx.memory, fx.rig);
  const int goal = fx.memory.path(0).key_ids.back();
  double t = 1.0;
  session.setGoal(goal, t);
  std::vector<std::vector<std::uint8_t>> wire;
  for (const cv::Mat& img : fx.images) wire.push_back(imageBytes(img, 0.0));
  std::vector<double> over, step;
  std::vector<std::uint8_t> out_twist, out_status;
  std::size_t i = 0;
  for (auto _ : state) {
    t += 1.0 / 30;
    auto& bytes = wire[(i++ / 30) % wire.size()];  // a second on each key image
    const Clock::time_point t0 = Clock::now();
    sensor_msgs::ImagePtr msg = receive(bytes);
    msg->header.stamp = ros::Time(t);
    nav_msgs::Odometry odom;
    odom.header.stamp = msg->header.stamp;
    odom.pose.pose.orientation.w = 1.0;
    session.onOdometry(t, vmnav::Odometry{odom.header.stamp.toSec(), {odom.pose.pose.position.x, 0.0, 0.0}});
    const cv_bridge::CvImageConstPtr gray = cv_bridge::toCvShare(msg, sensor_msgs::image_encodings::MONO8);
    vmnav::Frame frame;
    frame.timestamp = msg->header.stamp.toSec();
    frame.image = gray->image;
    const vmnav::SessionOutput out = session.onImage(t, frame);
    geometry_msgs::Twist twist;
    twist.linear.x = out.command.v;
    twist.angular.z = out.command.omega;
    std_msgs::String status;
    status.data = session.statusJson();
    benchmark::DoNotOptimize(publish(twist, out_twist) + publish(status, out_status));
    const double total = ms(Clock::now() - t0);
    if (out.report) {
      over.push_back(total - out.report->frame_ms);
      step.push_back(out.report->frame_ms);
    }
    if (session.state() != vmnav::SessionState::kRunning) {  // the mission ended: a new one
      state.PauseTiming();
      session.setGoal(goal, t);
      state.ResumeTiming();
    }
  }
  auto median = [](std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  state.counters["over_step_median_ms"] = median(over, 0.5);
  state.counters["over_step_p90_ms"] = median(over, 0.9);
  state.counters["step_median_ms"] = median(step, 0.5);
  state.counters["steps"] = static_cast<double>(step.size());
}
BENCHMARK(BM_NodeFrame)->Unit(benchmark::kMillisecond)->Iterations(600);

void BM_ImageConversion(benchmark::State& state) {
  static Fixture fx;
  std::vector<std::uint8_t> bytes = imageBytes(fx.images[0], 1.0);
  for (auto _ : state) {
    sensor_msgs::ImagePtr msg = receive(bytes);
    const cv_bridge::CvImageConstPtr gray = cv_bridge::toCvShare(msg, sensor_msgs::image_encodings::MONO8);
    benchmark::DoNotOptimize(gray->image.data);
  }
}
BENCHMARK(BM_ImageConversion)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
