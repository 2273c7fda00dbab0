#include <cmath>

#include "vmnav/core/drive.h"

namespace vmnav {

Eigen::Vector3d odometryDelta(const Odometry& a, const Odometry& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.yaw - a.yaw, 2.0 * M_PI)};
}

}  // namespace vmnav
