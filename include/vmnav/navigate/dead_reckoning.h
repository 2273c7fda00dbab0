#pragma once
/// @file
/// Dead reckoning between visual estimates (docs/design.md §2.5): the robot's
/// pose in the target key frame, predicted from the last visual estimate and the
/// wheel odometry since.

#include "vmnav/robot/drive.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// Options of DeadReckoning.
struct DeadReckoningOptions {
  /// Without a visual estimate, the navigator may steer on the prediction for at
  /// most this distance driven since the last estimate (m); 0: never (the
  /// prediction still serves as a prior of the estimator and the gates).
  double max_distance = 0.8;
  /// Carry the prediction through a relocalization stop when the localizer
  /// answers a key image of the same path, near where the prediction puts the
  /// robot (navigate/carried_prediction.h, docs/design.md §2.10.4): the robot
  /// has not moved since, and `max_distance` still bounds what it drives on it.
  bool through_relocalization = true;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The state (s, y, theta) of the robot in the target key frame, predicted with
/// odometry. One visual estimate restarts it; each frame without one moves it
/// by the odometric motion since the previous frame.
class DeadReckoning {
 public:
  /// Validates `options` (InputError).
  explicit DeadReckoning(const DeadReckoningOptions& options = {});

  /// A visual estimate `state` at `time` (s), with the odometry of its frame:
  /// the prediction restarts from it.
  void measured(const PlanarState& state, const Odometry& odometry, double time);
  /// A frame without a visual estimate: moves the prediction (if any) by the
  /// odometric motion since the previous call.
  void propagate(const Odometry& odometry);
  /// A visual estimate at `time` (s) that does not restart the prediction (one
  /// that took its range from it, docs/design.md §2.10.17), after propagate():
  /// the prediction's age counts from `time` (expire()); its state and the
  /// distance driven since the last estimate that restarted it are kept.
  void observed(double time) { time_ = time; }
  /// Replaces the predicted state by `state` (a registration measured otherwise),
  /// counting the distance driven from zero again; the odometry and time of the
  /// last estimate are kept.
  void restart(const PlanarState& state);
  /// A prediction carried from elsewhere (through a relocalization stop,
  /// navigate/carried_prediction.h): `state` at `odometry`, `travel` m already
  /// driven since the last visual estimate (canSteer() counts on from it), its
  /// age counted from `time` (s) for expire(). Not a visual estimate.
  void carry(const PlanarState& state, const Odometry& odometry, double travel, double time);
  /// Expresses the prediction in the next key frame: `kPn` is the pose of the
  /// next key image in the current one (taught odometry). With `keep` false, the
  /// prediction is dropped (the taught odometry does not link the two).
  void transfer(const PlanarPose& kPn, bool keep);
  /// Drops the prediction when the last estimate is older than `max_age` at
  /// `time` (s); returns true when it did.
  bool expire(double time, double max_age);
  /// Drops the prediction.
  void clear() { valid_ = false; }

  /// There is a prediction.
  bool valid() const { return valid_; }
  /// There is a prediction and it was carried less than `max_distance`.
  bool canSteer() const { return valid_ && travel_ < options_.max_distance; }
  /// The predicted state (meaningful when valid()), at the last call's odometry.
  PlanarState predicted() const { return {pose_.x, pose_.y, pose_.yaw}; }
  /// The predicted state moved by the odometric motion from the last call to
  /// `odometry` (the prediction at a new frame, before measured() or
  /// propagate() is called for it; meaningful when valid()).
  PlanarState predictedAt(const Odometry& odometry) const;
  /// The odometry of the prediction (the last call's).
  const Odometry& odometry() const { return odometry_; }
  /// Distance driven since the last estimate (m).
  double travel() const { return travel_; }
  /// Time of the last estimate (s).
  double estimateTime() const { return time_; }
  /// The options in use.
  const DeadReckoningOptions& options() const { return options_; }

 private:
  DeadReckoningOptions options_;
  bool valid_ = false;
  PlanarPose pose_;  // the robot in the target key frame: (s, y, theta)
  Odometry odometry_;
  double travel_ = 0.0;
  double time_ = 0.0;
};

}  // namespace vmnav
