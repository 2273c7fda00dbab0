#pragma once
/// @file
/// The planar pose of a ViSP 3D pose: what a pose on the floor keeps of a 3D
/// pose (the robot's, or a camera's carried to the robot frame) when the motion
/// is planar, z up (docs/design.md §2.1).

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/core/planar_pose.h"

namespace vmnav {

/// The planar part of the 3D pose `aMb`: the x and y of its translation (the
/// unit of the pose, m in vmnav) and the heading of x_b projected on the floor
/// of a, `atan2(R(1,0), R(0,0))` (rad, in (-pi, pi]). The z translation and any
/// tilt are dropped; the rotation is not re-orthonormalized.
PlanarPose toPlanarPose(const vpHomogeneousMatrix& aMb);

}  // namespace vmnav
