#pragma once
/// @file
/// The robot state `(s, y, theta)` relative to a key image, from a homography.

#include <Eigen/Core>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/geometry/homography_decomposition.h"

namespace vmnav {

/// State of the current robot frame in the key robot frame (paper eq. 1):
/// `s` longitudinal coordinate along the key heading (negative: behind the key
/// pose), `y` lateral deviation from the line Γ through the key pose (left
/// positive), `theta` heading relative to the key heading (counter-clockwise).
struct PlanarState {
  double s = 0.0;      ///< (m)
  double y = 0.0;      ///< (m)
  double theta = 0.0;  ///< (rad), in (-pi, pi]
};

/// Result of estimatePlanarState().
struct PlanarStateEstimate {
  bool ok = false;
  PlanarState state;            ///< metric, scaled by dk
  HomographySolution solution;  ///< the decomposition solution used
  vpHomogeneousMatrix rkMrc;    ///< current robot pose in the key robot frame (translation in m)
  /// planarMotionError() of the solution used about the robot's z axis
  /// (dimensionless; near 0 when the motion is planar as assumed).
  double planar_error = 0.0;
  std::string reason;           ///< why not ok
};

/// Options of estimatePlanarState().
struct PlanarStateOptions {
  vpHomogeneousMatrix rMc;       ///< hand-eye transform (camera in robot frame)
  double dk = 1.0;               ///< distance of the plane to the key camera (m), > 0
  Eigen::Vector3d previous_normal_k = Eigen::Vector3d::Zero();  ///< for solution continuity
  /// Tolerances of the solution choice; its `planar_axis_c` and
  /// `previous_normal_k` are overwritten from `rMc` and `previous_normal_k`.
  SolutionSelectionOptions selection;
  /// Throws InputError on non-finite or non-positive dk, a non-rotation or
  /// non-finite rMc, or a non-finite previous normal.
  void validate() const;
};

/// `s = x`, `y = y`, `theta = yaw` of a robot pose in the key robot frame.
PlanarState planarStateFromPose(const vpHomogeneousMatrix& rkMrc);

/// Decomposes `cHk`, selects the physical solution with the inlier rays (the
/// robot's z axis as planar-motion axis), and returns the planar state: `rkMrc = (rMc * cMk * rMc^-1)^-1` with the translation
/// multiplied by `dk`; `s = x`, `y = y`, `theta = yaw` of `rkMrc`.
PlanarStateEstimate estimatePlanarState(const Eigen::Matrix3d& cHk,
                                        const std::vector<Eigen::Vector3d>& key_rays,
                                        const std::vector<Eigen::Vector3d>& cur_rays,
                                        const PlanarStateOptions& options);

/// The Euclidean homography `cHk` of the plane (`nk`, `dk`, in the key camera frame)
/// seen from the current camera, for a robot displacement `rkMrc` and hand-eye
/// `rMc`: used by tests and by the simulator's checks. Throws InputError when
/// `dk` is not finite and positive.
Eigen::Matrix3d homographyFromMotion(const vpHomogeneousMatrix& rkMrc, const vpHomogeneousMatrix& rMc,
                                     const Eigen::Vector3d& nk, double dk);

}  // namespace vmnav
