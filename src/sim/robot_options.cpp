#include "vmnav/sim/robot_options.h"

#include "core/option_errors_internal.h"

#include <cmath>
#include <string>

#include "vmnav/core/error.h"

namespace vmnav {

void RobotOptions::validate() const {
  internal::OptionErrors e("RobotOptions");
  auto check = [&](const char* name, double v, bool ok, const char* requirement) {
    e.require(ok && std::isfinite(v), name, v, requirement);
  };
  check("wheel_radius", wheel_radius, wheel_radius > 0.01 && wheel_radius < 1, "in (0.01, 1) m");
  check("axle_track", axle_track, axle_track > 0.05 && axle_track < 3, "in (0.05, 3) m");
  check("chassis_length", chassis_length, chassis_length > 0, "> 0 m");
  check("chassis_width", chassis_width, chassis_width > 0, "> 0 m");
  check("chassis_height", chassis_height, chassis_height > 0, "> 0 m");
  check("chassis_offset", chassis_offset, std::abs(chassis_offset) < chassis_length, "|.| < chassis_length");
  check("ground_clearance", ground_clearance, ground_clearance > 0 && ground_clearance < 2 * wheel_radius,
        "in (0, 2 wheel_radius) m");
  check("chassis_mass", chassis_mass, chassis_mass > 0, "> 0 kg");
  check("wheel_mass", wheel_mass, wheel_mass > 0, "> 0 kg");
  check("caster_radius", caster_radius, caster_radius > 0 && caster_radius <= wheel_radius, "in (0, wheel_radius] m");
  check("caster_offset", caster_offset, std::abs(caster_offset) > 0.02, "|.| > 0.02 m");
  check("motor_max_torque", motor_max_torque, motor_max_torque > 0, "> 0 N m");
  check("max_speed", max_speed, max_speed > 0, "> 0 m/s");
  check("max_omega", max_omega, max_omega > 0, "> 0 rad/s");
  check("wheel_friction", wheel_friction, wheel_friction > 0, "> 0");
  check("caster_friction", caster_friction, caster_friction >= 0, ">= 0");
  check("wheel_slip", wheel_slip, wheel_slip >= 0, ">= 0");
  check("odometry_radius_error_left", odometry_radius_error_left, std::abs(odometry_radius_error_left) < 0.5,
        "|.| < 0.5");
  check("odometry_radius_error_right", odometry_radius_error_right, std::abs(odometry_radius_error_right) < 0.5,
        "|.| < 0.5");
  check("odometry_track_error", odometry_track_error, std::abs(odometry_track_error) < 0.5, "|.| < 0.5");
  e.throwIfAny();
}

}  // namespace vmnav
