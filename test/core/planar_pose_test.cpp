// Planar pose algebra: group identities over seeded random poses, and the
// angle wrap; both bit for bit against the code they replaced.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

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

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The wraps and the odometry motion vmnav had before planar_pose.h held the one
// of each (the oracles of the tests below).
double formerLoopWrap(double a) {  // compose(), inverse(), the state estimator
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}
double formerUnicycleWrap(double a) {  // integrateUnicycle()
  a = std::remainder(a, 2.0 * 3.14159265358979323846);
  return a <= -3.14159265358979323846 ? a + 2.0 * 3.14159265358979323846 : a;
}
PlanarPose formerOdometryDelta(const PlanarPose& a, const PlanarPose& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.yaw - a.yaw, 2.0 * M_PI)};
}

}  // namespace

TEST(PlanarPose, WrapAngleKeepsAnglesInRangeAndWrapsWholeTurns) {
  EXPECT_EQ(wrapAngle(0.3), 0.3);  // bit for bit
  EXPECT_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrapAngle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * M_PI, 1e-12);
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
  EXPECT_TRUE(std::isinf(wrapAngle(INFINITY)));  // returns, does not loop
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

TEST(PlanarPose, WrapAngleIsBitIdenticalToTheWrapsItReplaced) {
  // Within four turns the loop's subtractions are exact (Sterbenz), so the loop,
  // the unicycle's remainder and wrapAngle agree to the bit, but for the sign of
  // zero at a negative whole number of turns (the loop gives +0, the remainder
  // -0). The bare remainder (junctions, gates, laws, floor motion, odometry)
  // gives -pi where wrapAngle gives pi, and agrees everywhere else.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> turns(-4 * M_PI, 4 * M_PI), small(-1e-3, 1e-3);
  std::vector<double> angles = {0.0, -0.0, M_PI, -M_PI, 3 * M_PI, -3 * M_PI, 2 * M_PI, -2 * M_PI, 4 * M_PI,
                                std::nextafter(M_PI, 4.0), std::nextafter(-M_PI, -4.0), 1e-300};
  for (int i = 0; i < 100000; ++i) angles.push_back(i % 4 ? turns(rng) : small(rng));
  for (double a : angles) {
    const double w = wrapAngle(a);
    if (w == 0.0) {
      ASSERT_EQ(formerLoopWrap(a), 0.0) << a;
    } else {
      ASSERT_TRUE(sameBits(w, formerLoopWrap(a))) << a;
    }
    ASSERT_TRUE(sameBits(w, formerUnicycleWrap(a))) << a;
    const double r = std::remainder(a, 2 * M_PI);
    ASSERT_TRUE(r == -M_PI ? w == M_PI : sameBits(w, r)) << a;
    ASSERT_TRUE(w > -M_PI && w <= M_PI) << a;
  }
}

TEST(PlanarPose, BetweenIsTheFormerOdometryMotionBitForBit) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 20000; ++i) {
    const PlanarPose a = randomPose(rng), b = randomPose(rng);
    const PlanarPose d = between(a, b), f = formerOdometryDelta(a, b);
    ASSERT_TRUE(sameBits(d.x, f.x));
    ASSERT_TRUE(sameBits(d.y, f.y));
    ASSERT_TRUE(f.yaw == -M_PI ? d.yaw == M_PI : sameBits(d.yaw, f.yaw));
  }
}
