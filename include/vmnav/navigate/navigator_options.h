#pragma once
/// @file
/// The options of the Navigator (docs/design.md §2.5): the options of each of
/// its parts, nested, and the two presets, the paper's method and vmnav's.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vmnav/control/bearing_law.h"
#include "vmnav/control/chained_form_controller.h"
#include "vmnav/control/in_place_turn.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/navigate/blocked_detector.h"
#include "vmnav/navigate/dead_reckoning.h"
#include "vmnav/navigate/estimate_gate.h"
#include "vmnav/navigate/goal_acceptance.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/navigate/regain_view.h"
#include "vmnav/navigate/route_follower.h"
#include "vmnav/navigate/route_start.h"
#include "vmnav/navigate/start_heading.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/pattern_correspondence_source.h"
#include "vmnav/tracking/tracker_kind.h"

namespace vmnav {

/// Which steering law follows the route.
enum class ControllerKind {
  kChainedForm,  ///< law (4) on (y, theta) from the homography (the method)
  kBearing,      ///< baseline: omega from the median bearing offset, odometry for progress
};

/// Parses "chained" / "bearing" (throws InputError naming `option`).
ControllerKind parseControllerKind(const std::string& text, const std::string& option = "--controller");
/// "chained" / "bearing".
std::string toString(ControllerKind kind);

/// A named set of navigator options.
enum class NavigationMethod {
  kVmnav,  ///< vmnav's method: the paper's law and geometry with every addition (the default)
  kPaper,  ///< the paper's method as written (NavigatorOptions::paper())
};

/// Parses "vmnav" / "paper" (throws InputError naming `option`).
NavigationMethod parseNavigationMethod(const std::string& text, const std::string& option = "--method");
/// "vmnav" / "paper".
std::string toString(NavigationMethod method);

/// The additions of vmnav's method to the paper's (docs/design.md, departures
/// from the paper), each of which can be switched on or off alone.
enum class Addition {
  kTaughtArc,           ///< `taught_arc`: the taught arc in turns instead of the line Γ
  kLongitudinalSwitch,  ///< `longitudinal_switch`: a key image is reached at s > -d, not when the whole state is small
  kFloor,               ///< `floor`: the floor plane for metric scale, floor registration and guided matching on the goal
  kPlanes,              ///< `planes`: several planes fitted in turn, looking for the key image's taught plane
  kGates,               ///< `gates`: jump and prediction gates with families of rejected estimates
  kDeadReckoning,       ///< `dead_reckoning`: steering on the odometric prediction between estimates
  kProgressCheck,       ///< `progress_check`: the odometric check of key image switches
  kGoalChecks,          ///< `goal_checks`: goal tolerances, image and floor checks, retreat and retries
  kInPlaceTurn,         ///< `in_place_turn`: the turn onto the goal heading
  kGoalProfile,         ///< `goal_profile`: the deceleration profile and the tighter L on the goal
  kBlocked,             ///< `blocked`: the blocked-robot detector
  kRouteStart,          ///< `route_start`: the route from the near-equal candidate with the cheapest route
  kSkipTarget,          ///< `skip_target`: the next key image when the target gives no estimate
  kRegainView,          ///< `regain_view`: lost on or near the goal, back off and scan to see it again
  kStartHeading,        ///< `start_heading`: the localizer's heading: turn onto the start key image, gate the first estimates
  kEpipolar,            ///< `epipolar`: with a catadioptric camera, an unknown plane's estimate refined by the epipolar constraint, its range from odometry
  kEpipolarAlone,       ///< `epipolar_alone`: with a catadioptric camera, a frame that fits no plane estimated from the epipolar constraint alone, its range from odometry
};

/// Every Addition, in the order above.
const std::vector<Addition>& allAdditions();
/// The name of an addition (e.g. "taught_arc").
std::string toString(Addition addition);
/// Parses an addition's name (throws InputError naming `option` and listing the names).
Addition parseAddition(const std::string& text, const std::string& option = "--without");

struct NavigatorOptions;
/// Switches `addition` on (its fields take vmnav()'s values) or off (the
/// paper()'s values) in `options`, leaving every other field alone.
void setAddition(NavigatorOptions& options, Addition addition, bool on);

/// Options of Navigator. The defaults are vmnav's method (vmnav()), for the
/// shipped cameras at 0.2 m/s and 30 Hz.
struct NavigatorOptions {
  /// vmnav's method.
  NavigatorOptions();
  /// vmnav's method: the paper's law (4) and geometry, with every addition of
  /// docs/design.md (departures from the paper) on.
  static NavigatorOptions vmnav();
  /// The method of the paper, as written (docs/design.md, departures): law (4)
  /// on the straight line Γ through each key pose; a key image is reached when
  /// the whole state is small; a rough stop with V = 0 on the goal key image.
  /// No floor logic, no gates, no dead reckoning, no progress check, no goal
  /// checks or retries, no in-place turn, no blocked detector, the route from
  /// the localizer's answer, no regaining a view of the goal, the localizer's
  /// heading not used.
  static NavigatorOptions paper();
  /// The preset of `method`.
  static NavigatorOptions preset(NavigationMethod method);

