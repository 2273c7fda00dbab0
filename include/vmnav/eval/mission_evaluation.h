#pragma once
/// @file
/// Comparison of a navigation run with the ground truth: true state per frame,
/// lateral error to the taught path, final errors, and the mission summary.

#include <optional>
#include <string>
#include <vector>

#include "vmnav/eval/ground_truth.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/navigator.h"

namespace vmnav {

/// Figures of one mission, written as `summary.json`.
struct MissionSummary {
  bool success = false;                 ///< goal reached (navigator's verdict)
  std::string stop_reason;              ///< toString(StopReason)
  int goal_key = -1;                    ///< goal key image id
  std::vector<int> route_keyimages;     ///< key images targeted, in order, over every route followed
  int route_paths = 0;                  ///< number of visual paths the route crosses
  int relocalizations = 0;              ///< stop / relocalize / replan cycles
  int frames = 0;                       ///< frames processed
  double mission_time_s = 0.0;          ///< simulated / recorded time
  double wall_time_s = 0.0;             ///< processing time of the whole run
  double distance_m = 0.0;              ///< travelled (ground truth when known, else odometry)
  bool has_ground_truth = false;        ///< the errors below are known
  double final_position_error_m = 0.0;  ///< robot origin to the goal key image's true pose
  double final_heading_error_deg = 0.0;  ///< robot heading minus the goal key image's true heading (deg)
  double final_longitudinal_error_m = 0.0;  ///< along the goal heading (signed, + = past it)
  double final_lateral_error_m = 0.0;       ///< across it (signed, + = left)
  /// Distance to the taught path once the start transient is over: from the first
  /// frame closer than MissionEvaluator::kConvergedLateral to it (the start offset
  /// is the initial condition, not a tracking error); every frame when the robot
  /// never gets that close (m).
  double max_lateral_error_m = 0.0;
  double rms_lateral_error_m = 0.0;     ///< same frames
  double max_lateral_error_including_start_m = 0.0;  ///< every frame
  /// The largest lateral error held over at least MissionEvaluator::kHeldDistance
  /// (1 m) of travel: the maximum, over every stretch of the run at least that
  /// long (distance travelled), of the smallest lateral error within it; every
  /// frame counts, from the start (before the robot first comes within
  /// kConvergedLateral too). An offset held from the start is the start offset
  /// not taken out; a brief peak (a turn cut, one bad estimate) does not count.
  /// 0 when the run travels less than that (m).
  double max_held_lateral_offset_m = 0.0;
  double mean_frame_ms = 0.0;           ///< navigator step time
  double median_frame_ms = 0.0;         ///< navigator step time
  double max_frame_ms = 0.0;            ///< navigator step time
  double max_abs_v = 0.0;               ///< over all commands (m/s)
  double max_abs_omega = 0.0;           ///< (rad/s)
  bool commands_finite = true;          ///< no NaN or inf was ever sent
  std::string tracker;                  ///< tracker used (toString(TrackerKind))
  std::string controller;               ///< controller used (toString(ControllerKind))
  std::string camera;                   ///< camera name (the navigator's)
  /// The memory's camera name when it differs from the robot's (mixed cameras,
  /// docs/design.md §2.11); empty otherwise.
  std::string memory_camera;
  std::string robot_camera;   ///< the robot's camera name with mixed cameras; empty otherwise
  std::string mixed_cameras;  ///< how the two cameras were joined ("key views", "current views"); empty: one camera
  std::string method;                   ///< navigation method (e.g. "vmnav", "paper")
  /// Delay from a frame to the command computed from it acting on the robot (s):
  /// 0 in the sequential simulation, one camera period when pipelined.
  double command_latency_s = 0.0;
  /// As JSON text.
  std::string toJson() const;
};

/// What a mission's summary takes from its navigator, when the navigator runs
/// elsewhere (another process, over a middleware) and only reports it.
struct NavigatorOutcome {
  std::string stop_reason = "none";  ///< toString(StopReason); "goal_reached" is a success
  std::vector<int> route;            ///< key image ids of the last route planned
  int relocalizations = 0;           ///< stop / relocalize / replan cycles
  std::string tracker;               ///< toString(TrackerKind)
  std::string controller;            ///< toString(ControllerKind)
  std::string method;                ///< NavigatorOptions::method
  /// The outcome of `navigator`, as it is.
  static NavigatorOutcome of(const Navigator& navigator);
};

/// The lateral-error figures of a run (MissionSummary has their meanings).
struct LateralErrorFigures {
  bool known = false;                           ///< at least one frame had a lateral error
  double max_lateral_error_m = 0.0;             ///< after the start transient
  double rms_lateral_error_m = 0.0;             ///< same frames
  double max_lateral_error_including_start_m = 0.0;  ///< every frame
  double max_held_lateral_offset_m = 0.0;       ///< held over kHeldDistance of travel, every frame
};

/// Accumulates a run frame by frame.
class MissionEvaluator {
 public:
  /// The start transient ends when the robot first comes this close to the taught path (m).
  static constexpr double kConvergedLateral = 0.05;
  /// A lateral offset counts as held (max_held_lateral_offset_m) over this much travel (m).
  static constexpr double kHeldDistance = 1.0;
  /// `truth` may be null (no ground truth: only the navigator's own figures).
  MissionEvaluator(const VisualMemory& memory, const TeachGroundTruth* truth);
  /// The state of `wPr` relative to key image `key_id`'s true pose; nullopt without truth.
  std::optional<PlanarState> trueState(int key_id, const Pose2D& wPr) const;
  /// Distance of `wPr` to the taught path of the route (m); nullopt without truth.
  std::optional<double> lateralError(const Pose2D& wPr) const;
  /// Records one frame. `wPr` is the true robot pose when known.
  void add(const NavigationStepReport& report, const std::optional<Pose2D>& wPr, const Odometry& odometry);
  /// Sets the route whose taught segments count for the lateral error (call on replans).
  void setRoute(const Route& route);
  /// The lateral-error figures of the frames recorded so far (also in summarize()).
  LateralErrorFigures lateralFigures() const;
  /// The summary, after the run.
  MissionSummary summarize(const Navigator& navigator, int goal_key, double wall_time_s) const;
  /// The same from a navigator's reported outcome (its route's key ids must be
  /// in the memory).
  MissionSummary summarize(const NavigatorOutcome& navigator, int goal_key, double wall_time_s) const;

 private:
  const VisualMemory& memory_;
  const TeachGroundTruth* truth_;
  std::vector<std::vector<Eigen::Vector2d>> polylines_;
  std::vector<double> frame_ms_;
  std::vector<double> lateral_;  // true lateral error, every frame with ground truth (m)
  std::vector<double> lateral_distance_;  // true distance travelled at each of those frames (m)
  std::vector<int> targeted_;  // key images targeted, in order
  long converged_from_ = -1;     // index in lateral_ where the start transient ended (-1: not yet)
  std::optional<Pose2D> first_pose_, last_pose_;
  double distance_gt_ = 0.0, distance_odo_ = 0.0;
  std::optional<Odometry> last_odo_;
  double t0_ = -1, t1_ = 0;
  int frames_ = 0;
  double max_v_ = 0, max_omega_ = 0;
  bool finite_ = true;
};

}  // namespace vmnav
