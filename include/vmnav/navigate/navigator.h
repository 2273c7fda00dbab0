#pragma once
/// @file
/// The navigation pipeline (DESIGN §2.5): localize, plan the visual route, follow
/// it key image by key image with homography-based state estimation and the
/// chained-form law, stop on the goal; on tracking loss stop, relocalize, replan.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/control/chained_form_controller.h"
#include "vmnav/core/drive.h"
#include "vmnav/core/image_source.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/navigate/route_start.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/patch_search.h"
#include "vmnav/tracking/tracker_kind.h"

namespace vmnav {

/// Which steering law is used.
enum class ControllerKind {
  kChainedForm,  ///< law (4) on (y, theta) from the homography (the method)
  kBearing,      ///< baseline: omega from the median bearing offset, odometry for progress
};

/// Parses "chained" / "bearing" (throws InputError naming `option`).
ControllerKind parseControllerKind(const std::string& text, const std::string& option = "--controller");
/// "chained" / "bearing".
std::string toString(ControllerKind kind);

/// Options of the bearing-only baseline.
struct BearingControllerOptions {
  double gain = 1.0;  ///< omega per radian of median bearing offset (1/s)
};

/// Options of Navigator. Defaults work for the shipped cameras at 0.2 m/s and 30 Hz.
struct NavigatorOptions {
  /// Defaults; the control law converges over L = 0.3 m (key images are 0.3-1 m apart).
  NavigatorOptions() { control.convergence_distance = 0.3; }
  TrackerKind tracker = TrackerKind::kFeatures;               ///< how correspondences are found
  ControllerKind controller = ControllerKind::kChainedForm;   ///< steering law
  ChainedFormControllerOptions control;        ///< the law and speed profile
  BearingControllerOptions bearing;            ///< baseline gains
  RayHomographyOptions homography;             ///< robust estimation
  LocalizerOptions localizer;                  ///< closest key image search
  /// Where the route starts: the localizer's answer or a near-equally supported
  /// candidate with a cheaper route (route_start.h).
  RouteStartOptions route_start;
  int min_correspondences = 20;   ///< fewer homography inliers: no safe estimate this frame
  double max_state_jump = 0.15;   ///< larger frame-to-frame change of s or y: estimate rejected (m)
  double max_heading_jump = 0.15; ///< larger frame-to-frame change of theta: estimate rejected (rad)
  /// On the goal key image the jump gate on s and y is tighter, as the estimates
  /// grow precise near it: min(max_state_jump, goal_jump_base + goal_jump_slope
  /// |s|), with s the predicted one (m, and m per m). A single estimate off by
  /// 2 cm would otherwise stop the robot 2 cm short of the goal.
  double goal_jump_base = 0.01;
  double goal_jump_slope = 0.1;  ///< see goal_jump_base (m/m)
  /// A rejected estimate (jump, or prediction gap below) is accepted once this
  /// many estimates rejected since the last accepted one share its offset from
  /// the state predicted by odometry (within the jump gate): a consistent
  /// family of estimates is a genuine change of the state (e.g. after a stop) or
  /// a drifted prediction, even with wrong estimates in between; estimates that
  /// disagree with each other never override the gates (count, >= 1; 1: no gate).
  /// The 8 most recent families are kept.
  int gate_override_frames = 5;
  /// ... but only a family whose offset from the reference state is at most this
  /// in s and in y (m, > 0). A larger one is more than a drifted prediction or a
  /// wrong first estimate explains (see max_prediction_gap, max_dead_reckoning):
  /// estimates that agree with each other that far off come from a rigid wrong
  /// match, such as features of an occluder matched to a key image (perspective
  /// trial 24 of seed 1: families 2.5 m and 2.0 m off overrode the gates).
  double max_override_offset = 1.0;
  /// On a new target, the first estimates are rejected (see gate_override_frames)
  /// when s or y differ from the odometric prediction by more than this (m) ...
  double max_prediction_gap = 0.3;
  /// A key image linked to the previous one by the taught odometry counts as
  /// reached only after the wheels covered this fraction of the taught distance
  /// between them since the previous switch (the switch to it happened about as
  /// far before the previous key image as this one's switch happens before it,
  /// so the whole distance is expected); 0: no check.
  double min_progress_fraction = 0.5;
  double max_prediction_heading_gap = 0.3;  ///< ... or theta by more than this (rad)
  /// An intermediate key image is reached when s > -this (m); at most half the
  /// taught distance from the previous key image, so that close key images (in
  /// turns) are each followed.
  double switch_distance = 0.25;
  /// In turns, regulate onto the arc through the previous and the target key
  /// image (curvature from the taught odometry between them, tangent to the
  /// target's axis at its pose) with the path-following feedforward, instead of
  /// onto the straight line through the target key pose: the robot then follows
  /// the taught turn instead of cutting it and arrives aligned. Used when the
  /// target follows the previous route step on the same path and turned by at
  /// least `min_turn` since it.
  bool follow_taught_curvature = true;
  double min_turn = 0.05;  ///< (rad)
  /// Once stopped on the goal key image, turn in place until |theta| is below
  /// this (rad, about 0.3 deg); 0: no in-place turn (e.g. a car-like robot).
  double final_heading_tolerance = 0.005;
  double align_gain = 1.5;        ///< in-place turn: omega = -align_gain * theta (1/s)
  double align_min_omega = 0.02;  ///< slowest in-place turn rate (rad/s), to overcome friction
  double align_timeout = 15.0;    ///< give up the in-place turn after this long (s)
  /// The goal counts as reached only when a visual estimate, once stopped and
  /// aligned on it, has |y| within this (m) ...
  double goal_lateral_tolerance = 0.02;
  /// ... and |s| within this (m). Where the image matches the goal key image
  /// (s = y = theta = 0) the homography is the identity whatever the calibration
  /// error, so these tolerances hold the robot to the taught pose itself.
  double goal_longitudinal_tolerance = 0.02;
  /// ... and, once aligned, the view agrees with the goal key image: the median
  /// image displacement (px) of the correspondences off the floor (key rays above
  /// `floor_min_depression`) is below this. Independent of the estimate and of
  /// the calibration (a check against a state confirmed by floor points guided
  /// from a wrong prediction); skipped with fewer than 8 such pairs; 0: off.
  double goal_max_image_shift = 10.0;
  /// ... and, once aligned, the goal key image's floor patches (key features
  /// whose rays point below `floor_min_depression`), searched in the view around
  /// their own positions by normalized correlation (`goal_patches`: no
  /// prediction, no guided matching), are found on the floor within this median
  /// distance (m) of where the key image sees them. A state locked on a wrong
  /// prediction (floor points guided one tile away, a wrong plane) cannot pass
  /// it; where the view is the key image's own, the distance is 0 whatever the
  /// calibration error. Skipped with fewer than `goal_min_floor_patches` such
  /// features; fails when fewer than half of them are found; 0: off.
  double goal_max_floor_shift = 0.025;
  int goal_min_floor_patches = 12;  ///< (count, >= 1)
  PatchSearchOptions goal_patches;  ///< the search of the goal check
  /// Outside the goal tolerances, back up `retreat_distance` along the straight
  /// line through the goal pose (its optical axis, so that the goal key image
  /// stays in view; law (4) backwards, which also reduces y and theta) and
  /// approach the goal again along it, at most this many times; then stop with
  /// StopReason::kGoalMissed.
  int goal_retries = 2;
  /// Largest L of law (4) on the last key image of the route (m; 0: no limit, the
  /// same L as along the route): L = min(this, control.convergence_distance).
  /// Tighter than along the route, so that the lateral offset left by the
  /// previous key image is gone before the stop: critically damped, an offset
  /// decays as (1 + d/L) exp(-d/L) over the distance d, 0.6 over 0.3 m with
  /// L = 0.3 m, 0.2 with L = 0.15 m (a goal often ends a turn, where that offset
  /// is largest).
  double final_convergence_distance = 0.15;
  double retreat_distance = 0.5;  ///< (m)
  /// L of law (4) while backing up (m): tighter than control.convergence_distance,
  /// so that one retreat removes most of the lateral offset.
  double retreat_convergence_distance = 0.15;
  double hold_time = 0.4;         ///< keep the last command this long without an estimate (s)
  /// Without a visual estimate, keep steering on the state predicted from the
  /// last estimate and wheel odometry for at most this distance (m); 0: never.
  double max_dead_reckoning = 0.8;
  double lost_timeout = 1.0;      ///< no estimate this long: stop and relocalize (s)
  double relocalize_timeout = 8.0;///< relocalization attempts this long before giving up (s)
  int max_relocalizations = 20;   ///< give up after this many stop/relocalize cycles
  double mission_timeout = 600.0; ///< stop with "timeout" after this mission time (s)
  /// Blocked robot: when the commands asked for a net travel (the sum of V dt) of
  /// at least `blocked_min_commanded` metres over the last `blocked_time`
  /// seconds, but every visual estimate on the target over that time lies within
  /// `blocked_max_seen_fraction` of that distance of the current one, stop with
  /// StopReason::kBlocked (pushing against an obstacle, wheels slipping in
  /// place). Vision, not the wheels, says whether the robot moves. 0: no check (s).
  double blocked_time = 5.0;
  double blocked_min_commanded = 0.3;     ///< (m), see `blocked_time`
  double blocked_max_seen_fraction = 0.2; ///< in [0, 1), see `blocked_time`
  double nominal_dk = 2.0;        ///< plane distance when a key image has no estimate (m)
  /// Fit the homography to the floor first: correspondences whose key ray points
  /// below the horizon by more than `floor_min_depression` are tried alone; when
  /// they give a plane whose normal is within `floor_max_tilt` of the robot's
  /// vertical, its distance is the camera height known from rMc (exact metric
  /// scale, the same plane in every frame). Otherwise all correspondences are used
  /// with the key image's taught dk.
  bool prefer_floor_plane = true;
  double floor_min_depression = 0.09;  ///< (rad), about 5 deg
  double floor_max_tilt = 0.17;        ///< (rad), about 10 deg
  /// On the goal key image (final approach, retreats), estimate the state from
  /// the floor correspondences first (KeyStateEstimatorOptions::floor_motion):
  /// floor points lie at every depth, so a lateral offset is not mistaken for a
  /// rotation as with one distant plane, which is what the goal tolerances need.
  /// Along the route the key image's plane is kept. The goal key image's floor
  /// features are also searched where the floor's homography for the predicted
  /// state puts them (guided matching, CorrespondenceSource::guide()).
  bool floor_motion_on_goal = true;
  /// The options of the KeyStateEstimator the navigator runs (seed, inlier count,
  /// floor plane and nominal dk taken from these).
  KeyStateEstimatorOptions estimatorOptions() const;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// State of the navigation state machine.
enum class NavigationPhase {
  kLocalizing,    ///< waiting for the first localization and route
  kFollowing,     ///< following the route
  kRelocalizing,  ///< stopped after a loss, looking for the closest key image again
  kGoalReached,   ///< done, on the goal key image
  kFailed,        ///< stopped for good; see StopReason
};

/// Why a mission ended.
enum class StopReason {
  kNone,             ///< still running
  kGoalReached,      ///< success
  kLost,             ///< tracking lost and relocalization failed
  kTimeout,          ///< mission timeout
  kUnreachableGoal,  ///< no route from the localized key image to the goal
  kNotLocalized,     ///< the first image matches no key image
  kEndOfStream,      ///< the image source ended before the goal
  kGoalMissed,       ///< stopped on the goal key image, outside the goal tolerances after every retry
  kBlocked,          ///< commanded to move, the view did not change (NavigatorOptions::blocked_time)
};

/// "goal_reached", "lost", "timeout", "unreachable_goal", "not_localized", "end_of_stream", "goal_missed",
/// "blocked", "none".
std::string toString(StopReason reason);
/// "localizing", "following", "relocalizing", "goal_reached", "failed".
std::string toString(NavigationPhase phase);

/// Everything the navigator computed for one frame (for logs, plots and video).
struct NavigationStepReport {
  int frame_index = 0;                 ///< Frame::index of the frame
  double timestamp = 0.0;              ///< (s)
  NavigationPhase phase = NavigationPhase::kLocalizing;  ///< state after this frame
  int target_key = -1;                 ///< key image id targeted this frame (-1: none)
  int route_position = -1;             ///< index of the target in the route
  int correspondences = 0;             ///< pairs from the source
  int inliers = 0;                     ///< homography inliers
  bool estimate_ok = false;            ///< the state below was measured this frame
  bool floor_plane = false;            ///< the homography was the floor's (metric scale from rMc)
  PlanarState state;                   ///< estimated (s, y, theta) wrt the target
  VelocityCommand command;             ///< what to send (finite, within limits)
  bool switched = false;               ///< the target advanced this frame
  bool route_planned = false;          ///< a route was (re)planned this frame (Navigator::route())
  bool dropped_frame = false;          ///< the frame had no image
  double frame_ms = 0.0;               ///< perception + estimation + control time (ms)
  std::string event;                   ///< e.g. "localized at 3", "lost", "replanned"
  std::vector<cv::Point2f> cur_points; ///< inlier points in the current image (for video)
  std::vector<cv::Point2f> key_points; ///< their matches in the key image
};

/// The navigation pipeline, independent of where images and odometry come from.
/// Usage: construct, setGoal(), then for each frame call step() and send its
/// command until finished().
class Navigator {
 public:
  /// `rig` is the camera as calibrated for navigation (may differ from the one
  /// stored in the memory; both key and current points are lifted with it).
  Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options = {});
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// The goal key image id (throws InputError when it is not in the memory).
  void setGoal(int goal_key_id);
  /// Processes one frame and returns the command to send now.
  NavigationStepReport step(const Frame& frame, const Odometry& odometry);
  /// The mission is over (goal reached or failed); the last command was a stop.
  bool finished() const;
  /// Why it ended (kNone while running).
  StopReason stopReason() const { return stop_reason_; }
  /// The current visual route (empty before localization).
  const Route& route() const { return route_; }
  /// Number of stop → relocalize → replan cycles so far.
  int relocalizations() const { return relocalizations_; }
  /// The options in use.
  const NavigatorOptions& options() const { return options_; }

