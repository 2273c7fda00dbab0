#pragma once
/// @file
/// The abstract robot base: a command sink and wheel odometry.

#include <Eigen/Core>

#include "vmnav/core/velocity_command.h"

namespace vmnav {

/// Wheel odometry: the pose of the robot in its odometry frame (drifts).
struct Odometry {
  double timestamp = 0.0;  ///< (s)
  double x = 0.0;          ///< (m)
  double y = 0.0;          ///< (m)
  double yaw = 0.0;        ///< (rad)
};

/// The motion from odometry pose `a` to pose `b`, expressed in the robot frame at
/// `a`: (dx, dy, dyaw) in (m, m, rad), dyaw wrapped to (-pi, pi].
Eigen::Vector3d odometryDelta(const Odometry& a, const Odometry& b);

/// A differential-drive base. The simulator and a real robot implement it.
class Drive {
 public:
  virtual ~Drive() = default;
  /// Sends a velocity command; it holds until the next one.
  virtual void send(const VelocityCommand& command) = 0;
  /// The latest wheel odometry.
  virtual Odometry odometry() const = 0;
};

}  // namespace vmnav