  /// The method's name for reports: the preset's ("vmnav", "paper") followed by
  /// the additions setAddition() switched ("vmnav-gates", "paper+floor").
  std::string method = "vmnav";
  std::uint64_t seed = 1;  ///< seeds the tracker's and the estimator's random parts
  TrackerKind tracker = TrackerKind::kFeatures;  ///< how correspondences are found
  /// The feature tracker (its seed is `seed`; it returns every tracked pair when
  /// the estimator prefers the floor plane, which it fits itself).
  FeatureCorrespondenceOptions features;
  PatternCorrespondenceOptions pattern;  ///< the condensation pattern tracker (seeds from `seed`)
  KeyStateEstimatorOptions estimator;    ///< the state from one set of correspondences (seed from `seed`)
  ControllerKind controller = ControllerKind::kChainedForm;  ///< steering law
  /// Law (4) and its speed profile; its convergence distance L = 0.3 m (key
  /// images are 0.3-1 m apart).
  ChainedFormControllerOptions control;
  BearingControllerOptions bearing;  ///< the baseline's gain
  LocalizerOptions localizer;     ///< closest key image search
  /// Where the route starts: the localizer's answer or a near-equally supported
  /// candidate with a cheaper route (departure `route_start`).
  RouteStartOptions route_start;
  /// The localizer's heading of the route's start key image, when it measures
  /// one (an omnidirectional camera): turn in place onto it first when large, and
  /// gate the first estimates with it (departure `start_heading`).
  StartHeadingOptions start_heading;
  /// Switching and the progress check; with ControllerKind::kChainedForm,
  /// route.follow_taught_curvature selects TaughtArcLaw (in turns, the arc
  /// through the previous and the target key image, departure `taught_arc`)
  /// over ChainedFormLaw (the straight line through the target key pose, the paper).
  RouteFollowerOptions route;
  EstimateGateOptions gates;      ///< the gates on estimates (departure `gates`)
  DeadReckoningOptions dead_reckoning;  ///< (departure `dead_reckoning`)
  GoalAcceptanceOptions goal;     ///< goal tolerances, checks and retries (departure `goal_checks`)
  InPlaceTurnOptions align;       ///< the in-place turn on the goal (departure `in_place_turn`)
  BlockedDetectorOptions blocked; ///< (departure `blocked`)
  /// Lost on or near the goal: back off, scan, come back (departure `regain_view`).
  RegainViewOptions regain;
  int min_correspondences = 20;   ///< fewer pairs from the tracker: no estimate this frame
  /// On the goal key image (final approach, retreats), estimate the state from
  /// the floor correspondences first (KeyStateEstimatorOptions::floor_motion;
  /// the estimator's own flag is set per target) and search the goal's floor
  /// features where the floor's homography for the predicted state puts them
  /// (guided matching). Needs estimator.prefer_floor_plane (departure `floor`).
  bool floor_motion_on_goal = true;
  /// Largest L of law (4) on the last key image of the route (m; 0: the same L
  /// as along the route): L = min(this, control.convergence_distance). Critically
  /// damped, an offset decays as (1 + d/L) exp(-d/L) over the distance d: to
  /// 0.74 over 0.3 m with L = 0.3 m, to 0.41 with L = 0.15 m (departure `goal_profile`).
  double final_convergence_distance = 0.15;
  /// When the target gives no estimate for hold_time and no prediction can
  /// steer, try the next key image of the route (departure `skip_target`).
  bool skip_unusable_target = true;
  /// With a catadioptric camera, an estimate on an unknown plane (neither the
  /// floor nor the taught plane) takes its heading and direction of travel from
  /// the planar epipolar constraint on every pair and its range from the
  /// odometric prediction (KeyStateEstimatorOptions::refine_epipolar and
  /// epipolar_range_from_prior; docs/design.md §2.10.16, departure `epipolar`).
  /// A perspective camera keeps `estimator.refine_epipolar` as given.
  bool wide_camera_epipolar = true;
  /// With a catadioptric camera and `wide_camera_epipolar`, a frame whose pairs
  /// fit no plane is estimated from the planar epipolar constraint alone, its
  /// range from the odometric prediction
  /// (KeyStateEstimatorOptions::epipolar_without_plane; docs/design.md
  /// §2.10.17, departure `epipolar_alone`). Such an estimate steers but does
  /// not restart the prediction. Off by default (`--with epipolar_alone`): its
  /// range is the prediction's, and on the default world's catadioptric trial
  /// 13 of seed 2 a range 0.4 m short took the robot past its goal (README,
  /// "Realistic interiors").
  bool wide_camera_epipolar_alone = false;
  double hold_time = 0.4;          ///< keep the last command this long without an estimate (s)
  double lost_timeout = 1.0;       ///< no estimate this long: stop and relocalize (s)
  double relocalize_timeout = 8.0; ///< relocalization attempts this long before giving up (s)
  int max_relocalizations = 20;    ///< give up after this many stop/relocalize cycles
  double mission_timeout = 600.0;  ///< stop with "timeout" after this mission time (s)
  /// The key images' camera in the key robot frame when another camera took
  /// them (mixed cameras, docs/design.md §2.11: the memory seen through the
  /// robot's camera, memory/virtual_memory.h, whose rig it is); it must have the
  /// robot camera's orientation. Empty: the robot's own rMc (one camera).
  std::optional<vpHomogeneousMatrix> key_rMc;

  /// The estimator's options as the navigator runs it (seed from `seed`).
  KeyStateEstimatorOptions estimatorOptions() const;
  /// estimatorOptions() for a robot with `camera`: `wide_camera_epipolar` turns
  /// the epipolar refinement on for a catadioptric camera, and with it
  /// `wide_camera_epipolar_alone` the estimate without a plane.
  KeyStateEstimatorOptions estimatorOptions(const CentralCamera& camera) const;
  /// Throws InputError naming every bad field (and those of the nested options).
  void validate() const;
};

}  // namespace vmnav
