#pragma once
/// @file
/// The robot state relative to a key image from one set of correspondences:
/// robust ray homography, decomposition, planar state with the metric scale
/// (docs/design.md §2.3), with the floor plane preferred when it is seen.

#include <cstdint>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/geometry/planar_epipolar.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/geometry/floor_motion.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// Options of KeyStateEstimator.
struct KeyStateEstimatorOptions {
  KeyStateEstimatorOptions() {
    homography.inlier_angle = 0.0025;
    floor.min_inliers = 15;
  }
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
  /// With `prefer_floor_plane`, first estimate the motion from the floor
  /// correspondences alone by registering their floor points (floor_motion.h;
  /// needs fewer pairs than a homography: `floor.min_inliers`, 15 here, as a
  /// wide view also sees the foot of walls and boxes below the horizon, whose
  /// wrong "floor points" can agree by chance in small numbers). Its
  /// `min_depression` is `floor_min_depression`.
  bool floor_motion = true;
  FloorMotionOptions floor;            ///< the floor registration (its seed is offset per call)
  /// With a prior, a floor estimate (registration or homography) farther from it
  /// than this in s or y (m) or in theta (rad) is not used: a tiled floor
  /// repeats, and its points can agree with a motion one tile away.
  double floor_max_prior_gap = 0.3;
  double nominal_dk = 2.0;             ///< plane distance when the key image has no estimate (m)
  /// Refine the heading and the direction of travel of a homography estimate on
  /// an unknown plane (neither the floor nor the key image's taught plane) on
  /// every correspondence with the planar-motion epipolar constraint
  /// (planar_epipolar.h). Removes the lateral/rotation confusion of a plane
  /// whose distance is not known when the field of view is wide (docs/design.md
  /// §2.10.16). Off here: with a perspective camera the epipolar constraint
  /// confuses them too (bas-relief ambiguity, see the rendered-view test); the
  /// navigator turns it on for catadioptric cameras
  /// (NavigatorOptions::wide_camera_epipolar).
  bool refine_epipolar = false;
  /// With `refine_epipolar` and a prior: the distance between the two camera
  /// centres is the prior's, not the homography's, whose scale is the taught
  /// plane's distance dk applied to another plane. The homography then gives the
  /// heading and, with the epipolar refinement, the direction of travel; the
  /// odometry gives the range.
  bool epipolar_range_from_prior = true;
  PlanarEpipolarOptions epipolar;      ///< the refinement
  /// With `refine_epipolar` and a prior, a frame whose pairs fit no plane (no
  /// homography with `min_inliers`, the bare rooms' 20-40 pairs spread over
  /// furniture, walls and floor at every depth) still gives an estimate: the
  /// heading and the direction of travel from the planar epipolar constraint
  /// alone (the heading searched within `epipolar_max_theta_change` of the
  /// prior's, the direction over every azimuth, then refined), the range from
  /// the prior (docs/design.md §2.10.17). Needs `epipolar.min_inliers` pairs
  /// within its residual bound and a direction certain enough
  /// (`epipolar_alone_max_lateral_sigma`), at any baseline: near the key
  /// image the sideways error it can make shrinks with the range.
  bool epipolar_without_plane = false;
  /// An estimate from the epipolar constraint alone is refused when its
  /// direction of travel is this uncertain or more, as a sideways distance at
  /// its range (m): range × the standard deviation of the direction (from the
  /// refinement's normal equations at the inliers' residual scale). Pairs
  /// bunched in one direction, or at one depth, constrain it poorly. 3 cm: the
  /// position tolerance asked of a mission; less certain sideways than that,
  /// the estimate steers no better than the odometry.
  double epipolar_alone_max_lateral_sigma = 0.03;
  /// Refine a homography's estimate only when the cameras are this far apart
  /// (m): closer, the direction of travel is poorly observable and the
  /// homography is accurate anyway.
  double epipolar_min_baseline = 0.15;
  /// The refinement is rejected when it moves theta by more than this (rad) ...
  double epipolar_max_theta_change = 0.15;
  /// ... or puts the direction of travel (searched over every azimuth, then
  /// refined) farther than this from the prior's, or from the homography's
  /// without a prior (rad).
  double epipolar_max_direction_change = 0.6;
  /// The fitted plane is the key image's taught plane when their normals are
  /// within this angle (rad, about 17 deg).
  double max_key_normal_angle = 0.3;
  /// Planes fitted in turn (each to the correspondences the previous ones left)
  /// while looking for the key image's taught plane (count, >= 1; 1: only the
  /// dominant plane). A catadioptric view sees many planes; the dominant one is
  /// often not the one whose distance dk is known.
  int max_planes = 3;
  /// Refine the decomposition's planar motion on the ray pairs
  /// (PlanarStateOptions::refine_planar) of the general plane; the refinements
  /// on the key image's taught plane always refine.
  bool refine_planar = true;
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
  /// The state was refined with the epipolar constraint (an unknown plane:
  /// heading and direction of travel from every pair, the range from the prior).
  bool epipolar_refined = false;
  /// No plane was fitted: the heading and direction of travel are the epipolar
  /// constraint's alone, the range the prior's (`epipolar_refined` is true too;
  /// KeyStateEstimatorOptions::epipolar_without_plane).
  bool epipolar_alone = false;
  bool key_plane = false;         ///< the key image's taught plane (normal fixed) was used
  /// The homography's plane distance was known, so the state's range is
  /// measured: the floor (the camera height) or the taught plane with its
  /// estimated distance. False for an unknown plane (its distance a guess) and
  /// for the epipolar estimates (their range the prior's).
  bool range_measured = false;
  std::vector<std::size_t> inlier_indices;  ///< into the correspondences
};

