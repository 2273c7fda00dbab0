// The prediction carried through a relocalization stop on a synthetic memory:
// the taught pose between key images of one path, the prediction moved by the
// odometry and expressed in another key image's frame, never across paths.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vmnav/core/error.h"
#include "vmnav/navigate/carried_prediction.h"
#include "vmnav/navigate/dead_reckoning.h"

using namespace vmnav;

namespace {

/// P0: 5 key images 0.3 m apart, turning left 0.2 rad at each after the second;
/// P1: 2 key images.
struct Fixture {
  VisualMemory memory;
  std::vector<int> p0, p1;
  Fixture() {
    std::vector<KeyImage> a(5), b(2);
    for (int i = 1; i < 5; ++i) a[i].odo_from_previous = {0.3, 0.0, i >= 2 ? 0.2 : 0.0};
    b[1].odo_from_previous = {0.2, 0.0, 0.0};
    p0 = memory.path(memory.addPath("P0", a)).key_ids;
    p1 = memory.path(memory.addPath("P1", b)).key_ids;
  }
};

Odometry odo(double x, double y, double yaw) { return {0.0, {x, y, yaw}}; }

}  // namespace

TEST(CarriedPrediction, TaughtPoseChainsTheOdometryEitherWay) {
  Fixture f;
  double length = 0.0;
  const std::optional<PlanarPose> p02 = taughtPoseBetween(f.memory, f.p0[0], f.p0[2], &length);
  ASSERT_TRUE(p02);
  const PlanarPose expect = compose(PlanarPose{0.3, 0.0, 0.0}, PlanarPose{0.3, 0.0, 0.2});
  EXPECT_NEAR(p02->x, expect.x, 1e-12);
  EXPECT_NEAR(p02->y, expect.y, 1e-12);
  EXPECT_NEAR(p02->yaw, 0.2, 1e-12);
  EXPECT_NEAR(length, 0.6, 1e-12);
  // Backwards: the inverse; to itself: the identity.
  const std::optional<PlanarPose> p20 = taughtPoseBetween(f.memory, f.p0[2], f.p0[0], &length);
  ASSERT_TRUE(p20);
  const PlanarPose id = compose(*p02, *p20);
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
  EXPECT_NEAR(length, 0.6, 1e-12);
  const std::optional<PlanarPose> self = taughtPoseBetween(f.memory, f.p0[3], f.p0[3], &length);
  ASSERT_TRUE(self);
  EXPECT_EQ(self->x, 0.0);
  EXPECT_EQ(length, 0.0);
  // Across paths: nothing links them.
  EXPECT_FALSE(taughtPoseBetween(f.memory, f.p0[1], f.p1[0]));
  EXPECT_THROW(taughtPoseBetween(f.memory, f.p0[1], 999), InputError);
}

// Over seeded random predictions and odometry: the carried prediction, seen
// from any key image of the path, is the same robot pose: composed with that key
// image's taught pose it gives the kept one moved by the odometry.
TEST(CarriedPrediction, TheSameRobotPoseFromEveryKeyImageOfThePath) {
  Fixture f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5), o(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    CarriedPrediction c;
    EXPECT_FALSE(c.in(f.memory, f.p0[0], odo(0, 0, 0)));
    const PlanarState kept{u(rng), u(rng), u(rng)};
    const Odometry at = odo(o(rng), o(rng), o(rng));
    const int from = f.p0[trial % 5];
    c.keep(from, kept, at, 0.25);
    ASSERT_TRUE(c.valid());
    // The robot moved on a little since (creeping to a stop).
    const PlanarPose moved{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    const Odometry now{1.0, compose(at.oPr, moved)};
    const PlanarPose truth = compose(PlanarPose{kept.s, kept.y, kept.theta}, moved);  // in `from`'s frame
    for (int to : f.p0) {
      double travel = 0.0;
      const std::optional<PlanarState> s = c.in(f.memory, to, now, &travel);
      ASSERT_TRUE(s);
      const PlanarPose back = compose(*taughtPoseBetween(f.memory, from, to), PlanarPose{s->s, s->y, s->theta});
      EXPECT_NEAR(back.x, truth.x, 1e-9);
      EXPECT_NEAR(back.y, truth.y, 1e-9);
      EXPECT_NEAR(wrapAngle(back.yaw - truth.yaw), 0.0, 1e-9);
      EXPECT_NEAR(travel, 0.25 + std::hypot(moved.x, moved.y), 1e-12);
    }
    EXPECT_FALSE(c.in(f.memory, f.p1[1], now));
    c.clear();
    EXPECT_FALSE(c.in(f.memory, from, now));
  }
}

TEST(DeadReckoning, CarryKeepsTheTravelAndCountsTheAgeFromItsTime) {
  DeadReckoningOptions o;
  o.max_distance = 0.5;
  DeadReckoning dr(o);
  dr.carry({-0.4, 0.05, 0.1}, odo(1.0, 2.0, 0.0), 0.3, 10.0);
  EXPECT_TRUE(dr.valid());
  EXPECT_TRUE(dr.canSteer());
  EXPECT_EQ(dr.odometry().oPr.x, 1.0);
  EXPECT_NEAR(dr.travel(), 0.3, 1e-12);
  dr.propagate(odo(1.25, 2.0, 0.0));  // 0.25 m more: over the 0.5 m
  EXPECT_NEAR(dr.travel(), 0.55, 1e-12);
  EXPECT_FALSE(dr.canSteer());
  EXPECT_TRUE(dr.valid());
  EXPECT_FALSE(dr.expire(10.9, 1.0));
  EXPECT_TRUE(dr.expire(11.1, 1.0));
  EXPECT_FALSE(dr.valid());
}
