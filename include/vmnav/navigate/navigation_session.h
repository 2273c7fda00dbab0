#pragma once
/// @file
/// A navigation mission driven by inputs as they arrive (a middleware node's
/// callbacks): timestamped images and odometry, goal, stop and restart, input
/// timeouts and the safe stop. Nothing of any middleware in it: a ROS 1 node
/// (ros/navigate_node.cpp) and a ROS 2 node are thin adapters over it
/// (docs/design.md §3.3).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/velocity_command.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/navigate/navigator_options.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// Options of NavigationSession. Times are on two clocks: the *receive* clock
/// (`now` arguments: when the caller got an input, any monotonic clock in s) for
/// the timeouts, and the *stamp* clock (Frame::timestamp, Odometry::timestamp:
/// when the input was measured, one clock for both) to match odometry to images.
struct NavigationSessionOptions {
  /// (s, receive clock) longest wait for the next image while a mission runs;
  /// beyond it the command is zero (reason "image_timeout") until images come
  /// back. > 0.
  double image_timeout = 0.3;
  /// (s, receive clock) the same for odometry (reason "odometry_timeout"); used
  /// when `require_odometry`. > 0.
  double odometry_timeout = 0.3;
  /// Odometry is required to drive. False for a base without odometry: the
  /// navigator then gets a fixed pose (as examples/robot_loop), which leaves its
  /// dead reckoning and odometry checks nothing to work with.
  bool require_odometry = true;
  /// (s, stamp clock) odometry kept to interpolate it at an image's stamp. >= 0.
  double odometry_history = 2.0;
  /// (s, stamp clock) an image stamped outside the odometry kept by more than
  /// this gets a zero command (reason "odometry_stale") instead of a step; within
  /// it, the nearest sample is used. >= 0.
  double max_odometry_lag = 0.2;
  /// (s, receive clock) while a mission waits on a timed-out input, tick()
  /// repeats the zero command at this period (for bases whose watchdog wants a
  /// stream); 0: only once, when the wait starts. >= 0.
  double stop_repeat = 0.2;
  /// (s, receive clock) an image stamped after the newest odometry waits up to
  /// this long for odometry at or after its stamp (onOdometry() then steps it;
  /// a newer image replaces it; tick() steps it with the odometry there is once
  /// the wait is over), so that every step gets odometry interpolated rather
  /// than held from before the image: what a simulator in lock-step needs to
  /// be repeatable, whichever of its image and odometry arrives first. 0: no
  /// wait (the nearest sample within `max_odometry_lag`). >= 0.
  double odometry_wait = 0.0;

  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Where a NavigationSession is.
enum class SessionState {
  kIdle,      ///< no goal yet: nothing is sent
  kRunning,   ///< a mission runs and the navigator drives
  kWaiting,   ///< a mission runs, an input timed out or lags: zero command until it is back
  kStopped,   ///< stopped by stop(): zero command, until restart() or setGoal()
  kFinished,  ///< the navigator finished (goal reached or failed, see Navigator::stopReason())
  kError,     ///< a failure (an exception, a bad image): zero command, until restart() or setGoal()
};

/// "idle", "running", "waiting", "stopped", "finished", "error".
std::string toString(SessionState state);

/// What the caller does after an input or a tick: send `command` when `send`.
struct SessionOutput {
  bool send = false;        ///< send `command` now (false: nothing new to send)
  VelocityCommand command;  ///< (m/s, rad/s); zero in every state but kRunning
  SessionState state = SessionState::kIdle;  ///< the state after this call
  /// Why the command is zero, when it is: "no_goal", "image_timeout",
  /// "odometry_timeout", "odometry_stale", "stopped", the navigator's stop reason
  /// ("goal_reached", "lost", ..., see toString(StopReason)), "error: <what>";
  /// empty while the navigator drives.
  std::string reason;
  /// The navigator's report when it stepped on this image (null otherwise;
  /// valid until the next call on the session).
  const NavigationStepReport* report = nullptr;
};

/// The correspondence source of each new mission's Navigator (null: the one
/// NavigatorOptions::tracker selects). For tests and one's own trackers.
using CorrespondenceSourceFactory = std::function<std::unique_ptr<CorrespondenceSource>()>;

/// A navigation mission fed by callbacks. Each setGoal() or restart() starts a
/// new mission: a new Navigator, which localizes again. Images step the
/// navigator with the odometry interpolated at their stamp; a periodic tick()
/// applies the input timeouts. Every way out of driving (timeout, stale
/// odometry, stop(), the navigator finishing, an exception, a bad image) sends
/// a zero command. Not thread-safe: call it from one thread (or under a lock).
class NavigationSession {
 public:
  /// `memory` must outlive the session; `rig` is the camera as calibrated for
  /// navigation (Navigator's constructor). Throws InputError on bad `options` or
  /// `navigator` options, or an empty memory.
  NavigationSession(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& navigator = {},
                    const NavigationSessionOptions& options = {}, CorrespondenceSourceFactory factory = {});
  ~NavigationSession();
  NavigationSession(const NavigationSession&) = delete;
  NavigationSession& operator=(const NavigationSession&) = delete;

