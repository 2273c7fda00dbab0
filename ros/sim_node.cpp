// vmnav_sim_node: the ROS 1 adapter of vmnav::SimRobot (include/vmnav/eval/
// sim_robot.h): the simulator as a robot on ROS topics, as a Gazebo robot
// would be. Everything but the ROS plumbing (the simulator, the lock-step
// answer, the evaluation) is in that class; this file converts messages.
//
// Publishes: image (sensor_msgs/Image mono8 through image_transport),
// camera_info (sensor_msgs/CameraInfo, perspective cameras), odom
// (nav_msgs/Odometry: the simulated wheel odometry, never the ground truth),
// ~ground_truth (nav_msgs/Odometry, evaluation only), /clock (rosgraph_msgs/
// Clock, when /use_sim_time is true). Every message of a frame carries the
// frame's stamp: simulated time + 1 s (a zero stamp reads as unset).
// Subscribes: cmd_vel (geometry_msgs/Twist); in lock-step also
// navigator_status (std_msgs/String, the navigate node's ~status).
// Parameters: see README.md, "On a ROS robot".
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>

#include "node_lifecycle.h"
#include "ros_messages.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/eval/sim_robot.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/navigate/session_status.h"
#include "vmnav/sim/world.h"

namespace {

/// (s) ROS stamps are simulated time plus this (a zero stamp reads as unset).
constexpr double kStampOffset = 1.0;

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A pose as nav_msgs/Odometry (yaw about z).
nav_msgs::Odometry odometryMessage(const ros::Time& stamp, double x, double y, double yaw, const std::string& frame) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.child_frame_id = "base_link";
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.z = std::sin(0.5 * yaw);
  m.pose.pose.orientation.w = std::cos(0.5 * yaw);
  return m;
}

