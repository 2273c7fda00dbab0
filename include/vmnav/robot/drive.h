#pragma once
/// @file
/// The abstract robot base: a command sink and wheel odometry.

#include "vmnav/core/planar_pose.h"
#include "vmnav/core/velocity_command.h"

namespace vmnav {

/// Wheel odometry: the pose of the robot in its odometry frame `o` (where the
/// odometry started; it drifts), and when it was read. The motion between two
/// readings `a`, `b`, in the robot frame at `a`, is `between(a.oPr, b.oPr)`.
struct Odometry {
  double timestamp = 0.0;  ///< (s)
  PlanarPose oPr;          ///< the robot in the odometry frame (m, m, rad)
};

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
