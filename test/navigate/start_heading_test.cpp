// The localizer's heading at the start of a route, carried by odometry
// (docs/design.md §2.10.15): the carried heading follows the wheels' yaw, the
// turn and gate decisions, and bad options.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vmnav/core/error.h"
#include "vmnav/navigate/start_heading.h"

using namespace vmnav;

namespace {
Odometry odometryAt(double x, double y, double yaw) { return Odometry{0.0, PlanarPose{x, y, yaw}}; }
}  // namespace

TEST(StartHeading, TheCarriedHeadingFollowsTheWheelsYaw) {
  // Property over seeded random draws: the robot's yaw in the key frame is the
  // measured heading plus the odometric yaw turned since, wrapped to (-pi, pi].
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-5.0, 5.0), turn(-7.0, 7.0);
  StartHeading h;
  for (int i = 0; i < 200; ++i) {
    const double heading = angle(rng), yaw0 = angle(rng), turned = turn(rng);
    const Odometry at = odometryAt(pos(rng), pos(rng), yaw0);
    h.measured(heading, at);
    ASSERT_TRUE(h.valid());
    EXPECT_NEAR(h.carried(at), wrapAngle(heading), 1e-12);
    const double c = h.carried(odometryAt(pos(rng), pos(rng), wrapAngle(yaw0 + turned)));
    EXPECT_NEAR(std::remainder(c - (heading + turned), 2 * M_PI), 0.0, 1e-9) << i;
    EXPECT_GT(c, -M_PI - 1e-12);
    EXPECT_LE(c, M_PI + 1e-12);
  }
}

// (The gate on the first estimates, heading against estimate, is the estimate
// gate's: estimate_gate_test, "heading prior".)
TEST(StartHeading, TurnsWhenLarge) {
  StartHeading h;  // turn above 0.5 rad, gap 0.3 rad
  EXPECT_FALSE(h.valid());
  EXPECT_FALSE(h.needsTurn(odometryAt(0, 0, 0)));
  h.measured(2.8, odometryAt(1.0, 2.0, 0.3));
  EXPECT_TRUE(h.needsTurn(odometryAt(1.0, 2.0, 0.3)));
  // Turning clockwise by 2.5 rad brings the robot to 0.3 rad off the key image.
  const Odometry turned = odometryAt(1.0, 2.0, 0.3 - 2.5);
  EXPECT_NEAR(h.carried(turned), 0.3, 1e-12);
  EXPECT_FALSE(h.needsTurn(turned));
  h.clear();
  EXPECT_FALSE(h.valid());
  EXPECT_FALSE(h.needsTurn(odometryAt(1.0, 2.0, 0.3)));
}

TEST(StartHeading, SwitchedOffOrUnmeasurableItIsNeverValid) {
  StartHeadingOptions off;
  off.enabled = false;
  StartHeading h(off);
  h.measured(2.0, odometryAt(0, 0, 0));
  EXPECT_FALSE(h.valid());
  StartHeading nan;
  nan.measured(std::nan(""), odometryAt(0, 0, 0));
  EXPECT_FALSE(nan.valid());
  StartHeadingOptions no_turn;  // a robot that cannot turn in place: the gate only
  no_turn.turn_threshold = 0.0;
  StartHeading g(no_turn);
  g.measured(3.0, odometryAt(0, 0, 0));
  EXPECT_FALSE(g.needsTurn(odometryAt(0, 0, 0)));
  EXPECT_TRUE(g.valid());  // its heading still gates the first estimates
  EXPECT_NEAR(g.carried(odometryAt(0, 0, 0)), 3.0, 1e-12);
}

TEST(StartHeading, BadOptionsAreNamed) {
  StartHeadingOptions o;
  o.turn_threshold = -1.0;
  o.turn_timeout = std::nan("");
  o.max_gap = 0.0;
  try {
    StartHeading h(o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("turn_threshold"), std::string::npos) << what;
    EXPECT_NE(what.find("turn_timeout"), std::string::npos) << what;
    EXPECT_NE(what.find("max_gap"), std::string::npos) << what;
  }
  StartHeadingOptions t;
  t.turn_tolerance = 0.6;  // above the threshold: the turn would never start and end consistently
  EXPECT_THROW(StartHeading{t}, InputError);
}
