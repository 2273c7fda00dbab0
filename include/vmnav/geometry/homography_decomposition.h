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
/// (scale of `cHk` arbitrary, its sign is fixed so that det > 0). Uses
/// `vpHomography::computeDisplacement`; configurations it does not cover (two
/// equal singular values: translation along the normal) go through
/// decomposeHomographyClosedForm(). A pure rotation gives one solution with
/// `ctk_over_d = 0` and `nk = +z` (the normal is then undetermined). Empty when
/// `cHk` is non-finite or singular.
std::vector<HomographySolution> decomposeHomography(const Eigen::Matrix3d& cHk);

/// The same solutions from a closed form on the eigen-decomposition of `H^T H`,
/// without ViSP; handles every degenerate case.
std::vector<HomographySolution> decomposeHomographyClosedForm(const Eigen::Matrix3d& cHk);

/// Options of selectHomographySolution().
struct SolutionSelectionOptions {
  /// Rotation axis expected for planar motion, in the camera frame (the robot's z
  /// axis mapped through rMc). Zero vector: no planar-motion test.
  Eigen::Vector3d planar_axis_c = Eigen::Vector3d::Zero();
  /// Normal of the previous frame (key frame), zero vector when none. Without
  /// one, ties go to the plane facing the key camera (normal closest to the mean
  /// key ray).
  Eigen::Vector3d previous_normal_k = Eigen::Vector3d::Zero();
  /// Fraction of the rays (both views) that may be behind the plane before a
  /// solution fails visibility: tolerates noise on rays grazing the plane.
  double max_behind_fraction = 0.02;
  /// Solutions whose planarMotionError() is within this of the best one are
  /// kept for the continuity test (dimensionless). For a vertical plane under
  /// planar motion both physical candidates are planar: only visibility and
  /// continuity tell them apart.
  double planar_tolerance = 0.05;
  /// Throws InputError naming every bad field (non-finite vectors, fractions out of range).
  void validate() const;
};

/// Distance of a solution to planar motion about `axis_c` (any norm; zero vector:
/// 0): `|R a - a| + |a · t/d|` with `a` the unit axis (dimensionless).
double planarMotionError(const HomographySolution& solution, const Eigen::Vector3d& axis_c);

/// Fraction of the rays (key rays and current rays together, non-finite ones
/// ignored) that lie behind the plane of `solution` in their view. 0 for a pure rotation.
double behindFraction(const HomographySolution& solution, const std::vector<Eigen::Vector3d>& key_rays,
                      const std::vector<Eigen::Vector3d>& cur_rays);

/// Picks the physical solution: every key ray in `key_rays` (inliers, unit) in
/// front of the plane (`nk · Xs* > 0`) in the key view and in the current view
/// (up to `max_behind_fraction`),
/// then the most consistent with planar motion (rotation axis along
/// `planar_axis_c`, translation orthogonal to it), then the closest normal to the
/// previous one. nullopt when no solution passes visibility.
std::optional<HomographySolution> selectHomographySolution(
    const std::vector<HomographySolution>& solutions, const std::vector<Eigen::Vector3d>& key_rays,
    const std::vector<Eigen::Vector3d>& cur_rays, const SolutionSelectionOptions& options = {});

}  // namespace vmnav
