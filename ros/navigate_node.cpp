// vmnav_navigate_node: the ROS 1 adapter of vmnav::NavigationSession
// (include/vmnav/navigate/navigation_session.h). Everything but the ROS
// plumbing (timeouts, goal, stop and restart, the safe stop, odometry matched
// to the images, the status) is in that class; this file converts messages.
//
// Subscribes: image (sensor_msgs/Image through image_transport), odom
// (nav_msgs/Odometry), camera_info (sensor_msgs/CameraInfo, once at start when
// ~use_camera_info), ~goal (std_msgs/String, a goal as vmnav-navigate --goal).
// Publishes: cmd_vel (geometry_msgs/Twist), ~status (std_msgs/String, one JSON
// object per image and per change), ~target_image (sensor_msgs/Image mono8,
// latched: the key image being reached).
// Services: ~stop, ~restart (std_srvs/Trigger).
// Parameters: see README.md, "On a ROS robot".
//
// Safe stop: a zero Twist on every input timeout, stop, failure, the end of the
// mission, and on shutdown (SIGINT, SIGTERM; `rosnode kill` shuts ROS down
// before the node can publish, so stop a node with a signal).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/Twist.h>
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

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include "node_camera_info.h"
#include "node_lifecycle.h"
#include "ros_messages.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/navigate/goal.h"
#include "vmnav/navigate/navigation_session.h"

