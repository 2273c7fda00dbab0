// The Navigator's phases on the goal key image (docs/design.md §2.5): the stop,
// the in-place turn (aligning), goal acceptance and the retreat for a new approach.

#include <cmath>

#include "navigate/navigator_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void Navigator::Impl::onGoalStop(const PlanarState& state, double time, NavigationStepReport& report) {
  // Without an in-place turn the decision is taken now. Otherwise it waits for
  // the turn, even when this estimate is outside the tolerances: before the turn
  // the heading error rotates and shifts the view, so the goal check on the
  // floor, which measures the translation without the estimate (and corrects an
  // estimate locked off the truth), can only run after it.
  if (options.align.tolerance <= 0) {
    PlanarState checked = state;
    if (!goalAccepted(checked)) {
      retryOrMiss(checked, report);
      return;
    }
  }
  phase = NavigationPhase::kAligning;
  align_start = time;
  alignStep(true, time, report);
}

bool Navigator::Impl::goalAccepted(PlanarState& state) {
  const GoalVerdict verdict = goal_check.check(state);
  if (verdict.registered) {
    // The estimates were locked on a wrong prediction (the guided floor points
    // follow it): restart the prediction and the gates from the state the floor
    // check measured without one.
    reckoning.restart(verdict.registration);
    gate.accept(verdict.registration);
    state = verdict.registration;
  }
  return verdict.accepted;
}

void Navigator::Impl::alignStep(bool measured, double time, NavigationStepReport& report) {
  report.target_key = follower.targetKey();
  report.route_position = follower.position();
  // The heading error from this frame's estimate, else predicted with odometry
  // (to keep turning); the goal is declared on a visual estimate only.
  const bool known = measured || reckoning.valid();
  const double theta = measured ? report.state.theta : reckoning.predicted().theta;
  const double tolerance = options.align.tolerance;
  if (measured && (tolerance <= 0 || std::abs(theta) <= tolerance)) {
    // The camera is not on the rotation axis: the turn moved it a little.
    PlanarState checked = report.state;
    if (!goalAccepted(checked)) {
      retryOrMiss(checked, report);
      return;
    }
    stopWith(StopReason::kGoalReached, report, "goal key image reached");
    return;
  }
  if (time - align_start > options.align.timeout) {
    PlanarState checked = report.state;
    if (measured && goalAccepted(checked)) {
      stopWith(StopReason::kGoalReached, report,
               "goal key image reached; heading alignment timed out at " + formatValue(theta) + " rad");
    } else {
      stopWith(StopReason::kGoalMissed, report,
               "heading alignment on the goal timed out " +
                   std::string(measured ? "at " + formatValue(theta) + " rad" : "without a visual estimate"));
    }
    return;
  }
  if (!known || !std::isfinite(theta) || tolerance <= 0) {
    report.command = {0.0, 0.0};  // wait for a visual estimate
    if (report.event.empty()) report.event = "on the goal: waiting for a visual estimate";
    last_command = report.command;
    return;
  }
  SteeringInput in;
  in.state.theta = theta;
  in.final_target = true;
  report.command = turn.steer(in).command;
  if (report.event.empty()) report.event = "aligning heading on the goal";
  last_command = report.command;
  last_estimate_time = time;
}

void Navigator::Impl::retryOrMiss(const PlanarState& state, NavigationStepReport& report) {
  const std::string off = goal_check.describe(state);
  if (!goal_check.canRetry()) {
    stopWith(StopReason::kGoalMissed, report,
             "stopped on the goal key image outside the goal tolerances after " +
                 std::to_string(goal_check.attempts()) + " retries (" + off + ")");
    return;
  }
  goal_check.startRetry();
  phase = NavigationPhase::kRetreating;
  law->reset();
  retreat.reset();
  report.command = {0.0, 0.0};
  last_command = report.command;
  report.event = "goal missed (" + off + "): backing up " + formatValue(options.goal.retreat_distance) +
                 " m for approach " + std::to_string(goal_check.attempts() + 1);
}

}  // namespace vmnav
