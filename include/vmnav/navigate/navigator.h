#pragma once
/// @file
/// The navigation pipeline (docs/design.md §2.5): localize, plan the visual
/// route, follow it key image by key image with homography-based state
/// estimation and a steering law, stop on the goal; on tracking loss stop,
/// relocalize, replan. The Navigator is a state machine over NavigationPhase;
/// each of its checks is a unit of its own (dead_reckoning.h, estimate_gate.h,
/// route_follower.h, goal_acceptance.h, blocked_detector.h) and each law a
/// SteeringLaw (control/steering_law.h).

#include <memory>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/core/velocity_command.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/memory/visual_route.h"
#include "vmnav/navigate/navigator_options.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// State of the navigation state machine.
enum class NavigationPhase {
  kLocalizing,    ///< waiting for the first localization and route
  kFollowing,     ///< following the route (and approaching the goal key image)
  kAligning,      ///< stopped on the goal key image, turning in place onto its heading
  kRetreating,    ///< backing up from the goal key image for a new approach
  kRegaining,     ///< lost on the goal key image where a relocalization put it: backing off, scanning
  kTurning,       ///< (re)localized facing away from the start key image: turning in place onto its heading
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
/// "localizing", "following", "aligning", "retreating", "regaining", "turning",
/// "relocalizing", "goal_reached", "failed".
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
  /// The plane of this frame's estimate, accepted or rejected: "floor" (metric
  /// from rMc), "key" (the key image's taught plane, metric from dk), "other"
  /// (another plane, scaled with dk: its distance is not known), "epipolar"
  /// (another plane, its heading and direction of travel refined by the
  /// epipolar constraint, its range from odometry), "epipolar_alone" (no plane:
  /// the epipolar constraint alone, its range from odometry); empty when no
  /// estimate was computed.
  std::string plane;
  PlanarState state;                   ///< estimated (s, y, theta) wrt the target
  VelocityCommand command;             ///< what to send (finite, within limits)
  bool switched = false;               ///< the target advanced this frame
  bool route_planned = false;          ///< a route was (re)planned this frame (Navigator::route())
  bool dropped_frame = false;          ///< the frame had no image
  double frame_ms = 0.0;               ///< perception + estimation + control time (ms)
  std::string event;                   ///< e.g. "localized at 3", "lost", "replanned"
  /// Which check decided each of this frame's decisions on an estimate or on
  /// the goal, in order, "; "-separated (docs/design.md §2.10.3, §2.10.6: measure
  /// or defer; §2.10.18): "gate", "gate_override", "gate_deferred", "estimate",
  /// "image_check", "floor_check", "floor_check_deferred", "repeat_check",
  /// "unmeasured", "regain_view", "relocalization_limit",
  /// "relocalization_limit_deferred"; empty when none.
  std::string decided_by;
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
  /// As above, with the correspondence source given instead of the one
  /// `options.tracker` selects (a tracker of one's own, a test's synthetic one).
  /// Throws InputError when `source` is null.
  Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options,
            std::unique_ptr<CorrespondenceSource> source);
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// The goal key image id (throws InputError when it is not in the memory).
  void setGoal(int goal_key_id);
  /// Processes one frame and returns the command to send now. Precondition:
  /// setGoal() was called (std::logic_error otherwise).
  NavigationStepReport step(const Frame& frame, const Odometry& odometry);
  /// The mission is over (goal reached or failed); the last command was a stop.
  bool finished() const;
  /// The phase of the state machine after the last step().
  NavigationPhase phase() const;
  /// Why it ended (kNone while running).
  StopReason stopReason() const;
  /// The current visual route (empty before localization).
  const Route& route() const;
  /// Number of stop → relocalize → replan cycles so far.
  int relocalizations() const;
  /// The options in use.
  const NavigatorOptions& options() const;

 private:
  struct Impl;
  /// Both public constructors: `own_source` builds the one `options.tracker` selects.
  Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options,
            std::unique_ptr<CorrespondenceSource> source, bool own_source);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
