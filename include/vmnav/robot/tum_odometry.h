#pragma once
/// @file
/// Reading a robot's recorded odometry from a TUM trajectory file.

#include <string>
#include <vector>

#include "vmnav/robot/drive.h"

namespace vmnav {

/// Options of loadTumOdometry().
struct TumOdometryOptions {
  /// A quaternion is unit when its norm is within this of 1 (unitless, >= 0, < 1).
  double quaternion_tolerance = 1e-3;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Reads a TUM-format trajectory: one sample per line, `timestamp x y z qx qy qz
/// qw` separated by white space (s, m, m, m, then the orientation of the robot in
/// the odometry frame as a unit quaternion); empty lines and lines starting with
/// `#` are skipped. The samples come back as planar odometry `oPr`: x, y and the
/// yaw of the quaternion (rad, about z, in (-pi, pi]); z, roll and pitch are
/// dropped. Returns at least one sample, timestamps strictly increasing.
///
/// Throws InputError on a file that cannot be read or holds no sample, and on the
/// first bad line, naming `path:line`, the field and the value: a line without
/// exactly 8 fields, a field that is not a number, a non-finite number, a
/// timestamp not after the previous one, a quaternion whose norm is not 1.
std::vector<Odometry> loadTumOdometry(const std::string& path, const TumOdometryOptions& options = {});

}  // namespace vmnav
