#include "vmnav/core/planar_pose.h"

#include <cmath>

namespace vmnav {

double wrapAngle(double angle) {
  if (!std::isfinite(angle)) return angle;
  const double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi], exact
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

PlanarPose compose(const PlanarPose& aPb, const PlanarPose& bPc) {
  const double c = std::cos(aPb.yaw), s = std::sin(aPb.yaw);
  return {aPb.x + c * bPc.x - s * bPc.y, aPb.y + s * bPc.x + c * bPc.y, wrapAngle(aPb.yaw + bPc.yaw)};
}

PlanarPose inverse(const PlanarPose& aPb) {
  const double c = std::cos(aPb.yaw), s = std::sin(aPb.yaw);
  return {-c * aPb.x - s * aPb.y, s * aPb.x - c * aPb.y, wrapAngle(-aPb.yaw)};
}

PlanarPose between(const PlanarPose& aPb, const PlanarPose& aPc) {
  const double c = std::cos(aPb.yaw), s = std::sin(aPb.yaw);
  const double dx = aPc.x - aPb.x, dy = aPc.y - aPb.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(aPc.yaw - aPb.yaw)};
}

}  // namespace vmnav
