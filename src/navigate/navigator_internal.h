#pragma once
// The Navigator's state, in one place (private to src/navigate/): its parts and
// the few fields of the mission itself. navigator_start.cpp (re)localizes and
// starts a route, navigator.cpp runs the route phases,
// navigator_goal.cpp the phases on the goal key image.

#include <memory>
#include <string>
#include <vector>

#include "vmnav/control/in_place_turn.h"
#include "vmnav/control/steering_law.h"
#include "vmnav/control/taught_arc_law.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/navigate/blocked_detector.h"
#include "vmnav/navigate/carried_prediction.h"
#include "vmnav/navigate/dead_reckoning.h"
#include "vmnav/navigate/estimate_gate.h"
#include "vmnav/navigate/goal_acceptance.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/navigate/regain_view.h"
#include "vmnav/navigate/route_follower.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// Appends `what` to the report's event, "; "-separated.
inline void appendEvent(NavigationStepReport& report, const std::string& what) {
  report.event += (report.event.empty() ? "" : "; ") + what;
}

/// Appends the check that decided, `who`, to the report's decided_by, "; "-separated.
inline void appendDecision(NavigationStepReport& report, const std::string& who) {
  report.decided_by += (report.decided_by.empty() ? "" : "; ") + who;
}

struct Navigator::Impl {
  /// `source`: the correspondence source; null: the one `options.tracker` selects.
  Impl(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options,
       std::unique_ptr<CorrespondenceSource> source);

  // --- phases (navigator.cpp) ---
  /// Localizing or relocalizing: true when a route was planned this frame (the
  /// frame then goes on to the following phase).
  bool localizeStep(const Frame& frame, const Odometry& odometry, NavigationStepReport& report);
  /// Following, aligning or retreating.
  void followStep(const Frame& frame, const Odometry& odometry, double dt, NavigationStepReport& report);
  /// Advances the target while it is reached; returns whether this frame has an estimate.
  bool advanceTargets(bool ok, const Frame& frame, const Odometry& odometry, NavigationStepReport& report);
  /// The target gives no estimate: tries the next key image of the route.
  bool skipTarget(bool ok, const Frame& frame, const Odometry& odometry, NavigationStepReport& report);
  /// Steering on the odometric prediction.
  void deadReckonStep(double dt, NavigationStepReport& report);
  /// Steering on this frame's estimate.
  void estimateStep(const Odometry& odometry, double dt, NavigationStepReport& report);
  /// No estimate and no prediction to steer on: hold, stop, regain a view of
  /// the goal, or relocalize; `image` is this frame's.
  void noEstimateStep(const cv::Mat& image, NavigationStepReport& report);
  /// Lost: stop and relocalize, or, with the relocalization budget spent, defer
  /// to the last estimate on the goal or stop with kLost.
  void relocalizeOrGiveUp(const cv::Mat& image, NavigationStepReport& report);
  /// The relocalization limit is reached (`limit` says which): when the last
  /// estimate on the goal, carried by odometry, is within the goal tolerances
  /// the limit cannot tell the robot is lost and defers to that estimate (the
  /// goal decision is taken on it); true when it did.
  bool deferToGoalEstimate(const cv::Mat& image, const std::string& limit, NavigationStepReport& report);
  /// Localizes `image` and plans the route from the start it chooses; the
  /// localizer's heading of the start key image, if measured, is kept with
  /// `odometry` (start_heading.h).
  bool localizeAndPlan(const cv::Mat& image, const Odometry& odometry, NavigationStepReport& report);
  /// After a relocalization: the prediction kept when the robot stopped, moved
  /// into the new target's frame when the target lies on its path, near it, and
  /// within the dead-reckoning distance (docs/design.md §2.10.4).
  void carryPrediction(const Odometry& odometry, NavigationStepReport& report);
  /// One frame of the turn onto the start key image's heading (departure
  /// `start_heading`): in place, on the localizer's heading carried by odometry.
  void turnStep(const Frame& frame, const Odometry& odometry, double dt, NavigationStepReport& report);
  void setTarget(int position);
  /// Tracks the target in `image` and estimates the state; true when accepted.
  bool measure(const cv::Mat& image, const Odometry& odometry, NavigationStepReport& report);
  /// The prediction follows this frame: restarted by the estimate, else moved by odometry.
  void updatePrediction(bool ok, const Odometry& odometry, double time, const PlanarState& state);
  /// The route law (forward) or the retreat law on `state`.
  ControlOutput approachCommand(const PlanarState& state, double dt);
  /// Guided matching of the goal key image's floor features for the next frame.
  void guideOnFloor();
  void stopWith(StopReason reason, NavigationStepReport& report, const std::string& event);
  /// Common end of a frame: phase, guidance, finite command, blocked check.
  void finishFrame(NavigationStepReport& report, double dt);

