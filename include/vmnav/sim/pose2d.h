#pragma once
/// @file
/// The simulator's planar poses of the robot on the floor, and their conversions
/// to and from 3D poses.

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/core/planar_pose.h"

namespace vmnav {

/// Planar pose `wPr` of the robot frame `r` in the world frame `w` (z up):
/// position of the axle midpoint on the floor and heading of the robot's x axis.
/// The simulator's name for PlanarPose (the same type).
using Pose2D = PlanarPose;

/// The 3D pose `wMr` of a planar pose (z = 0, rotation about z_w only).
vpHomogeneousMatrix toHomogeneous(const Pose2D& wPr);

/// The planar part of a 3D pose: translation x, y and the heading of its x axis
/// projected on the floor (rad, in (-pi, pi]).
Pose2D toPose2D(const vpHomogeneousMatrix& wMr);

/// `angle` wrapped to (-pi, pi] (rad) as `fmod(angle + pi, 2 pi) - pi`, which
/// rounds it to the absolute precision of pi (about 4e-16 rad): an angle already
/// in range may come back with other last bits. The simulator's odometry and
/// drivers and the evaluation's ground truth use it, and only they: vmnav's one
/// wrap is wrapAngle (core/planar_pose.h), exact. Kept so that every simulated
/// figure stays the same to the last digit (docs/design.md §4).
double simWrapAngle(double angle);

}  // namespace vmnav
