#pragma once
/// @file
/// Planar-motion epipolar refinement: the heading change and the direction of
/// travel between two views of a robot moving on the floor, from every
/// correspondence (any depth), not only those on one plane.
///
/// A homography fitted to one distant plane confuses a lateral translation `y`
/// with a rotation `y / d` (both shift the plane's image uniformly to first
/// order). Points at other depths (side walls, floor, boxes) separate them: under
/// planar motion the key ray `a_k`, the camera displacement `p` and the current
/// ray rotated into the key axes `Rz(theta) a_c` are coplanar,
///   `e = (a_k × Rz(theta) a_c) · p̂ = 0`,  `p̂ = (cos phi, sin phi, 0)`,
/// with rays expressed in "level" axes (the robot's axes, at the camera centre).
/// Two unknowns (theta, phi); the length of `p` is not observable here.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace vmnav {

/// Options of refinePlanarEpipolar().
struct PlanarEpipolarOptions {
  /// Cauchy loss scale on the coplanarity residual `e` (dimensionless, about
  /// radians for unit rays); residuals beyond 3 scales count as outliers.
  double residual_scale = 0.002;
  int max_iterations = 15;   ///< Gauss–Newton iterations (>= 1)
  /// Pairs whose rays are closer than this are ignored: they carry no
  /// information on the direction of travel (rad).
  double min_parallax = 0.002;
  /// At least this many inlier pairs for a result (>= 3).
  int min_inliers = 20;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Result of refinePlanarEpipolar().
struct PlanarEpipolarResult {
  bool ok = false;      ///< converged with enough inliers
  double theta = 0.0;   ///< yaw of the current view relative to the key view (rad)
  double phi = 0.0;     ///< azimuth of the camera displacement in the key level axes (rad)
  int inliers = 0;      ///< pairs within 3 residual scales at the solution
  double rms = 0.0;     ///< RMS residual of the inliers (dimensionless)
  /// Standard deviations of theta and phi (rad) at the solution: the inliers'
  /// normal equations, each residual's standard deviation taken as
  /// `residual_scale`. Large when the pairs constrain the motion poorly (all in
  /// one direction, or at one depth).
  double theta_sigma = 0.0;
  double phi_sigma = 0.0;   ///< see theta_sigma (rad)
  std::string reason;   ///< why not ok
};

/// Refines (theta, phi) from `theta0`, `phi0` on the pairs `key_level[i] ↔
/// cur_level[i]` (unit rays in level axes: robot orientation, camera centre) by
/// robust Gauss–Newton. Non-finite rays are skipped. Throws InputError when the
/// two lists differ in size or the options are bad.
PlanarEpipolarResult refinePlanarEpipolar(const std::vector<Eigen::Vector3d>& key_level,
                                          const std::vector<Eigen::Vector3d>& cur_level, double theta0,
                                          double phi0, const PlanarEpipolarOptions& options = {});

/// The coplanarity residual of one pair for (theta, phi) (dimensionless).
double planarEpipolarResidual(const Eigen::Vector3d& key_level, const Eigen::Vector3d& cur_level, double theta,
                              double phi);

}  // namespace vmnav
