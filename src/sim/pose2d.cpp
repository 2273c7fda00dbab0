#include "vmnav/sim/pose2d.h"

#include <cmath>

#include "vmnav/core/visp_planar_pose.h"

namespace vmnav {

vpHomogeneousMatrix toHomogeneous(const Pose2D& wPr) {
  return vpHomogeneousMatrix(vpTranslationVector(wPr.x, wPr.y, 0.0),
                             vpRotationMatrix(vpRxyzVector(0.0, 0.0, wPr.yaw)));
}

Pose2D toPose2D(const vpHomogeneousMatrix& wMr) { return toPlanarPose(wMr); }

double simWrapAngle(double angle) {
  double a = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace vmnav
