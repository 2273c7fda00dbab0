#pragma once
/// @file
/// The velocity command of a differential-drive robot (docs/design.md §2.4).

namespace vmnav {

/// A velocity command for a differential-drive robot.
struct VelocityCommand {
  double v = 0.0;      ///< longitudinal speed (m/s)
  double omega = 0.0;  ///< rotation speed about z_r (rad/s)
};

}  // namespace vmnav
