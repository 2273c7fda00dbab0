#pragma once
/// @file
/// Regaining a view of the goal key image (docs/design.md §2.10.14, departure
/// `regain_view`): a robot that has lost its estimate on the goal key image,
/// where a relocalization put it, does not hold still until the relocalization
/// limit; it moves, bounded and slowly,
/// on odometry alone, to see the goal key image's scene again: it backs off
/// straight along its heading (the view of the last approach), scans in place to
/// either side, and comes back to where it started. Any accepted estimate ends
/// the manoeuvre (the navigator approaches the goal again); when every stage is
/// done without one, it has failed, with the robot back at its start pose.

#include <string>

#include "vmnav/robot/drive.h"
#include "vmnav/core/velocity_command.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/navigate/dead_reckoning.h"

namespace vmnav {

/// Options of RegainView.
struct RegainViewOptions {
  /// Off: a robot without an estimate on the goal stops and relocalizes (the
  /// paper; and vmnav before this departure).
  bool enabled = true;
  /// Only when the last estimate on the goal key image, carried by odometry,
  /// puts the robot within this distance of the goal pose in s and in y, if
  /// there is one (m, > 0).
  double max_goal_distance = 0.5;
  /// How far to back off, straight along the heading at the start (m, >= 0; 0:
  /// no back-off, e.g. a robot that must not reverse).
  double back_off_distance = 0.3;
  double speed = 0.05;        ///< of the back-off and the return (m/s, > 0)
  /// The in-place scan turns this far to either side of the start heading (rad,
  /// >= 0; 0: no scan).
  double scan_angle = 0.3;
  double scan_rate = 0.15;    ///< of the scan (rad/s, > 0)
  /// Gain holding the start heading while backing off and returning: omega =
  /// -heading_gain * (heading - start heading) (1/s, >= 0).
  double heading_gain = 1.0;
  /// Manoeuvres per mission (count, >= 1); beyond them the navigator stops and
  /// relocalizes as without this departure.
  int max_attempts = 2;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The stage of a manoeuvre.
enum class RegainStage {
  kIdle,       ///< not started
  kBackOff,    ///< backing off straight along the start heading
  kScanLeft,   ///< turning in place to +scan_angle
  kScanRight,  ///< turning in place to -scan_angle
  kScanBack,   ///< turning in place back to the start heading
  kReturn,     ///< driving forward back to the start position
  kFailed,     ///< every stage done without an estimate: stopped at the start pose
};

/// "idle", "backing off", "scanning left", "scanning right", "scanning back",
/// "returning", "failed".
std::string toString(RegainStage stage);

/// One manoeuvre at a time, driven by the odometry frame by frame.
class RegainView {
 public:
  /// Validates `options` (InputError).
  explicit RegainView(const RegainViewOptions& options = {});
  /// Whether a manoeuvre may start for a robot whose last estimate on the goal,
  /// carried by odometry, is `predicted` (state relative to the goal key image;
  /// null: no estimate to carry, the caller knows otherwise that the robot is at
  /// the goal key image): enabled, attempts left, and within max_goal_distance.
  bool mayStart(const PlanarState* predicted) const;
  /// Starts a manoeuvre at `odometry`, the robot predicted at `predicted` in the
  /// goal key frame (the last estimate carried by odometry; null: no prior);
  /// counts an attempt.
  void start(const PlanarState* predicted, const Odometry& odometry);
  /// The command for the frame whose odometry is `odometry`: the current stage's,
  /// moving on to the next stage when this one is done; a stop once failed.
  /// Always finite, with |v| <= speed and |omega| <= scan_rate.
  VelocityCommand step(const Odometry& odometry);
  /// Ends the manoeuvre (an estimate was accepted, or the navigator gave up).
  void stop() { stage_ = RegainStage::kIdle; }
  /// A manoeuvre is running (started, not failed, not stopped).
  bool active() const { return stage_ != RegainStage::kIdle && stage_ != RegainStage::kFailed; }
  /// The manoeuvre ended without an estimate.
  bool failed() const { return stage_ == RegainStage::kFailed; }
  /// The current stage.
  RegainStage stage() const { return stage_; }
  /// The manoeuvre started with a prior (predicted() is meaningful).
  bool hasPrior() const { return reckoning_.valid(); }
  /// The robot in the goal key frame predicted by odometry from the start
  /// (meaningful when hasPrior()).
  PlanarState predicted() const { return reckoning_.predicted(); }
  /// Manoeuvres started so far (count).
  int attempts() const { return attempts_; }
  /// "backed off 0.30 m, scanned +-0.30 rad" for messages.
  std::string describe() const;
  /// The options in use.
  const RegainViewOptions& options() const { return options_; }

 private:
  /// The next stage after `s` (skipping those the options switch off).
  RegainStage next(RegainStage s) const;
  RegainViewOptions options_;
  RegainStage stage_ = RegainStage::kIdle;
  Odometry start_;             // odometry at the start
  DeadReckoning reckoning_;    // the goal-frame state from the start
  double backed_off_ = 0.0;    // largest distance backed off (m)
  double scanned_ = 0.0;       // largest |heading offset| of the scan (rad)
  int attempts_ = 0;
};

}  // namespace vmnav
