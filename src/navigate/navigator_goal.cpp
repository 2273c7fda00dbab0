// The Navigator's phases on the goal key image (docs/design.md §2.5): the stop,
// the in-place turn (aligning), goal acceptance and the retreat for a new approach.

#include <cmath>

#include "navigate/navigator_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void Navigator::Impl::onGoalStop(double time, NavigationStepReport& report) {
  // The decision waits for the in-place turn (alignStep() takes it at once
  // without one), even when this estimate is outside the tolerances: before the
  // turn the heading error rotates and shifts the view, so the goal check on
  // the floor, which measures the translation without the estimate (and
  // corrects an estimate locked off the truth), can only run after it.
  phase = NavigationPhase::kAligning;
  align_start = time;
  repeat_wait_start = -1.0;
  alignStep(true, time, report);
}

bool Navigator::Impl::goalAccepted(PlanarState& state, NavigationStepReport& report) {
  const GoalVerdict verdict = goal_check.check(state, odometry_now);
  appendDecision(report, verdict.decidedBy());
  if (verdict.registered) {
    // The estimates were locked on a wrong prediction (the guided floor points
    // follow it): restart the prediction and the gates from the state the floor
    // check measured without one.
    reckoning.restart(verdict.registration);
    gate.accept(verdict.registration);
    state = verdict.registration;
    has_goal_estimate = true;
    goal_estimate_fresh = true;
    goal_estimate = verdict.registration;
    goal_estimate_odometry = odometry_now;
  }
  return verdict.accepted;
}

std::string Navigator::Impl::reachedEvent(const std::string& what) const {
  const GoalVerdict& v = goal_check.lastVerdict();
  if (v.repeat == CheckOutcome::kAgrees)
    return what + " (decided by " + std::to_string(v.repeated.count) +
           " estimates of measured range: median s = " + formatValue(v.repeated.median.s) +
           " m, y = " + formatValue(v.repeated.median.y) + " m; " + v.deferred + ")";
  return v.deferred.empty() ? what : what + " (deferred to the estimate: " + v.deferred + ")";
}

PlanarState Navigator::Impl::carriedGoalEstimate() const {
  DeadReckoning carry;
  carry.measured(goal_estimate, goal_estimate_odometry, 0.0);
  carry.propagate(odometry_now);
  return carry.predicted();
}

bool Navigator::Impl::startRegain(NavigationStepReport& report) {
  // Only where a relocalization found the robot on the goal key image: a first
  // loss relocalizes (a fresh start that trusts no estimate), and the manoeuvre
  // never runs on an estimate the localizer did not confirm (docs/design.md §2.10.14).
  if (!finalTarget() || !localized_on_goal || !visualProgress() || deferred_goal) return false;
  const bool prior = has_goal_estimate && goal_estimate_fresh;
  const PlanarState at = prior ? carriedGoalEstimate() : PlanarState{};
  if (!regain.mayStart(prior ? &at : nullptr)) return false;
  regain.start(prior ? &at : nullptr, odometry_now);
  // A new approach: its first estimate meets the prediction gate, or, without a
  // prior, the gates defer to it.
  gate.reset();
  phase = NavigationPhase::kRegaining;
  law->reset();
  retreat.reset();
  report.phase = phase;
  report.command = regain.step(odometry_now);
  last_command = report.command;
  report.event = "no estimate on the goal key image, where the localizer put the robot (" +
                 (prior ? "last estimate carried by odometry: s = " + formatValue(at.s) + " m, y = " +
                              formatValue(at.y) + " m"
                        : std::string("no estimate since")) +
                 "): regaining a view, attempt " + std::to_string(regain.attempts()) + " of " +
                 std::to_string(options.regain.max_attempts);
  return true;
}

void Navigator::Impl::regainStep(const Frame& frame, const Odometry& odometry, double dt,
                                 NavigationStepReport& report) {
  report.target_key = follower.targetKey();
  report.route_position = follower.position();
  const bool ok = !report.dropped_frame && measure(frame.image, odometry, report);
  if (ok) {
    // A view of the goal again: approach it along its axis, as after a retreat.
    const std::string how = regain.describe();
    regain.stop();
    regained = true;
    // A new approach: the repeat check starts again (the estimates before the
    // manoeuvre stay for a decision the relocalization limit defers, above).
    goal_check.clearEstimates();
    phase = NavigationPhase::kFollowing;
    law->reset();
    updatePrediction(true, odometry, frame.timestamp, report.state);
    last_estimate_time = frame.timestamp;
    lost_since = -1;
    appendEvent(report, "view of the goal regained (" + how + "): approaching it again");
    estimateStep(odometry, dt, report);
    return;
  }
  report.command = regain.step(odometry);
  last_command = report.command;
  if (!regain.failed()) {
    if (report.event.empty()) report.event = "regaining a view of the goal: " + toString(regain.stage());
    return;
  }
  // Every stage done, back at the start pose, and still no estimate: stop and
  // relocalize as without the manoeuvre (the relocalization limit then decides).
  const std::string how = regain.describe();
  regain.stop();
  phase = NavigationPhase::kFollowing;
  appendDecision(report, "regain_view");
  relocalizeOrGiveUp(report.dropped_frame ? cv::Mat() : frame.image, report);
  report.event = "no view of the goal regained (" + how + "); " + report.event;
}

