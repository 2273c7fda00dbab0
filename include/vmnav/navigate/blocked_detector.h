#pragma once
/// @file
/// The blocked-robot detector (docs/design.md §2.5, departure `blocked`): the
/// commands asked for travel, the view of the target did not change. Vision, not
/// the wheels, says whether the robot moves.

#include <deque>
#include <optional>
#include <string>

#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// Options of BlockedDetector.
struct BlockedDetectorOptions {
  /// When the commands asked for a net travel (the sum of V dt) of at least
  /// `min_commanded` over the last `time` seconds, but every visual estimate on
  /// the target over that time lies within `max_seen_fraction` of that distance
  /// of the current one, the robot is blocked (pushing against an obstacle,
  /// wheels slipping in place). (s; 0: no check.)
  double time = 5.0;
  double min_commanded = 0.3;      ///< (m), see `time`
  double max_seen_fraction = 0.2;  ///< in [0, 1), see `time`
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Accounts the commands and the visual estimates frame by frame.
class BlockedDetector {
 public:
  /// Validates `options` (InputError).
  explicit BlockedDetector(const BlockedDetectorOptions& options = {});
  /// One frame at `time` (s), `dt` (s) after the previous one: the previous
  /// command's speed acted during `dt`; `estimate`, when not null, is this
  /// frame's visual estimate on key image `key`. Returns the message of a
  /// blocked robot, or nothing.
  std::optional<std::string> update(double time, double dt, int key, const PlanarState* estimate);
  /// The speed of the command sent this frame (m/s): it acts until the next update().
  void commanded(double v) { last_v_ = v; }
  /// The options in use.
  const BlockedDetectorOptions& options() const { return options_; }

 private:
  struct Sample {
    double time, commanded;
    int key;
    PlanarState state;
  };
  BlockedDetectorOptions options_;
  std::deque<Sample> samples_;
  double commanded_ = 0.0;  // signed sum of V dt (m)
  double last_v_ = 0.0;     // (m/s)
};

}  // namespace vmnav
