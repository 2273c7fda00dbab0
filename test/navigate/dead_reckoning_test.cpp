// Dead reckoning on synthetic odometry streams: the prediction follows the
// wheels, restarts on an estimate, moves into the next key frame, expires.

#include <gtest/gtest.h>

#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/navigate/dead_reckoning.h"

using namespace vmnav;

namespace {
Odometry odo(double x, double y, double yaw) { return {0.0, {x, y, yaw}}; }
}  // namespace

TEST(DeadReckoning, FollowsTheWheelsFromTheLastEstimate) {
  DeadReckoning dr;
  EXPECT_FALSE(dr.valid());
  EXPECT_FALSE(dr.canSteer());
  dr.propagate(odo(1, 0, 0));  // nothing to move yet
  EXPECT_FALSE(dr.valid());
  // 1 m before the key, 0.1 m left of its axis; the odometry frame is rotated.
  dr.measured({-1.0, 0.1, 0.0}, odo(5.0, 5.0, M_PI / 2), 2.0);
  EXPECT_TRUE(dr.canSteer());
  for (int i = 1; i <= 10; ++i) dr.propagate(odo(5.0, 5.0 + 0.05 * i, M_PI / 2));  // 0.5 m forward
  EXPECT_NEAR(dr.predicted().s, -0.5, 1e-12);
  EXPECT_NEAR(dr.predicted().y, 0.1, 1e-12);
  EXPECT_NEAR(dr.predicted().theta, 0.0, 1e-12);
  EXPECT_NEAR(dr.travel(), 0.5, 1e-12);
  EXPECT_EQ(dr.estimateTime(), 2.0);
}

TEST(DeadReckoning, PredictedAtMovesByTheNewOdometryWithoutChangingThePrediction) {
  DeadReckoning dr;
  dr.measured({-1.0, 0.1, 0.2}, odo(5.0, 5.0, M_PI / 2), 2.0);
  dr.propagate(odo(5.0, 5.1, M_PI / 2));
  const PlanarState before = dr.predicted();
  // The next frame: 0.05 m further and turned 0.1 rad.
  const PlanarState at = dr.predictedAt(odo(5.0, 5.15, M_PI / 2 + 0.1));
  EXPECT_EQ(dr.predicted().s, before.s);  // unchanged
  EXPECT_NEAR(dr.travel(), 0.1, 1e-12);
  DeadReckoning moved = dr;
  moved.propagate(odo(5.0, 5.15, M_PI / 2 + 0.1));
  EXPECT_NEAR(at.s, moved.predicted().s, 1e-12);
  EXPECT_NEAR(at.y, moved.predicted().y, 1e-12);
  EXPECT_NEAR(at.theta, moved.predicted().theta, 1e-12);
  EXPECT_NEAR(at.theta, 0.3, 1e-12);
  EXPECT_GT(at.s, before.s);
}

TEST(DeadReckoning, TurningInPlaceChangesOnlyTheHeading) {
  DeadReckoning dr;
  dr.measured({-0.3, 0.0, 0.0}, odo(0, 0, 0), 0.0);
  dr.propagate(odo(0, 0, 0.2));
  EXPECT_NEAR(dr.predicted().theta, 0.2, 1e-12);
  EXPECT_NEAR(dr.predicted().s, -0.3, 1e-12);
  EXPECT_NEAR(dr.travel(), 0.0, 1e-12);
}

TEST(DeadReckoning, StopsSteeringAfterTheDistanceBound) {
  DeadReckoningOptions o;
  o.max_distance = 0.3;
  DeadReckoning dr(o);
  dr.measured({-1.0, 0.0, 0.0}, odo(0, 0, 0), 0.0);
  dr.propagate(odo(0.2, 0, 0));
  EXPECT_TRUE(dr.canSteer());
  dr.propagate(odo(0.4, 0, 0));
  EXPECT_FALSE(dr.canSteer());
  EXPECT_TRUE(dr.valid());  // still a prior for the estimator and the gates
  o.max_distance = 0.0;     // off: never steers
  DeadReckoning off(o);
  off.measured({-1.0, 0.0, 0.0}, odo(0, 0, 0), 0.0);
  EXPECT_FALSE(off.canSteer());
}

TEST(DeadReckoning, TransferExpressesThePredictionInTheNextKeyFrame) {
  DeadReckoning dr;
  dr.measured({-0.2, 0.05, 0.1}, odo(0, 0, 0), 0.0);
  // The next key image 0.8 m ahead, turned by 0.3 rad.
  dr.transfer({0.8, 0.0, 0.3}, true);
  ASSERT_TRUE(dr.valid());
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double dx = -0.2 - 0.8, dy = 0.05;
  EXPECT_NEAR(dr.predicted().s, c * dx + s * dy, 1e-12);
  EXPECT_NEAR(dr.predicted().y, -s * dx + c * dy, 1e-12);
  EXPECT_NEAR(dr.predicted().theta, 0.1 - 0.3, 1e-12);
  dr.transfer({0.8, 0.0, 0.0}, false);  // not linked by the taught odometry
  EXPECT_FALSE(dr.valid());
}

TEST(DeadReckoning, ExpiresAfterMaxAgeAndRestartKeepsTheOdometry) {
  DeadReckoning dr;
  dr.measured({-1.0, 0.0, 0.0}, odo(0, 0, 0), 10.0);
  EXPECT_FALSE(dr.expire(10.9, 1.0));
  dr.propagate(odo(0.3, 0, 0));
  dr.restart({-0.5, 0.02, 0.0});  // a registration measured otherwise
  EXPECT_EQ(dr.travel(), 0.0);
  dr.propagate(odo(0.4, 0, 0));  // moves on from the odometry of the last call
  EXPECT_NEAR(dr.predicted().s, -0.4, 1e-12);
  EXPECT_TRUE(dr.expire(11.5, 1.0));
  EXPECT_FALSE(dr.valid());
  EXPECT_FALSE(dr.expire(20.0, 1.0));  // nothing left to drop
}

TEST(DeadReckoning, AnEstimateThatTookItsRangeFromThePredictionKeepsItsStateAndTravel) {
  // docs/design.md §2.10.17: an estimate without a plane keeps the prediction
  // alive (its age) but neither its state nor the distance driven restart.
  DeadReckoning dr;
  dr.measured({-1.0, 0.0, 0.0}, odo(0, 0, 0), 1.0);
  for (int i = 1; i <= 20; ++i) {
    dr.propagate(odo(0.05 * i, 0, 0));
    dr.observed(1.0 + 0.5 * i);  // an estimate every frame, half a second apart
  }
  EXPECT_NEAR(dr.predicted().s, 0.0, 1e-12);  // the wheels' 1 m, nothing else
  EXPECT_NEAR(dr.predicted().y, 0.0, 1e-12);
  EXPECT_NEAR(dr.travel(), 1.0, 1e-12);
  EXPECT_FALSE(dr.canSteer());  // 1 m since the last estimate that measured the state
  EXPECT_EQ(dr.estimateTime(), 11.0);
  EXPECT_FALSE(dr.expire(11.9, 1.0));  // young: observed at 11 s
  EXPECT_TRUE(dr.expire(12.1, 1.0));
}

TEST(DeadReckoning, RejectsBadOptions) {
  DeadReckoningOptions o;
  o.max_distance = -1.0;
  EXPECT_THROW(DeadReckoning{o}, InputError);
  o.max_distance = std::nan("");
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_distance = nan"), std::string::npos) << e.what();
  }
}
