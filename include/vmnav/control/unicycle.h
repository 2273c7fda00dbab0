#pragma once
/// @file
/// Kinematic unicycle model (exact integration over a step), for tests and
/// simple simulations of the control law.

#include "vmnav/core/planar_pose.h"
#include "vmnav/core/velocity_command.h"

namespace vmnav {

/// Integrates `cmd` held constant for `dt` seconds (s) along the exact circular
/// arc (straight line when `omega` is ~0), from the pose `wPr` of the robot in a
/// fixed frame w; returns the new `wPr`, `yaw` wrapped by wrapAngle.
PlanarPose integrateUnicycle(const PlanarPose& wPr, const VelocityCommand& cmd, double dt);

}  // namespace vmnav
