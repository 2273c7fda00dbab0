#pragma once
// The life of a vmnav ROS 1 node, written once for the navigate, teach and
// simulator nodes: ros::init without ROS's own SIGINT handler, and SIGINT and
// SIGTERM caught by ours, so that each node gets to do its last work (stop the
// base, write the memory) before ROS shuts down; then the callback loop until
// a signal, ros::ok() going false, or the node asking to end.

#include <atomic>
#include <csignal>

#include <ros/callback_queue.h>
#include <ros/ros.h>

namespace vmnav::ros_node {

/// Set by SIGINT or SIGTERM, or by a node that is done (requestShutdown()).
inline std::atomic<bool>& shutdownRequested() {
  static std::atomic<bool> requested{false};
  return requested;
}

/// Ends the node's callback loop at the next turn.
inline void requestShutdown() { shutdownRequested() = true; }

/// ros::init(argc, argv, name) with our own SIGINT and SIGTERM handlers.
inline void initNode(int& argc, char** argv, const char* name) {
  ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { requestShutdown(); });
  std::signal(SIGTERM, [](int) { requestShutdown(); });
}

/// Runs the global callback queue until shutdownRequested() or !ros::ok()
/// (every 20 ms of wall time at most between checks).
inline void spinUntilShutdown() {
  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  while (!shutdownRequested() && ros::ok()) queue.callAvailable(ros::WallDuration(0.02));
}

}  // namespace vmnav::ros_node
