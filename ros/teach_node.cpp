// vmnav_teach_node: the ROS 1 adapter of vmnav::LiveRecording
// (include/vmnav/teach/live_recording.h): teaches one path live from a robot's
// topics and writes a new visual memory of it (docs/design.md §5). Everything
// but the ROS plumbing is in the library; this file converts messages.
//
// Subscribes: image (sensor_msgs/Image through image_transport), odom
// (nav_msgs/Odometry), camera_info (sensor_msgs/CameraInfo, once at start when
// ~use_camera_info).
// Publishes: ~status (std_msgs/String, latched, one JSON object per message
// received: images, odometry samples, key images, images waiting for odometry).
// Services: ~finish (std_srvs/Trigger): ends the path, builds the memory,
// saves it (atomically) and exits.
// Parameters: see README.md, "On a ROS robot".
//
// On SIGINT or SIGTERM the node finishes as ~finish does. The memory is built
// from this one path (buildMemory() builds a memory from all its paths at once):
// an existing ~memory is replaced only when ~replace is true.

#include <atomic>
#include <cmath>
#include <csignal>
#include <exception>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>

#include "node_camera_info.h"
#include "node_lifecycle.h"
#include "ros_messages.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/teach/live_recording.h"
#include "vmnav/teach/teach_pipeline.h"

namespace {

/// A message's stamp (s), or the ROS time now when the driver leaves it zero.
double stampOf(const std_msgs::Header& header) { return vmnav::ros_messages::stampOr(header, ros::Time::now()); }

using vmnav::ros_messages::yawOf;

class TeachNode {
 public:
  TeachNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh), it_(nh) {
    status_pub_ = pnh_.advertise<std_msgs::String>("status", 10, true);
    if (!pnh_.getParam("memory", memory_dir_) || memory_dir_.empty())
      throw vmnav::InputError("~memory", "", "required: the memory directory to write");
    bool replace = false;
    pnh_.param("replace", replace, false);
    if (std::filesystem::exists(memory_dir_) && !replace)
      throw vmnav::InputError("~memory", "", memory_dir_ + " exists: the node writes a new memory of one path; "
                                             "set ~replace to true to replace it");
    std::string path_name, camera, tracker;
    pnh_.param<std::string>("path_name", path_name, "P0");
    pnh_.param<std::string>("camera", camera, "perspective");
    pnh_.param<std::string>("tracker", tracker, "features");
    int seed = 1;
    pnh_.param("seed", seed, 1);
    if (path_name.empty()) throw vmnav::InputError("~path_name", "", "empty: give the path a name");
    rig_ = vmnav::loadCameraRig(camera);
    if (auto camera = vmnav::ros_node::cameraFromCameraInfo(nh_, pnh_)) {
      rig_.camera = *camera;
    }
    options_.tracker = vmnav::parseTrackerKind(tracker);
    options_.homography.seed = static_cast<std::uint64_t>(seed);
    options_.validate();
    recording_ = std::make_unique<vmnav::LiveRecording>(rig_, options_, path_name);
    // Deep queues: a message waits rather than being dropped while a frame is processed.
    image_sub_ = it_.subscribe("image", 1000, &TeachNode::onImage, this);
    odom_sub_ = nh_.subscribe("odom", 10000, &TeachNode::onOdometry, this, ros::TransportHints().tcpNoDelay());
    finish_srv_ = pnh_.advertiseService("finish", &TeachNode::onFinish, this);
    publishStatus();
    ROS_INFO("vmnav_teach_node: recording path %s into %s", path_name.c_str(), memory_dir_.c_str());
  }

  /// Ends the path and writes the memory (once); returns what it did, throws on failure.
  std::string finish() {
    if (!recording_) return "already finished";
    const vmnav::RecordedPath path = recording_->finish();
    const vmnav::StreamRecordingStats st = recording_->stats();
    recording_.reset();
    if (path.keys.empty()) throw vmnav::InputError("image", "", "no image was recorded: nothing to teach");
    vmnav::TeachReport report;
    const vmnav::VisualMemory memory = vmnav::buildMemory(rig_, {path}, options_, &report);
    vmnav::saveMemory(memory, memory_dir_);
    std::ostringstream os;
    os << path.keys.size() << " key images of " << st.frames << " images (" << st.outside_odometry
       << " outside the odometry), memory written to " << memory_dir_;
    ROS_INFO("vmnav_teach_node: %s\n%s", os.str().c_str(), report.text().c_str());
    return os.str();
  }

