#pragma once
/// @file
/// The heading at the start of a route, measured by the localizer (docs/design.md
/// §2.10.15, departure `start_heading`).
///
/// An omnidirectional camera's localizer measures the robot's yaw relative to the
/// key image it found, from the circular shift of the panoramas, independently of
/// any homography. After a (re)localization onto a key image of a path taught the
/// other way through the same place (or at a corner), that yaw can be anything up
/// to 180 deg: far outside the domain of law (4) (|theta| < 90 deg) and of the
/// estimator's decompositions, whose first estimate then passes the gates, which
/// have nothing to compare it with. The heading, carried by the odometry's yaw
/// since, is that something: the robot first turns in place onto it when it is
/// large, and the first estimates on the route's first key image must agree with
/// it.

#include "vmnav/robot/drive.h"

namespace vmnav {

/// Options of StartHeading.
struct StartHeadingOptions {
  /// Use the localizer's heading at all (false: the paper's method; a camera
  /// whose localizer does not measure it, e.g. a perspective one, never does).
  bool enabled = true;
  /// Turn in place onto the start key image's heading first when the measured
  /// |heading| is above this (rad, about 29 deg: half-way to law (4)'s limit of
  /// 90 deg, and more than the estimator's first estimates are checked against).
  /// 0: never turn (a robot that cannot turn in place).
  double turn_threshold = 0.5;
  /// The turn ends when the carried |heading| is below this (rad, about 6 deg;
  /// law (4) and the gates take over from there).
  double turn_tolerance = 0.1;
  /// Give up the turn after this long (s) and relocalize.
  double turn_timeout = 20.0;
  /// The first estimates on the start key image are rejected when their theta
  /// differs from the carried heading by more than this (rad, about 17 deg;
  /// the panorama shift is measured to a few degrees).
  double max_gap = 0.3;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The localizer's heading of the robot in the start key frame, carried by the
/// wheel odometry's yaw. Valid from a localization that measured it until the
/// first estimate on the start key image is accepted, or the target changes.
class StartHeading {
 public:
  /// Validates `options` (InputError).
  explicit StartHeading(const StartHeadingOptions& options = {});
  /// A localization measured `heading` (rad, the robot's yaw in the key frame,
  /// counter-clockwise) with the odometry of its frame.
  void measured(double heading, const Odometry& odometry);
  /// Forgets the heading.
  void clear() { valid_ = false; }
  /// There is a heading to compare with.
  bool valid() const { return valid_; }
  /// The heading carried to `odometry` (rad, wrapped to (-pi, pi]); meaningful when valid().
  double carried(const Odometry& odometry) const;
  /// The robot must turn in place before following: valid and |heading| above turn_threshold.
  bool needsTurn(const Odometry& odometry) const;
  /// The options in use.
  const StartHeadingOptions& options() const { return options_; }

 private:
  StartHeadingOptions options_;
  bool valid_ = false;
  double heading_ = 0.0;
  Odometry odometry_;
};

}  // namespace vmnav
