#pragma once
/// @file
/// The families of state estimates the navigator's gates rejected since the last
/// accepted one, and when a family overrides the gates.
///
/// Between two frames the planar state changes by millimetres, so an estimate
/// far from the reference state (the state predicted by odometry, else the last
/// estimate) is rejected: a wrong plane or decomposition. But the reference can
/// be wrong too (a drifted prediction, a wrong first estimate on a new key
/// image), and then every right estimate is rejected. Right estimates agree with
/// each other, wrong ones rarely do: rejected estimates are grouped by their
/// offset from the reference, and a family that reaches a few members is taken
/// as a genuine change of the state. Estimates that agree with each other far
/// beyond what a drift explains come from a rigid wrong match (an occluder's
/// features matched to the key image): such a family never overrides.

#include <cstddef>
#include <vector>

#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// True when `a` and `b` differ by at most `position_tolerance` in s and in y
/// (m) and `heading_tolerance` in theta (rad, the difference wrapped to (-pi, pi]).
bool statesAgree(const PlanarState& a, const PlanarState& b, double position_tolerance, double heading_tolerance);

/// Options of RejectedEstimates.
struct RejectedEstimatesOptions {
  /// Members a family needs to override the gates (count, >= 1; 1: no gate).
  int override_frames = 5;
  /// Largest offset from the reference, in s and in y, of a family that may
  /// override (m, > 0; infinity: no bound).
  double max_override_offset = 1.0;
  /// Families kept; a new family beyond them replaces the oldest (count, >= 1).
  /// On a goal key image whose estimates scatter from frame to frame, the right
  /// family must outlive the wrong ones long enough to collect override_frames
  /// (perspective trial 27 of seed 1 lost it among 4 and stopped 27 cm short).
  int max_families = 8;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The rejected estimates since the last accepted one, grouped into families of
/// one offset from the reference state.
class RejectedEstimates {
 public:
  /// Validates `options` (InputError).
  explicit RejectedEstimates(const RejectedEstimatesOptions& options = {});

  /// Adds `estimate`, rejected against `reference`, to the family whose offset
  /// (`estimate - reference`, theta wrapped to (-pi, pi]) agrees with its own
  /// within `position_tolerance` in s and in y (m) and `heading_tolerance` in
  /// theta (rad), else to a new family; the family keeps the latest offset.
  /// Returns true when the family now overrides the gates: it has
  /// `override_frames` members, this offset is within `max_override_offset`,
  /// and `may_override` (the caller's own condition on this estimate).
  bool add(const PlanarState& estimate, const PlanarState& reference, double position_tolerance,
           double heading_tolerance, bool may_override = true);

  /// Forgets every family (an estimate was accepted, or the reference reset).
  void clear() { families_.clear(); }
  /// Families kept (count).
  std::size_t families() const { return families_.size(); }
  /// The options in use.
  const RejectedEstimatesOptions& options() const { return options_; }

 private:
  struct Family {
    PlanarState offset;  // of its latest member
    int count = 0;
  };
  RejectedEstimatesOptions options_;
  std::vector<Family> families_;  // oldest first
};

}  // namespace vmnav
