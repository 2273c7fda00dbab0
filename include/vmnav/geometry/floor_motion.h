#pragma once
/// @file
/// Planar robot motion from correspondences on the floor, whose plane is known
/// from the hand-eye transform (the camera's height and tilt above the floor).
///
/// Each key ray that points below the horizon meets the floor at a point known in
/// the key robot frame; each current ray at a point known in the current robot
/// frame. A robot displacement (s, y, theta) maps the second onto the first, a 2D
/// rigid transform: two pairs determine it. Robust to outliers by RANSAC on those
/// two-pair samples, scored and refined (Gauss-Newton on (s, y, theta)) by the
/// angle between each measured current ray and the ray predicted through its
/// key floor point. Unlike a homography fitted to one distant plane, floor points
/// lie at every depth along the image rows, so a lateral offset is not confused
/// with a rotation; and where the images coincide the motion is zero whatever
/// the calibration error.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// Options of estimateFloorMotion().
struct FloorMotionOptions {
  /// Rays must point below the horizon by more than this to be intersected with
  /// the floor (rad, about 5 deg): nearer the horizon the floor point's distance is
  /// too sensitive to pixel noise.
  double min_depression = 0.09;
  int iterations = 200;          ///< RANSAC samples of two pairs (count, >= 1)
  double inlier_angle = 0.006;   ///< a pair is an inlier within this ray angle (rad, about 2.5 px at f = 420)
  int min_inliers = 8;           ///< fewer inliers: no estimate (count, >= 2)
  double min_inlier_ratio = 0.5; ///< ... or fewer than this fraction of the floor pairs ([0, 1])
  int refine_iterations = 10;    ///< Gauss-Newton iterations on the inliers (count, >= 0)
  std::uint64_t seed = 1;        ///< RANSAC sampling (deterministic for a seed)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Result of estimateFloorMotion().
struct FloorMotionResult {
  bool ok = false;          ///< enough inliers
  PlanarState state;        ///< current robot pose in the key robot frame (m, m, rad)
  int num_floor_pairs = 0;  ///< pairs whose key and current rays both meet the floor
  int num_inliers = 0;      ///< of those, within inlier_angle at `state`
  std::vector<bool> inliers;  ///< per input pair (false for pairs off the floor)
  double rms_angle = 0.0;   ///< RMS ray angle of the inliers (rad)
  /// Standard deviations of `state` (m, m, rad): the Gauss-Newton covariance on
  /// the inliers scaled by their own residual variance, i.e. how well these
  /// pairs determine the motion (their number, spread on the floor and
  /// scatter). -1: not computed (fewer than 4 inliers, or a singular fit).
  double std_s = -1.0;
  double std_y = -1.0;      ///< see std_s (m)
  double std_theta = -1.0;  ///< see std_s (rad)
  std::string reason;       ///< why not ok
};

/// The point (robot frame, z = 0) where the ray `ray_c` (camera frame) of a camera
/// at `rMc` meets the floor; false when it does not point below the horizon by
/// more than `min_depression` (rad) or the camera is not above the floor.
bool floorPoint(const Eigen::Vector3d& ray_c, const vpHomogeneousMatrix& rMc, double min_depression,
                Eigen::Vector2d& point_r);

/// Estimates the current robot pose in the key robot frame from the pairs
/// `key_rays[i] ↔ cur_rays[i]` (camera frame, any norm) of points on the floor
/// (other pairs are ignored or rejected as outliers). Throws InputError when the
/// lists differ in size or the options are bad.
FloorMotionResult estimateFloorMotion(const std::vector<Eigen::Vector3d>& key_rays,
                                      const std::vector<Eigen::Vector3d>& cur_rays, const vpHomogeneousMatrix& rMc,
                                      const FloorMotionOptions& options = {});
/// The same with two rigs (mixed cameras, docs/design.md §2.11): the key rays
/// are of a camera at `key_rMc` in the key robot frame, the current rays of one
/// at `rMc` in the current robot frame.
FloorMotionResult estimateFloorMotion(const std::vector<Eigen::Vector3d>& key_rays,
                                      const std::vector<Eigen::Vector3d>& cur_rays, const vpHomogeneousMatrix& key_rMc,
                                      const vpHomogeneousMatrix& rMc, const FloorMotionOptions& options);

}  // namespace vmnav