 private:
  struct Impl;
  void stopWith(StopReason reason, NavigationStepReport& report, const std::string& event);
  /// The switch distance for the current target: NavigatorOptions::switch_distance,
  /// at most half the taught distance from the previous key image (m).
  double switchDistance() const;
  /// The route step at `route_position` follows the previous one on the same
  /// visual path, so the taught odometry links them.
  bool linkedToPrevious(int route_position) const;
  /// One frame of the in-place turn on the goal key image (final_heading_tolerance).
  void alignStep(bool measured, double timestamp, NavigationStepReport& report);
  /// Stopped on the goal with the visual estimate `state`: within the goal
  /// tolerances, turn in place (or finish); else back up for a new approach, or
  /// stop with kGoalMissed when the retries are spent.
  void onGoalStop(const PlanarState& state, double timestamp, NavigationStepReport& report);
  /// |s| and |y| of `state` are within the goal tolerances and, with
  /// `check_image`, the view agrees with the goal key image (goal_max_image_shift,
  /// goal_max_floor_shift).
  bool withinGoalTolerance(const PlanarState& state, bool check_image);
  /// The goal check on the floor patches (goal_max_floor_shift) of the last
  /// measured view; fills the Impl's floor_view_shift for the messages. Called by
  /// withinGoalTolerance() only, which resets those figures first.
  bool floorViewAgrees();
  /// Starts a retreat (goal_retries left) or stops with kGoalMissed; `why` for the event.
  void retryOrMiss(const PlanarState& state, NavigationStepReport& report);
  /// Accounts this frame's command and estimate; stops with kBlocked when the
  /// commands moved the robot and the view did not (NavigatorOptions::blocked_time).
  void checkBlocked(NavigationStepReport& report, double dt);
  bool localizeAndPlan(const cv::Mat& image, NavigationStepReport& report);
  /// Law (4) on `state` (relative to the taught arc into the target): forward,
  /// or backwards onto the retreat pose while retreating from the goal.
  ControlOutput approachCommand(const PlanarState& state, bool final_target, double dt);
  /// Guided matching of the goal key image's floor features for the next frame,
  /// with the floor's homography for the predicted state.
  void guideOnFloor();
  void setTarget(int route_position);
  /// The distance the wheels covered since the current target was set (m), when
  /// the target is linked to the previous one by the taught odometry and that is
  /// less than NavigatorOptions::min_progress_fraction of the taught distance
  /// between them: the target cannot be reached yet. Else a negative value.
  double tooEarlyTravel(const Odometry& odometry) const;
  bool measure(const cv::Mat& image, NavigationStepReport& report);
  VelocityCommand bearingCommand(const NavigationStepReport& report, const Odometry& odometry, bool final_target,
                                 bool& reached);

  const VisualMemory& memory_;
  CameraRig rig_;
  NavigatorOptions options_;
  std::unique_ptr<Impl> impl_;
  int goal_ = -1;
  Route route_;
  int route_pos_ = -1;
  NavigationPhase phase_ = NavigationPhase::kLocalizing;
  StopReason stop_reason_ = StopReason::kNone;
  double start_time_ = -1.0;
  double last_estimate_time_ = -1.0;
  double lost_since_ = -1.0;
  double last_time_ = 0.0;
  int relocalizations_ = 0;
  VelocityCommand last_command_;
  Odometry target_odometry_start_;
  double target_odometric_distance_ = 0.0;
};

/// Options of runMission().
struct MissionOptions {
  int max_frames = 1000000;  ///< hard bound on the loop
};

/// Per-frame callback of runMission() (logging, video, progress).
using MissionCallback = std::function<void(const Frame&, const NavigationStepReport&)>;

/// Runs the loop: next frame → step → send, until the navigator finishes or the
/// source ends. Always sends a final stop (V = 0, omega = 0).
StopReason runMission(ImageSource& source, Drive& drive, Navigator& navigator, const MissionCallback& callback,
                      const MissionOptions& options = {});

}  // namespace vmnav
