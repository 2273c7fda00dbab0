#include "vmnav/control/unicycle.h"

#include <cmath>

namespace vmnav {
namespace {
/// Below this |omega dt| (rad) the arc is integrated with a series expansion.
constexpr double kSmallAngle = 1e-6;
}  // namespace

PlanarPose integrateUnicycle(const PlanarPose& pose, const VelocityCommand& cmd, double dt) {
  PlanarPose out;
  const double dth = cmd.omega * dt;
  const double d = cmd.v * dt;
  if (std::abs(dth) < kSmallAngle) {
    // Midpoint heading: exact to second order in dth.
    const double mid = pose.yaw + 0.5 * dth;
    out.x = pose.x + d * std::cos(mid);
    out.y = pose.y + d * std::sin(mid);
  } else {
    const double r = d / dth;  // radius (m)
    out.x = pose.x + r * (std::sin(pose.yaw + dth) - std::sin(pose.yaw));
    out.y = pose.y - r * (std::cos(pose.yaw + dth) - std::cos(pose.yaw));
  }
  out.yaw = wrapAngle(pose.yaw + dth);
  return out;
}

}  // namespace vmnav
