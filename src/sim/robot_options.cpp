#include "vmnav/sim/robot_options.h"

#include <cmath>
#include <string>

#include "vmnav/core/error.h"

namespace vmnav {

void RobotOptions::validate() const {
  std::string bad;
  auto check = [&](const char* name, double v, bool ok) {
    if (!ok || !std::isfinite(v)) bad += (bad.empty() ? "" : "; ") + std::string(name) + " = " + formatValue(v);
  };
  check("wheel_radius", wheel_radius, wheel_radius > 0.01 && wheel_radius < 1);
  check("axle_track", axle_track, axle_track > 0.05 && axle_track < 3);
  check("chassis_length", chassis_length, chassis_length > 0);
  check("chassis_width", chassis_width, chassis_width > 0);
  check("chassis_height", chassis_height, chassis_height > 0);
  check("chassis_offset", chassis_offset, std::abs(chassis_offset) < chassis_length);
  check("ground_clearance", ground_clearance, ground_clearance > 0 && ground_clearance < 2 * wheel_radius);
  check("chassis_mass", chassis_mass, chassis_mass > 0);
  check("wheel_mass", wheel_mass, wheel_mass > 0);
  check("caster_radius", caster_radius, caster_radius > 0 && caster_radius <= wheel_radius);
  check("caster_offset", caster_offset, std::abs(caster_offset) > 0.02);
  check("motor_max_torque", motor_max_torque, motor_max_torque > 0);
  check("max_speed", max_speed, max_speed > 0);
  check("max_omega", max_omega, max_omega > 0);
  check("wheel_friction", wheel_friction, wheel_friction > 0);
  check("caster_friction", caster_friction, caster_friction >= 0);
  check("wheel_slip", wheel_slip, wheel_slip >= 0);
  check("odometry_radius_error_left", odometry_radius_error_left, std::abs(odometry_radius_error_left) < 0.5);
  check("odometry_radius_error_right", odometry_radius_error_right, std::abs(odometry_radius_error_right) < 0.5);
  check("odometry_track_error", odometry_track_error, std::abs(odometry_track_error) < 0.5);
  if (!bad.empty()) throw InputError(std::string("RobotOptions: ") + bad);  // options: no file, every bad field named
}

}  // namespace vmnav
