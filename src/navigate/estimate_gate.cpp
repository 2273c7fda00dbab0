#include "vmnav/navigate/estimate_gate.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

void EstimateGateOptions::validate() const {
  internal::OptionErrors e("estimate gate options");
  e.require(std::isfinite(max_state_jump) && max_state_jump > 0, "max_state_jump", max_state_jump, "> 0 m");
  e.require(std::isfinite(max_heading_jump) && max_heading_jump > 0, "max_heading_jump", max_heading_jump,
            "> 0 rad");
  e.require(std::isfinite(goal_jump_base) && goal_jump_base > 0, "goal_jump_base", goal_jump_base, "> 0 m");
  e.require(std::isfinite(goal_jump_slope) && goal_jump_slope >= 0, "goal_jump_slope", goal_jump_slope, ">= 0");
  e.require(std::isfinite(max_prediction_gap) && max_prediction_gap > 0, "max_prediction_gap", max_prediction_gap,
            "> 0 m");
  e.require(std::isfinite(max_prediction_heading_gap) && max_prediction_heading_gap > 0,
            "max_prediction_heading_gap", max_prediction_heading_gap, "> 0 rad");
  e.nested("families", families);
  e.throwIfAny();
}

EstimateGate::EstimateGate(const EstimateGateOptions& options) : options_(options), rejected_(options.families) {
  options_.validate();
}

double EstimateGate::jumpTolerance(const GateContext& context) const {
  if (!context.final_target || !context.prediction) return options_.max_state_jump;
  return std::min(options_.max_state_jump,
                  options_.goal_jump_base + options_.goal_jump_slope * std::abs(context.prediction->s));
}

GateDecision EstimateGate::check(const PlanarState& estimate, const GateContext& context) {
  GateDecision d;
  const double jump = jumpTolerance(context);
  // A rejected estimate counts towards overriding the gates only with the
  // others of its family, those whose offset from the reference agrees with
  // its own: a wrong plane or decomposition is rarely consistent from frame
  // to frame, a genuine change of the state (or a drifted prediction) is.
  auto rejects = [&](const PlanarState& reference, const char* why) {
    if (rejected_.add(estimate, reference, jump, options_.max_heading_jump, context.may_override)) {
      d.overridden = true;
      d.decided_by = "gate_override";
      return false;
    }
    d.accepted = false;
    d.reason = why;
    return true;
  };
  const bool predicted = options_.enabled && context.prediction && context.prediction_gate;
  // No last estimate and no prediction, but the heading measured by the
  // localizer (docs/design.md §2.10.15, departure `start_heading`, which gives
  // it whether or not the other gates are on): the first estimates must agree
  // with it.
  if (!has_last_ && !predicted && context.heading_prior) {
    d.decided_by = "gate";
    const PlanarState reference{estimate.s, estimate.y, *context.heading_prior};
    if (std::abs(wrapAngle(estimate.theta - reference.theta)) > context.heading_prior_gap &&
        rejects(reference, "disagrees with the localizer's heading"))
      return d;
    accept(estimate);
    return d;
  }
  if (options_.enabled) {
    d.decided_by = "gate";
    // Between two frames (1/30 s) the state changes by millimetres: a jump from
    // the last estimate, carried by the odometry since, is a wrong plane or a bad
    // decomposition.
    if (has_last_) {
      const PlanarState& reference = context.prediction ? *context.prediction : last_;
      if (!statesAgree(estimate, reference, jump, options_.max_heading_jump) && rejects(reference, "jump"))
        return d;
    }
    // On a new target the first estimates must agree with the state predicted
    // from the previous target and the taught odometry (a wrong plane or scale
    // would otherwise pass the target, or several, in one frame).
    if (!has_last_ && predicted) {
      const PlanarState& p = *context.prediction;
      const bool off = std::abs(estimate.s - p.s) > options_.max_prediction_gap ||
                       std::abs(estimate.y - p.y) > options_.max_prediction_gap ||
                       std::abs(wrapAngle(estimate.theta - p.theta)) >
                           options_.max_prediction_heading_gap;
      if (off && rejects(p, "disagrees with the odometric prediction")) return d;
    }
    // Nothing to compare with (docs/design.md §2.10.3, measure or defer): the
    // gates cannot tell a wrong estimate from a right one and defer to it.
    if (!has_last_ && !predicted) {
      d.deferred = true;
      d.decided_by = "gate_deferred";
      d.reason = context.prediction ? "no prior: the prediction gate is off for this law"
                                    : "no prior: the first estimate on the target, without an odometric prediction";
    }
  }
  accept(estimate);
  return d;
}

void EstimateGate::reset() {
  has_last_ = false;
  rejected_.clear();
}

void EstimateGate::accept(const PlanarState& state) {
  rejected_.clear();
  last_ = state;
  has_last_ = true;
}

}  // namespace vmnav