  /// Starts a mission to key image `goal_key_id` at receive time `now` (s); the
  /// timeouts count from `now` until the first inputs. Throws InputError when the
  /// key image is not in the memory (the state is then unchanged).
  SessionOutput setGoal(int goal_key_id, double now);
  /// Stops the mission (kStopped, a zero command sent); a no-op (send = false)
  /// when no mission runs.
  SessionOutput stop(double now);
  /// A new mission to the last goal (kIdle and nothing sent when there was none).
  SessionOutput restart(double now);
  /// A failure of the caller's own (an image it cannot convert, a lost
  /// connection): kError with reason "error: <what>" and a zero command, until
  /// restart() or setGoal(); a no-op (send = false) when no mission runs.
  SessionOutput fail(double now, const std::string& what);

  /// An image received at `now` (s, receive clock), stamped `frame.timestamp`
  /// (its index is replaced by the session's frame count). Steps the navigator
  /// while a mission runs and the inputs are fresh. An image not after the
  /// previous one (stamp) is ignored (send = false); an image that is neither
  /// empty (a dropped frame) nor 8-bit gray of the camera's size is a failure.
  SessionOutput onImage(double now, const Frame& frame);
  /// Odometry received at `now` (s). A sample with a non-finite field, or not
  /// after the previous one, is ignored (counted in rejectedOdometry()). Steps
  /// an image held for it (NavigationSessionOptions::odometry_wait): send the
  /// output's command as onImage()'s; otherwise send = false.
  SessionOutput onOdometry(double now, const Odometry& odometry);
  /// The timeouts at `now` (s); call it periodically (at least every
  /// `image_timeout / 2`). Steps an image held for odometry once its wait is over. Sends a zero command when a running mission's input
  /// times out, and repeats it every `stop_repeat` while it waits.
  SessionOutput tick(double now);

  /// The state after the last call.
  SessionState state() const;
  /// Why the command is zero (SessionOutput::reason), empty while driving.
  const std::string& reason() const;
  /// The goal key image id of the current (or last) mission, -1 before any.
  int goal() const;
  /// The current mission's navigator, null before the first goal.
  const Navigator* navigator() const;
  /// The navigator's report of the last step of this mission (null before one).
  const NavigationStepReport* lastReport() const;
  /// Images that stepped the navigator in this mission.
  int frames() const;
  /// Odometry samples ignored so far (non-finite or out of order).
  int rejectedOdometry() const;
  /// The options in use.
  const NavigationSessionOptions& options() const;
  /// The session's state as one line of JSON, for a status topic: `state`,
  /// `reason`, `goal`, `frames`, and from the navigator `phase`, `stop_reason`,
  /// `target_key`, `route_position`, `route` (key image ids), `relocalizations`,
  /// `tracker`, `controller`, `method`, and from the last step `estimate_ok`,
  /// `s`, `y`, `theta` (m, m, rad), `v`, `omega` (m/s, rad/s), `inliers`,
  /// `event`, `stamp` (s); `stamp`, `v` and `omega` with every digit (a status
  /// is matched to its image by its stamp, and carries the command exactly).
  /// parseSessionStatus() (session_status.h) reads it back.
  std::string statusJson() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