  // --- the goal key image (navigator_goal.cpp) ---
  /// Starts regaining a view of the goal (departure `regain_view`) when a
  /// relocalization put the robot on the goal key image and the estimate since,
  /// if any, carried by odometry, is near it; true when started.
  bool startRegain(NavigationStepReport& report);
  /// One frame of the regaining phase.
  void regainStep(const Frame& frame, const Odometry& odometry, double dt, NavigationStepReport& report);
  /// The last estimate on the goal key image carried by odometry to now
  /// (meaningful when has_goal_estimate).
  PlanarState carriedGoalEstimate() const;
  /// Stopped on the goal at `time` (s), with this frame's estimate in `report.state`.
  void onGoalStop(double time, NavigationStepReport& report);
  /// One frame of the in-place turn.
  void alignStep(bool measured, double time, NavigationStepReport& report);
  /// GoalAcceptance::check() on `state`, applying a floor registration to the
  /// prediction and the gates; `state` becomes the registered one when there is
  /// one; the deciding check goes to the report's decided_by.
  bool goalAccepted(PlanarState& state, NavigationStepReport& report);
  /// `what`, with why the goal checks that could not measure deferred.
  std::string reachedEvent(const std::string& what) const;
  /// Starts a retreat (retries left) or stops with kGoalMissed.
  void retryOrMiss(const PlanarState& state, NavigationStepReport& report);

  bool finalTarget() const { return follower.finalTarget(); }
  bool visualProgress() const { return law->progress() == ProgressSource::kVisual; }
  bool finished() const { return phase == NavigationPhase::kGoalReached || phase == NavigationPhase::kFailed; }

  // --- parts ---
  const VisualMemory& memory;
  CameraRig rig;
  CameraRig key_rig;  // the key images' camera: rig, at options.key_rMc when given
  NavigatorOptions options;
  std::unique_ptr<CorrespondenceSource> source;
  std::unique_ptr<Localizer> localizer;
  KeyStateEstimator estimator;
  RouteFollower follower;
  EstimateGate gate;
  DeadReckoning reckoning;
  CarriedPrediction carried;         // the prediction when the robot stopped to relocalize
  GoalAcceptance goal_check;
  BlockedDetector blocked;
  std::unique_ptr<SteeringLaw> law;  // along the route and on the approach of the goal
  RetreatLaw retreat;                // backing up from the goal
  InPlaceTurn turn;                  // on the goal
  StartHeading start_heading;        // the localizer's heading of the start key image
  InPlaceTurn start_turn;            // onto the start key image's heading
  RegainView regain;                 // lost on or near the goal

  // --- the mission ---
  int goal = -1;
  NavigationPhase phase = NavigationPhase::kLocalizing;
  StopReason stop_reason = StopReason::kNone;
  int relocalizations = 0;
  double start_time = -1.0;          // (s) first frame
  double last_time = 0.0;            // (s) previous frame
  double last_estimate_time = -1.0;  // (s) last frame steered on an estimate (or a prediction)
  double lost_since = -1.0;          // (s) start of the current (re)localization
  double align_start = 0.0;          // (s) start of the in-place turn
  double repeat_wait_start = -1.0;   // (s) since when the goal decision waits for estimates; -1: not waiting
  double turn_start = 0.0;           // (s) start of the turn onto the start key image's heading
  VelocityCommand last_command;
  double target_convergence = 0.0;   // L of the route law on the target (m)
  std::vector<bool> floor_mask;      // the target's key features on the floor, for guided matching
  bool guide_floor = false;
  double median_bearing = 0.0;       // (rad) of this frame's estimate
  bool bearing_ok = false;
  bool restarts_prediction = true;   // this frame's estimate restarts the prediction (not one without a plane)
  Odometry odometry_now;             // this frame's odometry
  // The last estimate on the goal key image (or its floor registration), with
  // the odometry of its frame; forgotten when a target other than the goal is set.
  bool has_goal_estimate = false;
  PlanarState goal_estimate;
  Odometry goal_estimate_odometry;
  // The last (re)localization put the robot on the goal key image (a route of
  // the goal alone), and whether an estimate on the goal came since.
  bool localized_on_goal = false;
  bool goal_estimate_fresh = false;
  bool regained = false;       // a view of the goal was regained: approach it along its axis
  bool deferred_goal = false;  // the relocalization limit deferred: the goal decided on goal_estimate
  // Mixed cameras: why the target's view is too little shared with the robot's
  // camera to steer on ("" when it is not), and whether log.csv has been told.
  std::string unshared_view;
  bool report_unshared = false;
};

}  // namespace vmnav