namespace {

/// The steady clock (s): the node's own times (latency).
double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The receive clock of the session (s): the steady clock, or the ROS time
/// when /use_sim_time (a simulator's /clock: its timeouts then count simulated
/// time, and a simulator in lock-step never times them out while it waits).
double receiveNow() { return ros::Time::isSimTime() ? ros::Time::now().toSec() : steadyNow(); }

/// CPU time of the calling thread (s).
double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A message's stamp (s), or the ROS time now when the driver leaves it zero.
double stampOf(const std_msgs::Header& header) { return vmnav::ros_messages::stampOr(header, ros::Time::now()); }

using vmnav::ros_messages::yawOf;

/// A list of numbers parameter: a YAML list (rosparam, launch files), or a
/// string of numbers ("[0.1, 0, 0.3]": what `_name:=[...]` on the command line
/// gives). False when not set; throws InputError when it is not numbers.
bool numbersParam(const ros::NodeHandle& pnh, const std::string& name, std::vector<double>& values) {
  if (pnh.getParam(name, values)) return true;
  std::string text;
  if (!pnh.getParam(name, text)) return false;
  for (char& c : text)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(text);
  values.clear();
  double v = 0.0;
  while (in >> v) values.push_back(v);
  if (!in.eof()) throw vmnav::InputError("~" + name, text, "expected a list of numbers");
  return true;
}

/// ~rMc/translation (3, m) and ~rMc/rotation (9, row-major rRc), as in a vmnav
/// camera YAML; false when neither is set.
bool handEyeParam(const ros::NodeHandle& pnh, vpHomogeneousMatrix& rMc) {
  std::vector<double> t, r;
  const bool has_t = numbersParam(pnh, "rMc/translation", t), has_r = numbersParam(pnh, "rMc/rotation", r);
  if (!has_t && !has_r) return false;
  if (t.size() != 3 || r.size() != 9)
    throw vmnav::InputError("~rMc", has_t && t.size() != 3 ? "translation" : "rotation",
                            "needs translation: [x, y, z] (m) and rotation: 9 numbers (row-major rRc)");
  vpRotationMatrix R;
  for (int i = 0; i < 9; ++i) R[i / 3][i % 3] = r[i];
  if (!R.isARotationMatrix(1e-6)) throw vmnav::InputError("~rMc", "rotation", "is not a rotation matrix");
  rMc.buildFrom(vpTranslationVector(t[0], t[1], t[2]), R);
  return true;
}

/// Times of one image callback (s): `received` (steady clock) when it began;
/// `cpu_node`, the thread CPU time spent so far outside the session's step;
/// `cpu_mark`, the thread CPU clock when the step returned.
struct ImageTiming {
  double received = -1.0;
  double cpu_node = 0.0;
  double cpu_mark = 0.0;
};

class NavigateNode {
 public:
  NavigateNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh), it_(nh) {
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    status_pub_ = pnh_.advertise<std_msgs::String>("status", 10, true);
    target_pub_ = pnh_.advertise<sensor_msgs::Image>("target_image", 1, true);

    std::string memory_dir, goal, camera;
    if (!pnh_.getParam("memory", memory_dir) || memory_dir.empty())
      throw vmnav::InputError("~memory", "", "required: the memory directory written by vmnav-teach");
    pnh_.param<std::string>("goal", goal, "");
    pnh_.param<std::string>("camera", camera, "");
    memory_ = vmnav::loadMemory(memory_dir);
    if (memory_.empty()) throw vmnav::InputError(memory_dir, "", "the memory has no key image");

    // The camera: ~camera (a vmnav camera file or preset, with its rMc), else
    // the memory's; its intrinsics replaced by camera_info when
    // ~use_camera_info, its rMc by ~rMc when given.
    vmnav::CameraRig rig = camera.empty() ? memory_.rig : vmnav::loadCameraRig(camera);
    if (auto camera = vmnav::ros_node::cameraFromCameraInfo(nh_, pnh_)) {
      rig.camera = *camera;
      rig.name = "camera_info";
    }
    handEyeParam(pnh_, rig.rMc);

    vmnav::NavigationSessionOptions o;
    pnh_.param("image_timeout", o.image_timeout, o.image_timeout);
    pnh_.param("odometry_timeout", o.odometry_timeout, o.odometry_timeout);
    pnh_.param("require_odometry", o.require_odometry, o.require_odometry);
    pnh_.param("odometry_history", o.odometry_history, o.odometry_history);
    pnh_.param("max_odometry_lag", o.max_odometry_lag, o.max_odometry_lag);
    pnh_.param("stop_repeat", o.stop_repeat, o.stop_repeat);
    pnh_.param("odometry_wait", o.odometry_wait, o.odometry_wait);
    double tick_rate = 20.0;
    pnh_.param("tick_rate", tick_rate, tick_rate);
    if (!(tick_rate > 0.0)) throw vmnav::InputError("~tick_rate", std::to_string(tick_rate), "must be > 0 Hz");
    session_ = std::make_unique<vmnav::NavigationSession>(memory_, rig, vmnav::NavigatorOptions{}, o);

    // On a simulator's clock, the timeouts count from its first /clock.
    if (ros::Time::isSimTime()) {
      ROS_INFO("vmnav_navigate_node: /use_sim_time: waiting for /clock");
      while (!ros::Time::isValid() && ros::ok() && !vmnav::ros_node::shutdownRequested()) ros::WallDuration(0.01).sleep();
    }
    const int goal_id = goal.empty() ? vmnav::defaultReplayGoal(memory_, "", "~goal")
                                     : vmnav::resolveGoal(memory_, goal, {}, "~goal");
    bool start = true;
    pnh_.param("start", start, true);
    if (start) {
      apply(session_->setGoal(goal_id, receiveNow()), "goal " + std::to_string(goal_id));
    } else {
      pending_goal_ = goal_id;
    }

    // Queue of one image: a frame that waited behind a slow step is dropped for a fresher one.
    image_sub_ = it_.subscribe("image", 1, &NavigateNode::onImage, this,
                               image_transport::TransportHints("raw", ros::TransportHints().tcpNoDelay(), pnh_));
    odom_sub_ = nh_.subscribe("odom", 50, &NavigateNode::onOdometry, this, ros::TransportHints().tcpNoDelay());
    goal_sub_ = pnh_.subscribe("goal", 1, &NavigateNode::onGoal, this);
    stop_srv_ = pnh_.advertiseService("stop", &NavigateNode::onStop, this);
    restart_srv_ = pnh_.advertiseService("restart", &NavigateNode::onRestart, this);
    timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / tick_rate), &NavigateNode::onTick, this);
    ROS_INFO("vmnav_navigate_node: memory %s (%zu key images), camera %s %dx%d at (%.3f, %.3f, %.3f) m on the "
             "robot, goal key image %d%s",
             memory_dir.c_str(), memory_.keyImages().size(), rig.name.c_str(), rig.camera.width(),
             rig.camera.height(), rig.rMc[0][3], rig.rMc[1][3], rig.rMc[2][3], goal_id,
             start ? "" : " (waiting for ~restart)");
  }

  /// The safe stop on the way out: a zero Twist and a last status.
  void shutdown() {
    cmd_pub_.publish(geometry_msgs::Twist());
    std_msgs::String s;
    s.data = "{\"state\":\"shutdown\",\"reason\":\"shutdown\"}";
    status_pub_.publish(s);
  }

 private:
  /// Publishes what the session asks for, and the status (with the node's
  /// times of an image's step, when `timing.received` >= 0).
  void apply(const vmnav::SessionOutput& out, const std::string& event = {}, const ImageTiming& timing = {}) {
    if (out.send) {
      geometry_msgs::Twist t;
      t.linear.x = out.command.v;
      t.angular.z = out.command.omega;
      cmd_pub_.publish(t);
    }
    // Image received -> Twist sent (ms, wall), the navigator's step in it
    // (frame_ms), and the node's own CPU time (node_cpu_ms: conversion and
    // publication, free of the preemptions a loaded machine adds to the wall).
    std::string times;
    if (timing.received >= 0.0 && out.report) {
      char buf[128];
      std::snprintf(buf, sizeof buf, ",\"node_ms\":%.3f,\"frame_ms\":%.3f,\"node_cpu_ms\":%.3f",
                    1e3 * (steadyNow() - timing.received), out.report->frame_ms,
                    1e3 * (timing.cpu_node + threadCpu() - timing.cpu_mark));
      times = buf;
    }
    const bool changed = out.state != last_state_ || out.reason != last_reason_;
    if (changed && !out.reason.empty())
      ROS_INFO("vmnav_navigate_node: %s (%s)", vmnav::toString(out.state).c_str(), out.reason.c_str());
    if (changed || out.report) {
      std_msgs::String s;
      s.data = session_->statusJson();
      if (!event.empty()) s.data.insert(s.data.size() - 1, ",\"node_event\":\"" + event + "\"");
      if (!times.empty()) s.data.insert(s.data.size() - 1, times);
      status_pub_.publish(s);
    }
    last_state_ = out.state;
    last_reason_ = out.reason;
    if (out.report && out.report->target_key != target_key_ && out.report->target_key >= 0) {
      target_key_ = out.report->target_key;
      cv_bridge::CvImage img;
      img.header.stamp = ros::Time::now();
      img.encoding = sensor_msgs::image_encodings::MONO8;
      img.image = memory_.keyImage(target_key_).image;
      target_pub_.publish(img.toImageMsg());
    }
  }

  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    const double now = receiveNow();
    ImageTiming timing;
    timing.received = steadyNow();
    const double cpu0 = threadCpu();
    try {
      const cv_bridge::CvImageConstPtr gray = cv_bridge::toCvShare(msg, sensor_msgs::image_encodings::MONO8);
      vmnav::Frame frame;
      frame.timestamp = stampOf(msg->header);
      frame.image = gray->image;
      timing.cpu_node = threadCpu() - cpu0;
      const vmnav::SessionOutput out = session_->onImage(now, frame);
      timing.cpu_mark = threadCpu();
      apply(out, {}, timing);
    } catch (const std::exception& e) {
      apply(session_->fail(now, std::string("image: ") + e.what()));
    }
  }

  void onOdometry(const nav_msgs::OdometryConstPtr& msg) {
    const auto& p = msg->pose.pose;
    ImageTiming timing;  // an image held for this odometry (~odometry_wait) steps now
    timing.received = steadyNow();
    const vmnav::SessionOutput out = session_->onOdometry(
        receiveNow(), vmnav::Odometry{stampOf(msg->header), {p.position.x, p.position.y, yawOf(p.orientation)}});
    timing.cpu_mark = threadCpu();
    if (out.send || out.report) apply(out, {}, timing);
  }

  void onGoal(const std_msgs::StringConstPtr& msg) {
    const double now = receiveNow();
    try {
      const int id = vmnav::resolveGoal(memory_, msg->data, {}, "~goal");
      apply(session_->setGoal(id, now), "goal " + std::to_string(id));
    } catch (const std::exception& e) {
      ROS_ERROR("vmnav_navigate_node: %s", e.what());
      apply(session_->fail(now, e.what()));
    }
  }

  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    const vmnav::SessionOutput out = session_->stop(receiveNow());
    apply(out, "stop");
    res.success = true;
    res.message = out.send ? "stopped" : "no mission running (" + vmnav::toString(out.state) + ")";
    return true;
  }

  bool onRestart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    const double now = receiveNow();
    if (pending_goal_ >= 0) {
      apply(session_->setGoal(pending_goal_, now), "goal " + std::to_string(pending_goal_));
      pending_goal_ = -1;
    } else {
      apply(session_->restart(now), "restart");
    }
    res.success = session_->state() == vmnav::SessionState::kRunning;
    res.message = vmnav::toString(session_->state()) + " to key image " + std::to_string(session_->goal());
    return true;
  }

  void onTick(const ros::WallTimerEvent&) { apply(session_->tick(receiveNow())); }

  ros::NodeHandle& nh_;
  ros::NodeHandle& pnh_;
  image_transport::ImageTransport it_;
  image_transport::Subscriber image_sub_;
  ros::Subscriber odom_sub_, goal_sub_;
  ros::Publisher cmd_pub_, status_pub_, target_pub_;
  ros::ServiceServer stop_srv_, restart_srv_;
  ros::WallTimer timer_;
  vmnav::VisualMemory memory_;
  std::unique_ptr<vmnav::NavigationSession> session_;
  vmnav::SessionState last_state_ = vmnav::SessionState::kIdle;
  std::string last_reason_;
  int target_key_ = -1;
  int pending_goal_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
  // Our own signal handlers: the zero Twist must go out before ROS shuts down.
  vmnav::ros_node::initNode(argc, argv, "vmnav_navigate_node");
  ros::NodeHandle nh, pnh("~");
  int rc = 0;
  std::unique_ptr<NavigateNode> node;
  try {
    node = std::make_unique<NavigateNode>(nh, pnh);
    vmnav::ros_node::spinUntilShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("vmnav_navigate_node: %s", e.what());
    rc = 2;
  }
  if (node) {
    node->shutdown();
  } else {
    ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    ros::WallDuration(0.3).sleep();  // let subscribers connect: a failure at start stops the base too
    cmd.publish(geometry_msgs::Twist());
  }
  ros::WallDuration(0.2).sleep();  // let the zero Twist go out
  ros::shutdown();
  return rc;
}
