#pragma once
/// @file
/// Kinematic unicycle model (exact integration over a step), for tests and
/// simple simulations of the control law.

#include "vmnav/core/velocity_command.h"

namespace vmnav {

/// A planar pose of the robot frame in a fixed frame.
struct UnicyclePose {
  double x = 0.0;    ///< (m)
  double y = 0.0;    ///< (m)
  double yaw = 0.0;  ///< heading (rad), counter-clockwise from x
};

/// Integrates `cmd` held constant for `dt` seconds along the exact circular arc
/// (straight line when `omega` is ~0). `yaw` is wrapped to (-pi, pi].
UnicyclePose integrateUnicycle(const UnicyclePose& pose, const VelocityCommand& cmd, double dt);

}  // namespace vmnav
