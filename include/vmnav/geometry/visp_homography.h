#pragma once
/// @file
/// The perspective homography through ViSP's `vpHomography` (DLT, RANSAC,
/// robust): the classical path for pinhole images and a cross-check of
/// estimateRayHomography() in tests and benchmarks (docs/design.md §2.3).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace vmnav {

/// Estimation method of estimateHomographyVisp().
enum class VispHomographyMethod {
  kDlt,     ///< `vpHomography::DLT` on every pair (normalized), no outlier rejection
  kRansac,  ///< `vpHomography::ransac`
  kRobust,  ///< `vpHomography::robust` (M-estimator)
};

/// Options of estimateHomographyVisp().
struct VispHomographyOptions {
  VispHomographyMethod method = VispHomographyMethod::kRansac;  ///< estimator
  /// Inlier threshold on the normalized image plane (dimensionless, i.e. px / f).
  double threshold = 0.006;
  /// RANSAC: consensus size at which it stops (0: 60 % of the pairs).
  int consensus = 0;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Result of estimateHomographyVisp().
struct VispHomographyResult {
  bool ok = false;                                    ///< a homography was found
  Eigen::Matrix3d cHk = Eigen::Matrix3d::Identity();  ///< `cur_m ∝ cHk key_m`, det normalized to 1
  std::vector<std::uint8_t> inliers;                  ///< 1 per inlier pair (all 1 for kDlt)
  int num_inliers = 0;    ///< number of 1 in `inliers`
  double residual = 0.0;  ///< ViSP's residual (normalized plane units)
  std::string reason;     ///< why not ok
};

/// Estimates the homography between normalized image coordinates (`m = K^-1 p`,
/// undistorted) of the current and key images. ViSP exceptions and fewer than 4
/// pairs come back as `ok = false`.
VispHomographyResult estimateHomographyVisp(const std::vector<Eigen::Vector2d>& cur_m,
                                            const std::vector<Eigen::Vector2d>& key_m,
                                            const VispHomographyOptions& options = {});

/// The same from unit rays with z > 0 (pairs with a ray at z <= 0 are dropped
/// and never inliers): for comparing with estimateRayHomography().
VispHomographyResult estimateHomographyVispFromRays(const std::vector<Eigen::Vector3d>& cur_rays,
                                                    const std::vector<Eigen::Vector3d>& key_rays,
                                                    const VispHomographyOptions& options = {});

}  // namespace vmnav
