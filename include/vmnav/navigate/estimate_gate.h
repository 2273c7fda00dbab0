#pragma once
/// @file
/// The gates on visual state estimates (docs/design.md §2.5, departure `gates`):
/// an estimate that jumps from the last one (carried by odometry), or, on a new
/// target, disagrees with the odometric prediction, is rejected, unless a
/// consistent family of rejected estimates overrides the gates
/// (rejected_estimates.h). Measure or defer (§2.10.3): a gate with nothing to
/// compare the estimate with says so and defers to it, it never vetoes it.

#include <string>

#include "vmnav/geometry/planar_state.h"
#include "vmnav/navigate/rejected_estimates.h"

namespace vmnav {

/// Options of EstimateGate.
struct EstimateGateOptions {
  /// Off: every estimate is accepted (the paper's method).
  bool enabled = true;
  double max_state_jump = 0.15;    ///< larger frame-to-frame change of s or y: rejected (m)
  double max_heading_jump = 0.15;  ///< larger frame-to-frame change of theta: rejected (rad)
  /// On the goal key image the jump gate on s and y is tighter, as the estimates
  /// grow precise near it: min(max_state_jump, goal_jump_base + goal_jump_slope
  /// |s|), with s the predicted one (m, and m per m). A single estimate off by
  /// 2 cm would otherwise stop the robot 2 cm short of the goal.
  double goal_jump_base = 0.01;
  double goal_jump_slope = 0.1;  ///< see goal_jump_base (m/m)
  /// On a new target, the first estimates are rejected when s or y differ from
  /// the odometric prediction by more than this (m) ...
  double max_prediction_gap = 0.3;
  double max_prediction_heading_gap = 0.3;  ///< ... or theta by more than this (rad)
  /// When a family of rejected estimates overrides the gates: a consistent family
  /// is a genuine change of the state (after a stop) or a drifted prediction.
  RejectedEstimatesOptions families;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// What the gate knows about the frame besides the estimate.
struct GateContext {
  bool final_target = false;  ///< the target is the goal key image
  /// The odometric prediction (dead_reckoning.h), or null.
  const PlanarState* prediction = nullptr;
  /// Apply the prediction gate on a new target (the visual-progress laws only).
  bool prediction_gate = true;
  /// A family may override the gates with this estimate (false: it puts the
  /// robot on the target before the wheels could have got there).
  bool may_override = true;
  /// The robot's heading in the target key frame measured otherwise (rad): the
  /// localizer's, carried by odometry (start_heading.h), or null. With no last
  /// estimate and no prediction, the first estimates whose theta differs from it
  /// by more than `heading_prior_gap` are rejected.
  const double* heading_prior = nullptr;
  double heading_prior_gap = 0.3;  ///< see `heading_prior` (rad)
};

/// Result of EstimateGate::check().
struct GateDecision {
  bool accepted = true;  ///< the estimate may be used
  /// The gates could not measure: there was nothing to compare the estimate with
  /// (the first estimate on a target without an odometric prediction, or with
  /// the prediction gate off), so they deferred to the estimate and accepted it.
  bool deferred = false;
  /// A consistent family of rejected estimates overrode the gates (accepted).
  bool overridden = false;
  /// Why rejected ("jump", "disagrees with the odometric prediction",
  /// "disagrees with the localizer's heading") or why deferred ("no prior: ...").
  std::string reason;
  /// Which check decided, as log.csv's decided_by names it: "gate" (compared
  /// with the reference: accepted within the tolerance, or rejected),
  /// "gate_override" (a family overrode), "gate_deferred" (nothing to compare
  /// with), "estimate" (the gates are off).
  std::string decided_by = "estimate";
};

/// The gates, with the last accepted estimate on the current target.
class EstimateGate {
 public:
  /// Validates `options` (InputError).
  explicit EstimateGate(const EstimateGateOptions& options = {});
  /// Checks `estimate`; an accepted estimate becomes the last one.
  GateDecision check(const PlanarState& estimate, const GateContext& context);
  /// A new target: no last estimate, no family.
  void reset();
  /// `state` becomes the last accepted estimate (measured otherwise, e.g. by the
  /// floor registration of the goal check); the families are forgotten.
  void accept(const PlanarState& state);
  /// An estimate was accepted on the current target.
  bool hasLast() const { return has_last_; }
  /// The last accepted estimate (meaningful when hasLast()).
  const PlanarState& last() const { return last_; }
  /// The jump tolerance on s and y for `context` (m).
  double jumpTolerance(const GateContext& context) const;
  /// The options in use.
  const EstimateGateOptions& options() const { return options_; }

 private:
  EstimateGateOptions options_;
  RejectedEstimates rejected_;
  PlanarState last_;
  bool has_last_ = false;
};

}  // namespace vmnav
