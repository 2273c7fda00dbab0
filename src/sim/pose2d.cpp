#include "vmnav/sim/pose2d.h"

#include <cmath>

namespace vmnav {

vpHomogeneousMatrix toHomogeneous(const Pose2D& wPr) {
  return vpHomogeneousMatrix(vpTranslationVector(wPr.x, wPr.y, 0.0),
                             vpRotationMatrix(vpRxyzVector(0.0, 0.0, wPr.yaw)));
}

Pose2D toPose2D(const vpHomogeneousMatrix& wMr) {
  Pose2D p;
  p.x = wMr[0][3];
  p.y = wMr[1][3];
  p.yaw = std::atan2(wMr[1][0], wMr[0][0]);
  return p;
}

double simWrapAngle(double angle) {
  double a = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace vmnav
