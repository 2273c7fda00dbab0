#include "vmnav/navigate/navigator_options.h"

#include <cmath>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

ControllerKind parseControllerKind(const std::string& text, const std::string& option) {
  if (text == "chained") return ControllerKind::kChainedForm;
  if (text == "bearing") return ControllerKind::kBearing;
  throw InputError(option, "", "expected 'chained' or 'bearing', got '" + text + "'");
}

std::string toString(ControllerKind kind) { return kind == ControllerKind::kBearing ? "bearing" : "chained"; }

NavigationMethod parseNavigationMethod(const std::string& text, const std::string& option) {
  if (text == "vmnav") return NavigationMethod::kVmnav;
  if (text == "paper") return NavigationMethod::kPaper;
  throw InputError(option, "", "expected 'vmnav' or 'paper', got '" + text + "'");
}

std::string toString(NavigationMethod method) { return method == NavigationMethod::kPaper ? "paper" : "vmnav"; }

namespace {
struct AdditionName {
  Addition addition;
  const char* name;
};
constexpr AdditionName kAdditionNames[] = {
    {Addition::kTaughtArc, "taught_arc"},       {Addition::kLongitudinalSwitch, "longitudinal_switch"},
    {Addition::kFloor, "floor"},                {Addition::kPlanes, "planes"},
    {Addition::kGates, "gates"},                {Addition::kDeadReckoning, "dead_reckoning"},
    {Addition::kProgressCheck, "progress_check"}, {Addition::kGoalChecks, "goal_checks"},
    {Addition::kInPlaceTurn, "in_place_turn"},  {Addition::kGoalProfile, "goal_profile"},
    {Addition::kBlocked, "blocked"},            {Addition::kRouteStart, "route_start"},
    {Addition::kSkipTarget, "skip_target"},     {Addition::kRegainView, "regain_view"},
    {Addition::kStartHeading, "start_heading"}, {Addition::kEpipolar, "epipolar"},
    {Addition::kEpipolarAlone, "epipolar_alone"},
};
}  // namespace

const std::vector<Addition>& allAdditions() {
  static const std::vector<Addition> all = [] {
    std::vector<Addition> v;
    for (const AdditionName& a : kAdditionNames) v.push_back(a.addition);
    return v;
  }();
  return all;
}

std::string toString(Addition addition) {
  for (const AdditionName& a : kAdditionNames)
    if (a.addition == addition) return a.name;
  return "unknown";
}

Addition parseAddition(const std::string& text, const std::string& option) {
  std::string names;
  for (const AdditionName& a : kAdditionNames) {
    if (text == a.name) return a.addition;
    names += std::string(names.empty() ? "" : ", ") + a.name;
  }
  throw InputError(option, "", "expected one of " + names + "; got '" + text + "'");
}

void setAddition(NavigatorOptions& o, Addition addition, bool on) {
  const NavigatorOptions from = on ? NavigatorOptions::vmnav() : NavigatorOptions::paper();
  o.method += (on ? "+" : "-") + toString(addition);
  switch (addition) {
    case Addition::kTaughtArc: o.route.follow_taught_curvature = from.route.follow_taught_curvature; break;
    case Addition::kLongitudinalSwitch: o.route.switch_rule = from.route.switch_rule; break;
    case Addition::kFloor:
      o.estimator.prefer_floor_plane = from.estimator.prefer_floor_plane;
      o.floor_motion_on_goal = from.floor_motion_on_goal;
      break;
    case Addition::kPlanes: o.estimator.max_planes = from.estimator.max_planes; break;
    case Addition::kGates: o.gates.enabled = from.gates.enabled; break;
    case Addition::kDeadReckoning:
      o.dead_reckoning.max_distance = from.dead_reckoning.max_distance;
      o.dead_reckoning.through_relocalization = from.dead_reckoning.through_relocalization;
      break;
    case Addition::kProgressCheck: o.route.min_progress_fraction = from.route.min_progress_fraction; break;
    case Addition::kGoalChecks:
      o.goal.enabled = from.goal.enabled;
      o.goal.retries = from.goal.retries;
      break;
    case Addition::kInPlaceTurn: o.align.tolerance = from.align.tolerance; break;
    case Addition::kGoalProfile:
      o.control.decel_distance = from.control.decel_distance;
      o.final_convergence_distance = from.final_convergence_distance;
      break;
    case Addition::kBlocked: o.blocked.time = from.blocked.time; break;
    case Addition::kRouteStart: o.route_start.enabled = from.route_start.enabled; break;
    case Addition::kSkipTarget: o.skip_unusable_target = from.skip_unusable_target; break;
    case Addition::kRegainView: o.regain.enabled = from.regain.enabled; break;
    case Addition::kStartHeading: o.start_heading.enabled = from.start_heading.enabled; break;
    case Addition::kEpipolar: o.wide_camera_epipolar = from.wide_camera_epipolar; break;
    case Addition::kEpipolarAlone: o.wide_camera_epipolar_alone = on; break;  // opt-in: off in both presets
  }
}

