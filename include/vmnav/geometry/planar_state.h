#pragma once
/// @file
/// The robot state `(s, y, theta)` relative to a key image, from a homography.

#include <Eigen/Core>
#include <string>
#include <optional>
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
  bool ok = false;              ///< a physical solution was found and the state is valid
  PlanarState state;            ///< metric, scaled by dk
  HomographySolution solution;  ///< the decomposition solution used
  vpHomogeneousMatrix rkMrc;    ///< current robot pose in the key robot frame (translation in m)
  /// planarMotionError() of the selected decomposition solution about the
  /// robot's z axis, before the planar refinement (dimensionless; near 0 when the
  /// motion is planar as assumed, large when the assumption or the estimate fails).
  double planar_error = 0.0;
  std::string reason;           ///< why not ok
};

/// Options of estimatePlanarState().
struct PlanarStateOptions {
  vpHomogeneousMatrix rMc;       ///< hand-eye transform (camera in robot frame)
  /// The key camera in the key robot frame, when another rig took the key image
  /// (mixed cameras, docs/design.md §2.11: a virtual key view, turned to the
  /// current camera's orientation, from the key camera's centre); empty: `rMc`.
  /// Its rotation must be `rMc`'s; only the centres may differ. The planar
  /// refinement then keeps the known height difference of the two centres in
  /// the translation, and the pose is rkMrc = key_rMc kMc rMc^-1.
  std::optional<vpHomogeneousMatrix> key_rMc;
  double dk = 1.0;               ///< distance of the plane to the key camera (m), > 0
  Eigen::Vector3d previous_normal_k = Eigen::Vector3d::Zero();  ///< for solution continuity
  /// Tolerances of the solution choice; its `planar_axis_c` and
  /// `previous_normal_k` are overwritten from `rMc` and `previous_normal_k`.
  SolutionSelectionOptions selection;
  /// Refine the selected solution under the planar-motion model (rotation about
  /// the robot's z axis, translation orthogonal to it: 5 parameters instead of 8)
  /// on the ray pairs, by Gauss–Newton on the angular residual. Much more
  /// accurate when the unconstrained decomposition is ill-conditioned (driving
  /// straight at the plane). Needs `key_rays[i] ↔ cur_rays[i]` pairs.
  bool refine_planar = true;
  /// With `refine_planar`: keep `previous_normal_k` (when non-zero) as the plane
  /// normal instead of refining it. Use it when the key image's normal is known
  /// (e.g. estimated at teach time): driving along the normal makes the yaw and the
  /// normal's azimuth indistinguishable to first order, and a known normal removes
  /// that degeneracy. When no decomposition solution passes the visibility test
  /// (near the identity, where the normals are noise), the refinement then starts
  /// from no motion with that normal.
  bool fix_normal = false;
  /// Throws InputError on non-finite or non-positive dk, a non-rotation or
  /// non-finite rMc, or a non-finite previous normal.
  void validate() const;
};

/// `s = x`, `y = y`, `theta = yaw` of a robot pose in the key robot frame.
PlanarState planarStateFromPose(const vpHomogeneousMatrix& rkMrc);

/// Decomposes `cHk`, selects the physical solution with the inlier rays (the
/// robot's z axis as planar-motion axis; `key_rays[i] ↔ cur_rays[i]` are the
/// inlier pairs), optionally refines it under planar motion, and returns the
/// planar state: `rkMrc = (rMc * cMk * rMc^-1)^-1` with the translation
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
                                     const Eigen::Vector3d& nk, double dk, const vpHomogeneousMatrix& key_rMc);
/// The same with one rig: `key_rMc` = `rMc`.
Eigen::Matrix3d homographyFromMotion(const vpHomogeneousMatrix& rkMrc, const vpHomogeneousMatrix& rMc,
                                     const Eigen::Vector3d& nk, double dk);

/// Result of estimatePlaneFromMotion().
struct PlaneFromMotion {
  bool ok = false;                                ///< the plane was determined
  Eigen::Vector3d nk = Eigen::Vector3d::UnitZ();  ///< unit plane normal in the key camera frame
  double dk = 0.0;                                ///< plane distance to the key camera (m)
  double residual = 0.0;  ///< RMS of `lambda cHk - cRk - ctk m^T` (dimensionless, for a unit-det cHk)
  std::string reason;     ///< why not ok
};

/// The plane (`nk`, `dk`) of a homography when the motion between the two views
/// is known (e.g. from odometry at teach time): solves `lambda cHk = cRk + ctk m^T`
/// linearly for `lambda` and `m = nk / dk`, with `cMk` from `rkMrc` and `rMc`.
/// Gives the metric scale `dk` of docs/design.md §2.3 and a normal that does not
/// suffer from the yaw / normal ambiguity of the decomposition when driving along
/// the normal. Not ok when the translation is below 1 mm or the fit is singular.
PlaneFromMotion estimatePlaneFromMotion(const Eigen::Matrix3d& cHk, const vpHomogeneousMatrix& rkMrc,
                                        const vpHomogeneousMatrix& rMc);

}  // namespace vmnav
