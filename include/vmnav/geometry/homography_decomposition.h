#pragma once
/// @file
/// Decomposition of a Euclidean homography `cHk = cRk + (ctk / dk) nk^T` and the
/// choice of the physical solution.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace vmnav {

/// One solution of the decomposition.
struct HomographySolution {
  Eigen::Matrix3d cRk = Eigen::Matrix3d::Identity();   ///< rotation key camera -> current camera
  Eigen::Vector3d ctk_over_d = Eigen::Vector3d::Zero(); ///< translation / dk (dimensionless), in c
  Eigen::Vector3d nk = Eigen::Vector3d::UnitZ();       ///< unit plane normal in the key camera frame
};

/// All (up to 4) solutions of the Faugeras–Lustman decomposition of `cHk`
/// (scale of `cHk` arbitrary). Uses `vpHomography::computeDisplacement`.
std::vector<HomographySolution> decomposeHomography(const Eigen::Matrix3d& cHk);

/// Options of selectHomographySolution().
struct SolutionSelectionOptions {
  /// Rotation axis expected for planar motion, in the camera frame (the robot's z
  /// axis mapped through rMc). Zero vector: no planar-motion test.
  Eigen::Vector3d planar_axis_c = Eigen::Vector3d::Zero();
  /// Normal of the previous frame (key frame), zero vector when none.
  Eigen::Vector3d previous_normal_k = Eigen::Vector3d::Zero();
};

/// Picks the physical solution: every key ray in `key_rays` (inliers, unit) in
/// front of the plane (`nk · Xs* > 0`) in the key view and in the current view,
/// then the most consistent with planar motion (rotation axis along
/// `planar_axis_c`, translation orthogonal to it), then the closest normal to the
/// previous one. nullopt when no solution passes visibility.
std::optional<HomographySolution> selectHomographySolution(
    const std::vector<HomographySolution>& solutions, const std::vector<Eigen::Vector3d>& key_rays,
    const std::vector<Eigen::Vector3d>& cur_rays, const SolutionSelectionOptions& options = {});

}  // namespace vmnav
