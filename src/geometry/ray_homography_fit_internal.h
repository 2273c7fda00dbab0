#pragma once
// Private: the least-squares side of the ray homography (docs/design.md §2.3):
// conditioning of ray sets, the normalized DLT on a set of pairs and the angular
// refinement. The RANSAC around them is in ray_homography.cpp.

#include <vector>

#include <Eigen/Core>

namespace vmnav {
namespace geometry_internal {

/// Linear conditioning of a ray set: T = M^{-1/2}, M the second moment of the
/// rays, so that the conditioned rays have an isotropic second moment (the
/// sphere counterpart of the usual image-point normalization; valid for any sign of z).
struct Conditioner {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();      ///< conditioning
  Eigen::Matrix3d T_inv = Eigen::Matrix3d::Identity();  ///< its inverse
  double min_eigen = 0.0;  ///< smallest eigenvalue of M (rad^2 of spread)
};

/// The conditioner of rays[idx] (identity for an empty set).
Conditioner makeConditioner(const std::vector<Eigen::Vector3d>& rays, const std::vector<int>& idx);

/// Normalized DLT on the pairs `idx` (all three cross-product rows). Sets `h_out`,
/// in the original ray space (sign arbitrary, unit Frobenius norm), and the
/// null-space gap (second smallest / largest eigenvalue of the conditioned normal
/// matrix). False with fewer than 4 pairs or a degenerate solution.
bool dltOnSet(const std::vector<Eigen::Vector3d>& cur, const std::vector<Eigen::Vector3d>& key,
              const std::vector<int>& idx, Eigen::Matrix3d& h_out, double& null_gap);

/// Flips `h` unless most of the pairs `idx` map with a positive dot product.
void orientSign(Eigen::Matrix3d& h, const std::vector<Eigen::Vector3d>& cur, const std::vector<Eigen::Vector3d>& key,
                const std::vector<int>& idx);

/// Damped least squares on the chord residual `normalize(H k) - c` over the fixed
/// pairs `idx`, H kept at unit Frobenius norm. Returns the refined H.
Eigen::Matrix3d refineLm(const Eigen::Matrix3d& h0, const std::vector<Eigen::Vector3d>& cur,
                         const std::vector<Eigen::Vector3d>& key, const std::vector<int>& idx);

/// Smallest eigenvalue of the second moment of rays[idx], as an angle (rad).
double raySpread(const std::vector<Eigen::Vector3d>& rays, const std::vector<int>& idx);

}  // namespace geometry_internal
}  // namespace vmnav