NavigatorOptions::NavigatorOptions() {
  control.convergence_distance = 0.3;
  estimator.min_inliers = 20;
}

NavigatorOptions NavigatorOptions::vmnav() { return NavigatorOptions(); }

NavigatorOptions NavigatorOptions::paper() {
  NavigatorOptions o;
  o.method = "paper";
  o.route.follow_taught_curvature = false;               // the straight line Γ through each key pose
  o.route.switch_rule = SwitchRule::kWholeState;   // reached when the whole state is small
  o.route.min_progress_fraction = 0.0;
  o.control.decel_distance = 0.0;                  // a rough stop: V = 0 on the goal key image
  o.final_convergence_distance = 0.0;
  o.estimator.prefer_floor_plane = false;          // no floor logic
  o.estimator.max_planes = 1;                      // the dominant plane only
  o.floor_motion_on_goal = false;
  o.gates.enabled = false;
  o.dead_reckoning.max_distance = 0.0;
  o.dead_reckoning.through_relocalization = false;
  o.goal.enabled = false;
  o.goal.retries = 0;
  o.align.tolerance = 0.0;                         // no in-place turn
  o.blocked.time = 0.0;
  o.route_start.enabled = false;                   // the route from the localizer's answer
  o.skip_unusable_target = false;
  o.regain.enabled = false;                        // lost on the goal: stop and relocalize
  o.start_heading.enabled = false;                 // the localizer's heading is not used
  o.wide_camera_epipolar = false;                  // the homography's motion, whatever the plane
  o.wide_camera_epipolar_alone = false;            // no plane: no estimate
  return o;
}

NavigatorOptions NavigatorOptions::preset(NavigationMethod method) {
  return method == NavigationMethod::kPaper ? paper() : vmnav();
}

KeyStateEstimatorOptions NavigatorOptions::estimatorOptions() const {
  KeyStateEstimatorOptions eo = estimator;
  eo.homography.seed = seed;
  eo.floor_motion = false;  // on the goal only: Navigator::setTarget()
  return eo;
}

KeyStateEstimatorOptions NavigatorOptions::estimatorOptions(const CentralCamera& camera) const {
  KeyStateEstimatorOptions eo = estimatorOptions();
  // Points on every side of a panorama separate a lateral translation from a
  // rotation; a perspective view's do not (docs/design.md §2.10.16).
  if (wide_camera_epipolar && !camera.isPerspective()) {
    eo.refine_epipolar = true;
    eo.epipolar_without_plane = wide_camera_epipolar_alone;
  }
  return eo;
}

void NavigatorOptions::validate() const {
  internal::OptionErrors e("navigator options");
  e.require(min_correspondences >= 4, "min_correspondences", min_correspondences, ">= 4");
  e.require(std::isfinite(final_convergence_distance) && final_convergence_distance >= 0,
            "final_convergence_distance", final_convergence_distance, ">= 0 m, 0: control.convergence_distance");
  e.require(!goal.enabled || goal.longitudinal_tolerance >= control.stop_tolerance, "goal.longitudinal_tolerance",
            goal.longitudinal_tolerance, ">= control.stop_tolerance");
  e.require(std::isfinite(hold_time) && hold_time >= 0, "hold_time", hold_time, ">= 0 s");
  e.require(std::isfinite(lost_timeout) && lost_timeout > 0, "lost_timeout", lost_timeout, "> 0 s");
  e.require(std::isfinite(relocalize_timeout) && relocalize_timeout > 0, "relocalize_timeout", relocalize_timeout,
            "> 0 s");
  e.require(max_relocalizations >= 0, "max_relocalizations", max_relocalizations, ">= 0");
  e.require(std::isfinite(mission_timeout) && mission_timeout > 0, "mission_timeout", mission_timeout, "> 0 s");
  e.nested("control", control);
  e.nested("bearing", bearing);
  e.nested("estimator", estimator);
  e.nested("features", features);
  e.nested("pattern", pattern);
  e.nested("localizer", localizer);
  e.nested("route_start", route_start);
  e.nested("start_heading", start_heading);
  e.nested("route", route);
  e.nested("gates", gates);
  e.nested("dead_reckoning", dead_reckoning);
  e.nested("goal", goal);
  e.nested("align", align);
  e.nested("blocked", blocked);
  e.nested("regain", regain);
  e.throwIfAny();
}

}  // namespace vmnav