/// Estimates the state against one key image; keeps the previous plane normal
/// for the continuity of the decomposition (reset() when the key image changes).
class KeyStateEstimator {
 public:
  /// Estimates for images of `rig`, the key images taken by the same rig.
  KeyStateEstimator(const CameraRig& rig, const KeyStateEstimatorOptions& options = {});
  /// Estimates for images of `rig`, the key images taken by a camera with the
  /// same model and orientation at `key_rMc` in the key robot frame (mixed
  /// cameras, docs/design.md §2.11: virtual key views, memory/virtual_memory.h).
  /// The planar epipolar refinement is not used when the two centres differ in
  /// height (its baseline is horizontal). Throws InputError when `key_rMc` is
  /// turned from `rig.rMc`.
  KeyStateEstimator(const CameraRig& rig, const KeyStateEstimatorOptions& options, const vpHomogeneousMatrix& key_rMc);
  /// `dk`, `dk_estimated`: the key image's taught plane distance; `seed_offset`
  /// varies the RANSAC seed deterministically (e.g. the frame index).
  /// `prior`, when given, is the state predicted otherwise (e.g. from the previous
  /// key image and the taught odometry): on a new key image (no previous normal)
  /// the decomposition solution whose state is closest to it is chosen, instead
  /// of the plane facing the key camera; both physical solutions of a vertical
  /// plane are planar motions, and in turns the facing-plane tie-break can pick
  /// the wrong one.
  ///
  /// `key_normal`, when not zero, is the unit normal of the key image's taught
  /// plane (KeyImage::nk, key camera frame): the decomposition solution closest to
  /// it is chosen and, when the fitted plane is that plane (normals within
  /// `max_key_normal_angle`), the state is refined with the normal fixed to it.
  KeyStateEstimate estimate(const Correspondences& pairs, double dk, bool dk_estimated, std::uint64_t seed_offset,
                            const PlanarState* prior = nullptr,
                            const Eigen::Vector3d& key_normal = Eigen::Vector3d::Zero());
  /// Forgets the previous normal (new key image).
  void reset() { previous_normal_.setZero(); }
  /// Turns the floor registration (KeyStateEstimatorOptions::floor_motion) on or off
  /// for the next calls (e.g. only on the final approach of a goal).
  void setFloorMotion(bool on) { options_.floor_motion = on; }
  /// The options in use.
  const KeyStateEstimatorOptions& options() const { return options_; }

 private:
  CameraRig rig_;
  vpHomogeneousMatrix key_rMc_;  // the key camera in the key robot frame (rig_.rMc with one rig)
  KeyStateEstimatorOptions options_;
  Eigen::Matrix3d rRc_;
  Eigen::Vector3d previous_normal_ = Eigen::Vector3d::Zero();
  /// refine_epipolar on `state` (the range from `prior` when given and
  /// `epipolar_range_from_prior`); true when the refinement was accepted.
  /// With `search_theta`, the heading is searched within
  /// `epipolar_max_theta_change` of `state.theta` too (no homography gave it),
  /// any baseline will do, and the result is refused when range × its
  /// direction's deviation reaches `epipolar_alone_max_lateral_sigma`.
  /// `result`, when given, receives the refinement's result.
  bool refineEpipolar(const Correspondences& pairs, PlanarState& state, const PlanarState* prior,
                      bool search_theta = false, PlanarEpipolarResult* result = nullptr) const;
  /// epipolar_without_plane: the estimate from the epipolar constraint alone
  /// about `prior` (not ok when it does not apply or is refused).
  KeyStateEstimate estimateEpipolarAlone(const Correspondences& pairs, const PlanarState* prior) const;
  /// The median azimuth offset (current - key, about z_r, rad) of the pairs `in_idx`.
  double medianBearingOf(const Correspondences& pairs, const std::vector<std::size_t>& in_idx) const;
};

}  // namespace vmnav
