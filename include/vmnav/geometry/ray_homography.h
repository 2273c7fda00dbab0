#pragma once
/// @file
/// Robust estimation of the homography between two central views from unit rays
/// (docs/design.md §2.3): `Xs ∝ cHk Xs*`.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace vmnav {

/// Options of estimateRayHomography().
struct RayHomographyOptions {
  /// Inlier threshold on the angle between the current ray and `cHk` applied to
  /// the key ray (rad). 0.006 rad ≈ 2.5 px at f = 420 px.
  double inlier_angle = 0.006;
  /// RANSAC stops when this confidence of an outlier-free sample is reached.
  double confidence = 0.999;
  int max_iterations = 2000;  ///< hard cap on RANSAC samples
  int min_inliers = 8;        ///< fewer inliers: the result is not ok
  bool refine = true;         ///< re-estimate on all inliers (normalized DLT + iterations)
  std::uint64_t seed = 1;     ///< RNG seed: same data and seed give the same result
  /// Smallest spread of the inlier rays (rad: square root of the smallest
  /// eigenvalue of their second-moment matrix, in either view) for the result to
  /// count as `well_conditioned`. Rays in a tight cluster or on one great circle
  /// (collinear image points) have a small spread.
  double min_spread = 0.02;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Result of estimateRayHomography().
struct RayHomographyResult {
  bool ok = false;                   ///< a homography with >= min_inliers inliers was found
  Eigen::Matrix3d cHk = Eigen::Matrix3d::Identity();  ///< maps key rays to current rays, det normalized to 1
  std::vector<std::uint8_t> inliers; ///< 1 for each inlier correspondence
  int num_inliers = 0;               ///< number of 1 in `inliers`
  double rms_angle = 0.0;            ///< RMS angular residual of the inliers (rad)
  int iterations = 0;                ///< RANSAC samples drawn
  bool well_conditioned = false;     ///< inliers spread enough for a stable estimate
  double spread = 0.0;               ///< spread of the inlier rays (rad), see RayHomographyOptions::min_spread
  std::string reason;                ///< why not ok (empty when ok)
};

/// Estimates `cHk` with `cur[i] ∝ cHk key[i]` from unit rays (any sign of z:
/// catadioptric rays behind the image plane are fine). Normalized DLT on
/// `cur × (H key) = 0` inside RANSAC (4-point samples, angular residual,
/// adaptive iteration count, seeded), then refinement on the inliers.
RayHomographyResult estimateRayHomography(const std::vector<Eigen::Vector3d>& cur,
                                          const std::vector<Eigen::Vector3d>& key,
                                          const RayHomographyOptions& options = {});

/// Angle (rad) between ray `cur` and `cHk * key` (sign-insensitive in the scale
/// of H, but a ray mapped to the antipode counts as wrong: angle near pi).
double rayHomographyResidual(const Eigen::Matrix3d& cHk, const Eigen::Vector3d& cur,
                             const Eigen::Vector3d& key);

}  // namespace vmnav
