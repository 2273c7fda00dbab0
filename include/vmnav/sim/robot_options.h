#pragma once
/// @file
/// Parameters of the simulated differential-drive robot (Pioneer class).

namespace vmnav {

/// The simulated robot: a chassis box, two motorized wheels on hinges (velocity
/// motors with a torque limit), and a low-friction ball caster behind the axle.
/// The robot frame `r` has its origin on the floor under the axle midpoint, x
/// forward, y left, z up.
struct RobotOptions {
  double wheel_radius = 0.0975;   ///< (m)
  double axle_track = 0.33;       ///< distance between the wheel contact points (m)
  double chassis_length = 0.45;   ///< (m)
  double chassis_width = 0.38;    ///< (m)
  double chassis_height = 0.20;   ///< (m)
  double chassis_offset = -0.05;  ///< chassis centre along x_r, behind the axle (m)
  double ground_clearance = 0.06; ///< chassis bottom above the floor (m)
  double chassis_mass = 9.0;      ///< (kg)
  double wheel_mass = 0.6;        ///< each (kg)
  double caster_radius = 0.05;    ///< (m)
  double caster_offset = -0.2;    ///< caster centre along x_r (m)
  double motor_max_torque = 6.0;  ///< torque limit of each wheel motor (N m)
  double max_speed = 1.2;         ///< |V| command clip (m/s)
  double max_omega = 3.0;         ///< |omega| command clip (rad/s)
  double wheel_friction = 1.0;    ///< Coulomb friction coefficient wheel/floor
  double caster_friction = 0.01;  ///< friction coefficient caster/floor
  /// Force-dependent slip of the wheel contacts (m/s per N, 0 = none): the wheels
  /// slide in proportion to the traction force, so odometry over-counts.
  double wheel_slip = 0.0;
  /// Relative errors of the wheel radii assumed by odometry (0.01: odometry uses a
  /// radius 1 % too large on that side). Physics always uses `wheel_radius`.
  double odometry_radius_error_left = 0.0;
  double odometry_radius_error_right = 0.0;  ///< same, right wheel
  double odometry_track_error = 0.0;  ///< relative error of the axle track assumed by odometry
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

}  // namespace vmnav
