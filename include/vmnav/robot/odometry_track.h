#pragma once
/// @file
/// Recorded odometry as a function of time: the odometry at an image's time.

#include <optional>
#include <string>
#include <vector>

#include "vmnav/robot/drive.h"

namespace vmnav {

/// A time-ordered series of odometry samples (e.g. from loadTumOdometry()),
/// interpolated at any time within its span, to give each image of a recording
/// the odometry of the moment it was taken.
class OdometryTrack {
 public:
  /// Takes the samples, which must be at least one, with finite poses and
  /// strictly increasing timestamps; throws InputError naming `source` (the file
  /// they came from) and the first bad sample otherwise.
  explicit OdometryTrack(std::vector<Odometry> samples, const std::string& source = "odometry");

  /// The odometry at time `t` (s), stamped `t`: a sample itself (bit for bit) at
  /// its own time; between two samples, x and y linear in time and the yaw turning
  /// linearly along the shorter way from the first sample's yaw to the second's
  /// (through ±pi when that is shorter), wrapped to (-pi, pi]. Empty when `t` lies
  /// outside [start(), end()] or is not finite.
  std::optional<Odometry> at(double t) const;

  /// Time of the first sample (s).
  double start() const { return samples_.front().timestamp; }
  /// Time of the last sample (s).
  double end() const { return samples_.back().timestamp; }
  /// The samples, in time order.
  const std::vector<Odometry>& samples() const { return samples_; }

 private:
  std::vector<Odometry> samples_;
};

}  // namespace vmnav
