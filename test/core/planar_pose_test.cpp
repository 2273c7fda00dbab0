// Planar pose algebra: group identities over seeded random poses, and the
// angle wrap.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vmnav/core/planar_pose.h"

using namespace vmnav;

namespace {

PlanarPose randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> xy(-5.0, 5.0), yaw(-M_PI, M_PI);
  return {xy(rng), xy(rng), yaw(rng)};
}

void expectNear(const PlanarPose& a, const PlanarPose& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(std::remainder(a.yaw - b.yaw, 2 * M_PI), 0.0, tol);
}

}  // namespace

TEST(PlanarPose, WrapPiKeepsAnglesInRangeAndWrapsWholeTurns) {
  EXPECT_EQ(wrapPi(0.3), 0.3);  // bit for bit
  EXPECT_EQ(wrapPi(M_PI), M_PI);
  EXPECT_NEAR(wrapPi(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrapPi(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrapPi(-7.0), -7.0 + 2 * M_PI, 1e-12);
  EXPECT_TRUE(std::isnan(wrapPi(std::nan(""))));
  EXPECT_TRUE(std::isinf(wrapPi(INFINITY)));  // returns, does not loop
}

TEST(PlanarPose, ComposeWithInverseIsIdentity) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const PlanarPose a = randomPose(rng);
    expectNear(compose(a, inverse(a)), {});
    expectNear(compose(inverse(a), a), {});
    expectNear(inverse(inverse(a)), a);
  }
}

TEST(PlanarPose, ComposeIsAssociativeAndBetweenUndoesIt) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const PlanarPose a = randomPose(rng), b = randomPose(rng), c = randomPose(rng);
    expectNear(compose(compose(a, b), c), compose(a, compose(b, c)), 1e-11);
    expectNear(between(a, compose(a, b)), b, 1e-11);
  }
}

TEST(PlanarPose, ComposeMovesAlongTheHeading) {
  // A robot at (1, 2) heading +90 deg that drives 1 m forward ends at (1, 3).
  const PlanarPose p = compose({1.0, 2.0, M_PI / 2}, {1.0, 0.0, 0.0});
  expectNear(p, {1.0, 3.0, M_PI / 2});
  // The frame of a key image 1 m ahead, seen from the robot: the robot is 1 m behind it.
  expectNear(inverse({1.0, 0.0, 0.0}), {-1.0, 0.0, 0.0});
}