 private:
  void publishStatus() {
    std_msgs::String s;
    std::ostringstream os;
    if (recording_)
      os << "{\"images\": " << recording_->stats().frames << ", \"odometry\": " << recording_->odometrySamples()
         << ", \"key_images\": " << recording_->keyImageCount() << ", \"waiting\": " << recording_->waitingFrames()
         << "}";
    else
      os << "{\"finished\": true}";
    s.data = os.str();
    status_pub_.publish(s);
  }

  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    if (!recording_) return;
    const cv_bridge::CvImageConstPtr gray = cv_bridge::toCvShare(msg, sensor_msgs::image_encodings::MONO8);
    if (gray->image.cols != rig_.camera.width() || gray->image.rows != rig_.camera.height())
      throw vmnav::InputError(nh_.resolveName("image"), "",
                              "image of " + std::to_string(gray->image.cols) + "x" + std::to_string(gray->image.rows) +
                                  " px, the camera's is " + std::to_string(rig_.camera.width()) + "x" +
                                  std::to_string(rig_.camera.height()));
    vmnav::Frame frame;
    frame.index = frames_++;
    frame.timestamp = stampOf(msg->header);
    frame.image = gray->image.clone();
    recording_->addFrame(frame);
    publishStatus();
  }

  void onOdometry(const nav_msgs::OdometryConstPtr& msg) {
    if (!recording_) return;
    const auto& p = msg->pose.pose;
    recording_->addOdometry(
        vmnav::Odometry{stampOf(msg->header), {p.position.x, p.position.y, yawOf(p.orientation)}});
    publishStatus();
  }

  bool onFinish(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    try {
      res.message = finish();
      res.success = true;
    } catch (const std::exception& e) {
      res.message = e.what();
      res.success = false;
      failed_ = true;
    }
    publishStatus();
    vmnav::ros_node::requestShutdown();  // one path per recording: the node ends once it is written
    return true;
  }

 public:
  bool failed_ = false;  ///< ~finish failed

 private:
  ros::NodeHandle& nh_;
  ros::NodeHandle& pnh_;
  image_transport::ImageTransport it_;
  image_transport::Subscriber image_sub_;
  ros::Subscriber odom_sub_;
  ros::Publisher status_pub_;
  ros::ServiceServer finish_srv_;
  std::string memory_dir_;
  vmnav::CameraRig rig_;
  vmnav::TeachOptions options_;
  std::unique_ptr<vmnav::LiveRecording> recording_;
  int frames_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  // Our own signal handlers: the memory is written before ROS shuts down.
  vmnav::ros_node::initNode(argc, argv, "vmnav_teach_node");
  ros::NodeHandle nh, pnh("~");
  int rc = 0;
  std::unique_ptr<TeachNode> node;
  try {
    node = std::make_unique<TeachNode>(nh, pnh);
    vmnav::ros_node::spinUntilShutdown();
    if (node->failed_) rc = 1;
  } catch (const vmnav::InputError& e) {
    ROS_FATAL("vmnav_teach_node: %s", e.what());
    rc = 2;
  } catch (const std::exception& e) {
    ROS_FATAL("vmnav_teach_node: %s", e.what());
    rc = 1;
  }
  // On a signal: finish as ~finish does (after ~finish, nothing is left to do).
  if (node && rc == 0) {
    try {
      node->finish();
    } catch (const std::exception& e) {
      ROS_ERROR("vmnav_teach_node: %s", e.what());
      rc = 1;
    }
  }
  ros::WallDuration(0.2).sleep();  // let the ~finish response go out
  ros::shutdown();
  return rc;
}
