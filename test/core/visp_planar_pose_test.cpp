// The planar pose of a ViSP 3D pose: a pose on the floor comes back as it was
// built, a tilted or lifted pose loses its tilt and height, and every result is
// bit for bit the former copies' (the planar state's and the simulator's).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <visp3/core/vpRxyzVector.h>

#include "vmnav/core/visp_planar_pose.h"

using namespace vmnav;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// A 3D pose with translation (x, y, z) (m) and rotation Rxyz(rx, ry, yaw) (rad).
vpHomogeneousMatrix pose(double x, double y, double z, double rx, double ry, double yaw) {
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z), vpRotationMatrix(vpRxyzVector(rx, ry, yaw)));
}

}  // namespace

TEST(VispPlanarPose, FloorPoseComesBack) {
  const PlanarPose p = toPlanarPose(pose(1.5, -2.0, 0.0, 0.0, 0.0, 0.7));
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.yaw, 0.7, 1e-15);
  EXPECT_NEAR(toPlanarPose(pose(0, 0, 0, 0, 0, M_PI)).yaw, M_PI, 1e-15);  // in (-pi, pi]
}

TEST(VispPlanarPose, HeightAndSmallTiltAreDropped) {
  const PlanarPose p = toPlanarPose(pose(0.3, 0.4, 1.2, 0.05, -0.03, -1.0));
  EXPECT_DOUBLE_EQ(p.x, 0.3);
  EXPECT_DOUBLE_EQ(p.y, 0.4);
  EXPECT_NEAR(p.yaw, -1.0, 1e-2);
}

TEST(VispPlanarPose, IsTheFormerFormulaBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xyz(-20.0, 20.0), tilt(-0.5, 0.5), yaw(-4.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const vpHomogeneousMatrix m = pose(xyz(rng), xyz(rng), xyz(rng), tilt(rng), tilt(rng), yaw(rng));
    const PlanarPose p = toPlanarPose(m);
    EXPECT_TRUE(sameBits(p.x, m[0][3]));
    EXPECT_TRUE(sameBits(p.y, m[1][3]));
    EXPECT_TRUE(sameBits(p.yaw, std::atan2(m[1][0], m[0][0])));
  }
}
