#pragma once
/// @file
/// The odometric prediction carried through a relocalization stop
/// (docs/design.md §2.10.4): the robot stops and relocalizes when its estimates
/// have been missing for a while, but it has not moved since, and what it drove
/// since its last estimate is still known. When the localizer answers a key
/// image of the same path, the prediction is moved into that key image's frame
/// by the taught odometry between the two.

#include <optional>

#include "vmnav/core/planar_pose.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/robot/drive.h"

namespace vmnav {

/// The pose of key image `to_key` in the frame of key image `from_key` by the
/// taught odometry (KeyImage::odo_from_previous chained along their path), with
/// the taught path length between them in `length` (m) when given; nullopt
/// when the two lie on different paths. Throws InputError for an unknown id.
std::optional<PlanarPose> taughtPoseBetween(const VisualMemory& memory, int from_key, int to_key,
                                            double* length = nullptr);

/// A prediction kept when the robot stops to relocalize.
class CarriedPrediction {
 public:
  /// Keeps `state` (m, m, rad), the robot in key image `key_id`'s frame at
  /// `odometry`, carried `travel` m since its last visual estimate.
  void keep(int key_id, const PlanarState& state, const Odometry& odometry, double travel);
  /// Forgets it.
  void clear() { valid_ = false; }
  /// A prediction is kept.
  bool valid() const { return valid_; }
  /// The distance driven since the last visual estimate when it was kept (m).
  double travel() const { return travel_; }
  /// The kept prediction moved by the odometry to `odometry` and expressed in
  /// key image `key_id`'s frame, when that key image lies on the kept one's
  /// path; `travel`, when given, receives the distance carried since the last
  /// visual estimate (the kept travel plus the odometric displacement since, m).
  /// nullopt when nothing is kept or the paths differ.
  std::optional<PlanarState> in(const VisualMemory& memory, int key_id, const Odometry& odometry,
                                double* travel = nullptr) const;

 private:
  bool valid_ = false;
  int key_id_ = -1;
  PlanarState state_;
  Odometry odometry_;
  double travel_ = 0.0;
};

}  // namespace vmnav
