// The Navigator's route start (docs/design.md §2.5, §2.10.10, §2.10.15):
// localizing and relocalizing, planning the route from the start it chooses,
// and the turn onto the start key image's heading.

#include <cmath>
#include <sstream>

#include "navigate/navigator_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

namespace {
VelocityCommand stopCommand() { return {0.0, 0.0}; }
}  // namespace

bool Navigator::Impl::localizeStep(const Frame& frame, const Odometry& odometry, NavigationStepReport& report) {
  report.command = stopCommand();
  if (lost_since < 0) lost_since = frame.timestamp;
  if (!report.dropped_frame && localizeAndPlan(frame.image, odometry, report)) {
    if (phase == NavigationPhase::kRelocalizing) report.event = "replanned: " + report.event;
    phase = NavigationPhase::kFollowing;
    lost_since = -1;
    last_estimate_time = frame.timestamp;
    follower.startTravel(odometry);
    if (start_heading.needsTurn(odometry)) {
      phase = NavigationPhase::kTurning;
      turn_start = frame.timestamp;
      appendEvent(report, "turning in place onto key image " + std::to_string(follower.targetKey()) +
                              "'s heading (the localizer's: " + formatValue(start_heading.carried(odometry)) +
                              " rad)");
    }
    return true;
  }
  if (!finished() && frame.timestamp - lost_since > options.relocalize_timeout) {
    const std::string limit = "no key image found for " + formatValue(options.relocalize_timeout) + " s" +
                              (unshared_view.empty() ? std::string() : "; " + unshared_view);
    if (phase == NavigationPhase::kLocalizing) {
      stopWith(StopReason::kNotLocalized, report, limit);
    } else if (!report.dropped_frame && deferToGoalEstimate(frame.image, limit, report)) {
      return false;
    } else {
      stopWith(StopReason::kLost, report, limit);
      appendDecision(report, "relocalization_limit");
    }
  }
  return false;
}

bool Navigator::Impl::localizeAndPlan(const cv::Mat& image, const Odometry& odometry,
                                      NavigationStepReport& report) {
  const LocalizationResult loc = localizer->localize(image);
  if (!loc.found) {
    report.event = "localization: no key image found";
    return false;
  }
  RouteStart start = chooseRouteStart(memory, loc, goal, options.route_start);
  if (!start.route.found) {
    stopWith(StopReason::kUnreachableGoal, report,
             "no route from key image " + std::to_string(loc.key_id) + " to goal " + std::to_string(goal) + ": " +
                 start.route.reason);
    return false;
  }
  follower.setRoute(std::move(start.route));
  reckoning.clear();
  std::ostringstream os;
  os << "localized at key image " << loc.key_id << " (score " << loc.score << ")";
  if (start.changed)
    os << ", route from key image " << start.key_id << " (" << start.alternatives + 1
       << " near-equal candidates, the cheapest route)";
  os << ", route of " << follower.route().size() << " key images";
  report.event = os.str();
  report.route_planned = true;
  setTarget(0);
  for (const LocalizationCandidate& c : loc.candidates)
    if (c.key_id == follower.targetKey() && c.heading_measured) start_heading.measured(c.heading, odometry);
  carryPrediction(odometry, report);
  localized_on_goal = follower.finalTarget();
  goal_estimate_fresh = false;
  law->reset();
  return true;
}

void Navigator::Impl::carryPrediction(const Odometry& odometry, NavigationStepReport& report) {
  if (!carried.valid()) return;
  const CarriedPrediction kept = carried;
  carried.clear();
  const DeadReckoningOptions& dr = options.dead_reckoning;
  if (!dr.through_relocalization || dr.max_distance <= 0) return;
  double travel = 0.0;
  const std::optional<PlanarState> state = kept.in(memory, follower.targetKey(), odometry, &travel);
  if (!state) return;
  // Within the distance dead reckoning may drive on, the localizer's key image
  // near where the prediction puts the robot, and its heading (when measured)
  // agreeing with the prediction's.
  if (travel >= dr.max_distance || std::hypot(state->s, state->y) > dr.max_distance) return;
  if (start_heading.valid() &&
      std::abs(wrapAngle(state->theta - start_heading.carried(odometry))) > options.start_heading.max_gap)
    return;
  reckoning.carry(*state, odometry, travel, report.timestamp);
  appendEvent(report, "prediction carried through the relocalization (s " + formatValue(state->s) + " m, y " +
                          formatValue(state->y) + " m, theta " + formatValue(state->theta) + " rad, " +
                          formatValue(travel) + " m since the last estimate)");
}

void Navigator::Impl::turnStep(const Frame& frame, const Odometry& odometry, double dt,
                               NavigationStepReport& report) {
  report.target_key = follower.targetKey();
  report.route_position = follower.position();
  report.command = stopCommand();
  const double theta = start_heading.carried(odometry);
  if (std::abs(theta) <= options.start_heading.turn_tolerance) {
    // Turned: law (4) and the gates take over, the first estimates checked
    // against this heading (docs/design.md §2.10.15).
    phase = NavigationPhase::kFollowing;
    last_estimate_time = frame.timestamp;
    follower.startTravel(odometry);
    law->reset();
    report.event = "turned onto key image " + std::to_string(follower.targetKey()) + "'s heading (" +
                   formatValue(theta) + " rad left)";
  } else if (frame.timestamp - turn_start > options.start_heading.turn_timeout) {
    start_heading.clear();
    relocalizeOrGiveUp(frame.image, report);
    appendEvent(report, "the turn onto the start key image's heading timed out");
  } else {
    SteeringInput in;
    in.state.theta = theta;
    in.dt = dt;
    report.command = start_turn.steer(in).command;
    last_estimate_time = frame.timestamp;  // a manoeuvre, not a loss
    if (report.event.empty()) report.event = "turning onto the start key image's heading";
  }
  last_command = report.command;
}

}  // namespace vmnav
