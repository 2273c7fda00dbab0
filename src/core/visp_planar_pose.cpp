#include "vmnav/core/visp_planar_pose.h"

#include <cmath>

namespace vmnav {

PlanarPose toPlanarPose(const vpHomogeneousMatrix& aMb) {
  PlanarPose p;
  p.x = aMb[0][3];
  p.y = aMb[1][3];
  p.yaw = std::atan2(aMb[1][0], aMb[0][0]);
  return p;
}

}  // namespace vmnav
