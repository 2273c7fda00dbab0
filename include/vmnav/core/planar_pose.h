#pragma once
/// @file
/// Planar pose algebra on the floor (docs/design.md §2.1): poses (x, y, yaw) of
/// one frame in another, their composition and inverse, and the one angle wrap.

namespace vmnav {

/// The pose of frame b in frame a on the floor (z up): origin of b in a and the
/// heading of x_b from x_a, counter-clockwise. Read `aPb`. vmnav's one planar
/// pose type: the robot in the world (`wPr`, the simulator's `Pose2D`), in its
/// odometry frame (`Odometry::oPr`), in a key frame (`DeadReckoning`), and the
/// unicycle model's state.
struct PlanarPose {
  double x = 0.0;    ///< (m)
  double y = 0.0;    ///< (m)
  double yaw = 0.0;  ///< (rad)
};

/// `angle` wrapped to (-pi, pi] (rad): the IEEE remainder by 2 pi, which is
/// exact, with -pi taken to pi. An angle already in range comes back unchanged,
/// bit for bit; a non-finite angle comes back as it is.
double wrapAngle(double angle);

/// `aPc = aPb * bPc`: the pose `bPc` expressed in frame a (yaw wrapped by wrapAngle).
PlanarPose compose(const PlanarPose& aPb, const PlanarPose& bPc);

/// `bPa` from `aPb` (yaw wrapped by wrapAngle).
PlanarPose inverse(const PlanarPose& aPb);

/// `bPc = inverse(aPb) * aPc`: where c is seen from b, e.g. the motion between two
/// odometry poses expressed in the robot frame of the first (yaw wrapped by
/// wrapAngle). Computed as the rotation by -yaw_b of `aPc - aPb`, not through
/// inverse() and compose(), which round differently.
PlanarPose between(const PlanarPose& aPb, const PlanarPose& aPc);

}  // namespace vmnav