bool Navigator::Impl::deferToGoalEstimate(const cv::Mat& image, const std::string& limit,
                                          NavigationStepReport& report) {
  if (!options.goal.enabled || !has_goal_estimate || deferred_goal) return false;
  const PlanarState at = carriedGoalEstimate();
  if (std::abs(at.s) > options.goal.longitudinal_tolerance || std::abs(at.y) > options.goal.lateral_tolerance)
    return false;
  // The relocalization limit cannot tell a robot lost whose last estimate puts
  // it on the goal (docs/design.md §2.10.14): the goal is decided on that
  // estimate, carried by odometry, after the in-place turn on it; the checks
  // that can measure on this view still veto.
  deferred_goal = true;
  goal_check.observe(Correspondences{}, image);
  appendDecision(report, "relocalization_limit_deferred");
  phase = NavigationPhase::kAligning;
  report.phase = phase;
  align_start = report.timestamp;
  repeat_wait_start = -1.0;
  law->reset();
  report.command = {0.0, 0.0};
  last_command = report.command;
  report.event = limit + ", but the last estimate on the goal (carried by odometry: s = " + formatValue(at.s) +
                 " m, y = " + formatValue(at.y) + " m, theta = " + formatValue(at.theta) +
                 " rad) is within the goal tolerances: the goal is decided on it";
  return true;
}

void Navigator::Impl::alignStep(bool measured, double time, NavigationStepReport& report) {
  report.target_key = follower.targetKey();
  report.route_position = follower.position();
  // The heading error from this frame's estimate, else predicted with odometry
  // (to keep turning); the goal is declared on a visual estimate only, or, when
  // the relocalization limit deferred, on the last one carried by odometry.
  const bool on_carried = deferred_goal && !measured;
  const bool known = measured || on_carried || reckoning.valid();
  const PlanarState carried = on_carried ? carriedGoalEstimate() : PlanarState{};
  const double theta = measured ? report.state.theta : on_carried ? carried.theta : reckoning.predicted().theta;
  const double tolerance = options.align.tolerance;
  if ((measured || on_carried) && (tolerance <= 0 || std::abs(theta) <= tolerance)) {
    // The camera is not on the rotation axis: the turn moved it a little.
    PlanarState checked = measured ? report.state : carried;
    if (!goalAccepted(checked, report)) {
      // Too few estimates of measured range yet to decide on (docs/design.md
      // §2.10.18): hold still for them, as long as a visual estimate may be
      // missing (lost_timeout).
      if (measured && goal_check.lastVerdict().wait) {
        if (repeat_wait_start < 0) repeat_wait_start = time;
        if (time - repeat_wait_start <= options.lost_timeout) {
          report.command = {0.0, 0.0};
          last_command = report.command;
          appendEvent(report, "on the goal: " + std::to_string(goal_check.lastVerdict().repeated.count) +
                                  " estimates of measured range, waiting for " +
                                  std::to_string(options.goal.repeated.min_count));
          return;
        }
      }
      if (on_carried) {
        stopWith(StopReason::kGoalMissed, report,
                 "the last estimate on the goal is refused by the goal checks (" + goal_check.describe(checked) + ")");
        return;
      }
      retryOrMiss(checked, report);
      return;
    }
    stopWith(StopReason::kGoalReached, report,
             reachedEvent(on_carried ? "goal key image reached on the last estimate, carried by odometry"
                                     : "goal key image reached"));
    return;
  }
  if (time - align_start > options.align.timeout) {
    PlanarState checked = report.state;
    if (measured && goalAccepted(checked, report)) {
      stopWith(StopReason::kGoalReached, report,
               reachedEvent("goal key image reached; heading alignment timed out at " + formatValue(theta) + " rad"));
    } else {
      stopWith(StopReason::kGoalMissed, report,
               "heading alignment on the goal timed out " +
                   std::string(measured ? "at " + formatValue(theta) + " rad" : "without a visual estimate"));
    }
    return;
  }
  // No estimate for lost_timeout on the goal: move to see it again (docs/design.md §2.10.14).
  if (!known && startRegain(report)) return;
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
  repeat_wait_start = -1.0;
  if (!goal_check.canRetry()) {
    stopWith(StopReason::kGoalMissed, report,
             std::string(goal_check.lastVerdict().unmeasured ? "stopped on the goal key image without measuring the goal pose"
                                                             : "stopped on the goal key image outside the goal tolerances") +
                 " after " + std::to_string(goal_check.attempts()) + " retries (" + off + ")");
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
