#pragma once
/// @file
/// The robot state relative to a key image from one set of correspondences:
/// robust ray homography, decomposition, planar state with the metric scale
/// (DESIGN §2.3), with the floor plane preferred when it is seen.

#include <cstdint>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// Options of KeyStateEstimator.
struct KeyStateEstimatorOptions {
  KeyStateEstimatorOptions() { homography.inlier_angle = 0.0025; }
  /// Robust estimation (its seed is offset per call). The inlier threshold is
  /// tight (0.0025 rad, about 1 px at f = 420 px) so that a plane seen far away
  /// cannot pass for the floor seen close.
  RayHomographyOptions homography;
  int min_inliers = 12;             ///< fewer homography inliers: no estimate
  /// Fit the homography to the floor first: correspondences whose key ray points
  /// below the horizon by more than `floor_min_depression` are tried alone; when
  /// they give a plane whose normal is within `floor_max_tilt` of the robot's
  /// vertical, its distance is the camera height known from rMc (exact metric
  /// scale, the same plane in every frame). Otherwise all correspondences are used
  /// with the key image's taught dk.
  bool prefer_floor_plane = true;
  double floor_min_depression = 0.09;  ///< (rad), about 5 deg
  double floor_max_tilt = 0.17;        ///< (rad), about 10 deg
  double nominal_dk = 2.0;             ///< plane distance when the key image has no estimate (m)
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Result of KeyStateEstimator::estimate().
struct KeyStateEstimate {
  bool ok = false;              ///< a state was estimated (the fields below are valid)
  PlanarState state;            ///< (m, m, rad), current robot in the key robot frame
  int inliers = 0;              ///< homography inliers
  bool floor_plane = false;     ///< the floor's homography was used (metric scale from rMc)
  double dk_used = 0.0;         ///< plane distance used (m)
  double median_bearing = 0.0;  ///< median azimuth offset (current - key) of the inliers about z_r (rad)
  std::vector<std::size_t> inlier_indices;  ///< into the correspondences
};

/// Estimates the state against one key image; keeps the previous plane normal
/// for the continuity of the decomposition (reset() when the key image changes).
class KeyStateEstimator {
 public:
  /// Estimates for images of `rig`.
  KeyStateEstimator(const CameraRig& rig, const KeyStateEstimatorOptions& options = {});
  /// `dk`, `dk_estimated`: the key image's taught plane distance; `seed_offset`
  /// varies the RANSAC seed deterministically (e.g. the frame index).
  KeyStateEstimate estimate(const Correspondences& pairs, double dk, bool dk_estimated, std::uint64_t seed_offset);
  /// Forgets the previous normal (new key image).
  void reset() { previous_normal_.setZero(); }
  /// The options in use.
  const KeyStateEstimatorOptions& options() const { return options_; }

 private:
  CameraRig rig_;
  KeyStateEstimatorOptions options_;
  Eigen::Matrix3d rRc_;
  Eigen::Vector3d previous_normal_ = Eigen::Vector3d::Zero();
};

}  // namespace vmnav