/// ~start: "x,y,yaw_deg" (m, m, deg).
vmnav::Pose2D parseStart(const std::string& text) {
  std::string t = text;
  for (char& c : t)
    if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(t);
  double x = 0, y = 0, yaw = 0;
  std::string rest;
  if (!(in >> x >> y >> yaw) || (in >> rest) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw))
    throw vmnav::InputError("~start", text, "expected x,y,yaw_deg (m, m, deg)");
  return {x, y, yaw * M_PI / 180.0};
}

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh), it_(nh) {
    std::string world_name, camera, start, memory_dir, groundtruth, out, sensor;
    pnh_.param<std::string>("world", world_name, "default");
    pnh_.param<std::string>("camera", camera, "");
    pnh_.param<std::string>("start", start, "");
    pnh_.param<std::string>("memory", memory_dir, "");
    pnh_.param<std::string>("groundtruth", groundtruth, "");
    pnh_.param<std::string>("out", out, "");
    pnh_.param<std::string>("sensor", sensor, "ideal");
    pnh_.param("lockstep", lockstep_, false);
    pnh_.param("answer_timeout", answer_timeout_, 10.0);
    double rate = 30.0, noise = 0.0;
    int seed = 1;
    pnh_.param("rate", rate, rate);
    pnh_.param("seed", seed, seed);
    pnh_.param("noise", noise, noise);
    if (!(answer_timeout_ > 0.0))
      throw vmnav::InputError("~answer_timeout", std::to_string(answer_timeout_), "must be > 0 s");
    if (seed < 0) throw vmnav::InputError("~seed", std::to_string(seed), "must be >= 0");
    if (!out.empty() && memory_dir.empty())
      throw vmnav::InputError("~out", out, "the evaluation needs ~memory (the memory the navigator follows)");

    world_ = vmnav::loadWorld(world_name);
    vmnav::SimRobotConfig c;
    c.world = &world_;
    if (!memory_dir.empty()) {
      memory_ = vmnav::loadMemory(memory_dir);
      const std::string gt = groundtruth.empty() ? vmnav::groundTruthDirFor(memory_dir) : groundtruth;
      if (std::filesystem::exists(gt)) truth_ = vmnav::loadTeachGroundTruth(gt);
      else if (!groundtruth.empty()) throw vmnav::InputError(gt, "", "ground truth directory not found");
      c.memory = &*memory_;
      c.truth = truth_ ? &*truth_ : nullptr;
    }
    // The camera: ~camera, else the memory's (the one it was taught with), else
    // the perspective preset.
    c.rig = !camera.empty() ? vmnav::loadCameraRig(camera)
            : memory_       ? memory_->rig
                            : vmnav::loadCameraRig("perspective");
    c.start = start.empty() ? vmnav::defaultMissionStart(world_) : parseStart(start);
    c.simulator.camera_rate = rate;
    c.simulator.seed = static_cast<std::uint64_t>(seed);
    c.simulator.effects.noise_sigma = noise;
    c.simulator.effects.setSensorModel(vmnav::parseSensorModel(sensor, "~sensor"));
    c.out_dir = out;
    c.lockstep = lockstep_;
    robot_ = std::make_unique<vmnav::SimRobot>(c);
    rig_ = c.rig;
    period_ = 1.0 / rate;

    bool use_sim_time = false;
    nh_.param("/use_sim_time", use_sim_time, false);
    if (use_sim_time) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    image_pub_ = it_.advertise("image", 1);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera_info", 1, true);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
    truth_pub_ = pnh_.advertise<nav_msgs::Odometry>("ground_truth", 50);
    cmd_sub_ = nh_.subscribe("cmd_vel", 50, &SimNode::onTwist, this, ros::TransportHints().tcpNoDelay());
    if (lockstep_)
      status_sub_ = nh_.subscribe("navigator_status", 50, &SimNode::onStatus, this, ros::TransportHints().tcpNoDelay());
    publishClock(0.0);
    publishCameraInfo(0.0);
    ROS_INFO("vmnav_sim_node: world %s, camera %s %dx%d at %.1f Hz, start (%.3f, %.3f, %.2f deg), %s%s",
             world_name.c_str(), rig_.name.c_str(), rig_.camera.width(), rig_.camera.height(), rate, c.start.x,
             c.start.y, c.start.yaw * 180.0 / M_PI, lockstep_ ? "lock-step" : "real time",
             out.empty() ? "" : (", evaluation to " + out).c_str());
  }

  /// Runs until shutdown, the mission's end (lock-step) or a failure (exit code).
  int run() {
    ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
    // Publishers lose their first messages unless their subscribers are there:
    // wait for the camera's and the odometry's (and, in lock-step, the status).
    while (!vmnav::ros_node::shutdownRequested() && ros::ok() &&
           (image_pub_.getNumSubscribers() == 0 || odom_pub_.getNumSubscribers() == 0 ||
            (lockstep_ && status_sub_.getNumPublishers() == 0) || cmd_sub_.getNumPublishers() == 0)) {
      publishClock(0.0);
      queue.callAvailable(ros::WallDuration(0.05));
    }
    if (vmnav::ros_node::shutdownRequested() || !ros::ok()) return 0;
    ROS_INFO("vmnav_sim_node: subscribers connected, simulating");
    const double t0 = steadyNow();
    double asked = steadyNow();
    while (!vmnav::ros_node::shutdownRequested() && ros::ok()) {
      if (lockstep_) {
        if (robot_->finished()) return finish();
        if (!robot_->answered()) {
          if (steadyNow() - asked > answer_timeout_) {
            ROS_FATAL("vmnav_sim_node: lock-step: no answer (status and Twist) to the frame stamped %.6f s within "
                      "~answer_timeout = %.1f s (%d frames answered); is the navigate node running, its ~status "
                      "remapped to navigator_status, and /use_sim_time set for both?",
                      kStampOffset + last_time_, answer_timeout_, robot_->reportedFrames());
            return 3;
          }
          queue.callAvailable(ros::WallDuration(0.001));
          continue;
        }
      } else {
        // Real time: the next frame when its time has come.
        const double due = t0 + (robot_->frames() + 1) * period_;
        const double wait = due - steadyNow();
        if (wait > 0) {
          queue.callAvailable(ros::WallDuration(std::min(wait, 0.005)));
          continue;
        }
        queue.callAvailable();
      }
      publishFrame(robot_->capture());
      asked = steadyNow();
    }
    return 0;
  }

 private:
  ros::Time stampOf(double sim_time) const { return ros::Time(kStampOffset + sim_time); }

  void publishClock(double sim_time) {
    if (!clock_pub_) return;
    rosgraph_msgs::Clock c;
    c.clock = stampOf(sim_time);
    clock_pub_.publish(c);
  }

  void publishCameraInfo(double sim_time) {
    if (!rig_.camera.isPerspective()) return;  // CameraInfo has no xi
    info_pub_.publish(vmnav::ros_messages::cameraInfoOf(rig_.camera, stampOf(sim_time)));
  }

  /// The clock first, then the odometry, then the image (a navigate node with
  /// ~odometry_wait steps on either order).
  void publishFrame(const vmnav::SimRobotFrame& f) {
    last_time_ = f.time;
    const ros::Time stamp = stampOf(f.time);
    publishClock(f.time);
    odom_pub_.publish(odometryMessage(stamp, f.odometry.oPr.x, f.odometry.oPr.y, f.odometry.oPr.yaw, "odom"));
    truth_pub_.publish(odometryMessage(stamp, f.wPr.x, f.wPr.y, f.wPr.yaw, "world"));
    sensor_msgs::ImagePtr img;
    if (f.image.empty()) {  // a dropped frame: an empty image
      img = boost::make_shared<sensor_msgs::Image>();
      img->encoding = sensor_msgs::image_encodings::MONO8;
    } else {
      cv_bridge::CvImage cv;
      cv.encoding = sensor_msgs::image_encodings::MONO8;
      cv.image = f.image;
      img = cv.toImageMsg();
    }
    img->header.stamp = stamp;
    img->header.frame_id = "camera";
    image_pub_.publish(img);
  }

  void onTwist(const geometry_msgs::TwistConstPtr& msg) { robot_->command({msg->linear.x, msg->angular.z}); }

  void onStatus(const std_msgs::StringConstPtr& msg) {
    try {
      const vmnav::SessionStatus s = vmnav::parseSessionStatus(msg->data, nh_.resolveName("navigator_status"));
      if (s.has_step) robot_->report(s, s.stamp - kStampOffset);
    } catch (const std::exception& e) {
      ROS_WARN("vmnav_sim_node: %s", e.what());
    }
  }

  /// The mission's end: the robot brought to rest and evaluated.
  int finish() {
    if (!memory_) {
      ROS_INFO("vmnav_sim_node: the navigator finished (%s); no ~memory, no evaluation",
               robot_->lastStatus() ? robot_->lastStatus()->reason.c_str() : "");
      return 0;
    }
    const vmnav::MissionSummary s = robot_->finish();
    publishClock(robot_->simulator().time());
    ROS_INFO("vmnav_sim_node: mission %s after %d frames: final error %.2f cm, %.3f deg (%s)",
             s.stop_reason.c_str(), s.frames, 100.0 * s.final_position_error_m, s.final_heading_error_deg,
             s.has_ground_truth ? "ground truth" : "no ground truth");
    // Keep serving the clock until shut down, so that other nodes' time goes on.
    ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
    while (!vmnav::ros_node::shutdownRequested() && ros::ok()) queue.callAvailable(ros::WallDuration(0.05));
    return 0;
  }

  ros::NodeHandle& nh_;
  ros::NodeHandle& pnh_;
  image_transport::ImageTransport it_;
  image_transport::Publisher image_pub_;
  ros::Publisher info_pub_, odom_pub_, truth_pub_, clock_pub_;
  ros::Subscriber cmd_sub_, status_sub_;
  vmnav::World world_;
  std::optional<vmnav::VisualMemory> memory_;
  std::optional<vmnav::TeachGroundTruth> truth_;
  vmnav::CameraRig rig_;
  std::unique_ptr<vmnav::SimRobot> robot_;
  bool lockstep_ = false;
  double answer_timeout_ = 10.0;
  double period_ = 1.0 / 30;
  double last_time_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  vmnav::ros_node::initNode(argc, argv, "vmnav_sim_node");
  ros::NodeHandle nh, pnh("~");
  int rc = 0;
  try {
    SimNode node(nh, pnh);
    rc = node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("vmnav_sim_node: %s", e.what());
    rc = 2;
  }
  ros::shutdown();
  return rc;
}
