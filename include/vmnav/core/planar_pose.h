#pragma once
/// @file
/// Planar pose algebra on the floor (docs/design.md §2.1): poses (x, y, yaw) of
/// one frame in another, their composition and inverse.

namespace vmnav {

/// The pose of frame b in frame a on the floor (z up): origin of b in a and the
/// heading of x_b from x_a, counter-clockwise. Read `aPb`.
struct PlanarPose {
  double x = 0.0;    ///< (m)
  double y = 0.0;    ///< (m)
  double yaw = 0.0;  ///< (rad)
};

/// `angle` wrapped to (-pi, pi] by whole turns added or taken away (rad); an
/// angle already in range is returned unchanged, bit for bit.
double wrapPi(double angle);

/// `aPc = aPb * bPc`: the pose `bPc` expressed in frame a (yaw wrapped by wrapPi).
PlanarPose compose(const PlanarPose& aPb, const PlanarPose& bPc);

/// `bPa` from `aPb` (yaw wrapped by wrapPi).
PlanarPose inverse(const PlanarPose& aPb);

/// `bPc = inverse(aPb) * aPc`: where c is seen from b.
PlanarPose between(const PlanarPose& aPb, const PlanarPose& aPc);

}  // namespace vmnav
