#pragma once
/// @file
/// A planar pose of the robot on the floor, and its conversions.

#include <visp3/core/vpHomogeneousMatrix.h>

namespace vmnav {

/// Planar pose of the robot frame `r` in the world frame `w` (z up): position of
/// the axle midpoint on the floor and heading of the robot's x axis.
struct Pose2D {
  double x = 0.0;    ///< (m)
  double y = 0.0;    ///< (m)
  double yaw = 0.0;  ///< heading of x_r from x_w, counter-clockwise (rad)
};

/// The 3D pose `wMr` of a planar pose (z = 0, rotation about z_w only).
vpHomogeneousMatrix toHomogeneous(const Pose2D& wPr);

/// The planar part of a 3D pose: translation x, y and the heading of its x axis
/// projected on the floor (rad, in (-pi, pi]).
Pose2D toPose2D(const vpHomogeneousMatrix& wMr);

/// Wraps an angle to (-pi, pi] (rad).
double wrapAngle(double angle);

}  // namespace vmnav
