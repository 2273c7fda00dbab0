#include "vmnav/core/planar_pose.h"

#include <cmath>

namespace vmnav {

double wrapPi(double angle) {
  if (!std::isfinite(angle)) return angle;
  while (angle > M_PI) angle -= 2 * M_PI;
  while (angle <= -M_PI) angle += 2 * M_PI;
  return angle;
}

PlanarPose compose(const PlanarPose& aPb, const PlanarPose& bPc) {
  const double c = std::cos(aPb.yaw), s = std::sin(aPb.yaw);
  return {aPb.x + c * bPc.x - s * bPc.y, aPb.y + s * bPc.x + c * bPc.y, wrapPi(aPb.yaw + bPc.yaw)};
}

PlanarPose inverse(const PlanarPose& aPb) {
  const double c = std::cos(aPb.yaw), s = std::sin(aPb.yaw);
  return {-c * aPb.x - s * aPb.y, s * aPb.x - c * aPb.y, wrapPi(-aPb.yaw)};
}

PlanarPose between(const PlanarPose& aPb, const PlanarPose& aPc) { return compose(inverse(aPb), aPc); }

}  // namespace vmnav
