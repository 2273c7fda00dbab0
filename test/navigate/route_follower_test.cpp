// The route follower on a synthetic memory: targets, the taught arc, the
// switch rules and the odometric progress check.

#include <gtest/gtest.h>

#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/navigate/route_follower.h"

using namespace vmnav;

namespace {

/// Two paths: P0 of 4 key images 0.6 m apart, the last two in a left turn of
/// 0.4 rad each; P1 of 2. The route runs over P0 then P1.
struct Fixture {
  VisualMemory memory;
  Route route;
  Fixture() {
    std::vector<KeyImage> a(4), b(2);
    for (int i = 1; i < 4; ++i) a[i].odo_from_previous = {0.6, 0.0, i >= 2 ? 0.4 : 0.0};
    b[1].odo_from_previous = {0.2, 0.0, 0.0};
    const int pa = memory.addPath("P0", a);
    const int pb = memory.addPath("P1", b);
    for (int i = 0; i < 4; ++i) route.steps.push_back({memory.path(pa).key_ids[i], pa, i});
    for (int i = 0; i < 2; ++i) route.steps.push_back({memory.path(pb).key_ids[i], pb, i});
    route.found = true;
  }
};

Odometry odo(double x, double y = 0.0) { return {0.0, {x, y, 0.0}}; }

}  // namespace

TEST(RouteFollower, TargetsAndWhatTheTaughtOdometrySays) {
  Fixture f;
  RouteFollower r(f.memory);
  r.setRoute(f.route);
  r.setTarget(0);
  EXPECT_EQ(r.targetKey(), f.route.steps[0].key_id);
  EXPECT_EQ(r.taughtDistance(), 0.0);
  EXPECT_EQ(r.switchDistance(), 0.25);  // no previous key image
  r.setTarget(1);
  EXPECT_NEAR(r.taughtDistance(), 0.6, 1e-12);
  EXPECT_EQ(r.curvature(), 0.0);  // straight
  r.setTarget(2);
  EXPECT_NEAR(r.curvature(), 2.0 * std::sin(0.2) / 0.6, 1e-12);  // the arc through both key poses
  EXPECT_TRUE(r.linkedToPrevious(3));
  EXPECT_FALSE(r.linkedToPrevious(4));  // another path: no taught odometry between them
  EXPECT_FALSE(r.linkedToPrevious(0));
  const PlanarPose next = r.nextInTarget();
  EXPECT_NEAR(next.x, 0.6, 1e-12);
  EXPECT_NEAR(next.yaw, 0.4, 1e-12);
  r.setTarget(5);
  EXPECT_TRUE(r.finalTarget());
  EXPECT_NEAR(r.switchDistance(), 0.1, 1e-12);  // at most half the 0.2 m from the previous one
}

TEST(RouteFollower, WithoutTaughtCurvatureEveryTargetIsAStraightLine) {
  Fixture f;
  RouteFollowerOptions o;
  o.follow_taught_curvature = false;
  RouteFollower r(f.memory, o);
  r.setRoute(f.route);
  r.setTarget(2);
  EXPECT_EQ(r.curvature(), 0.0);
}

TEST(RouteFollower, LongitudinalSwitchingAtTheSwitchDistance) {
  Fixture f;
  RouteFollower r(f.memory);
  r.setRoute(f.route);
  r.setTarget(1);
  EXPECT_FALSE(r.reaches({-0.26, 0.0, 0.0}));
  EXPECT_TRUE(r.reaches({-0.24, 0.3, 0.5}));  // whatever y and theta
  EXPECT_TRUE(r.reaches({0.5, 0.0, 0.0}));    // passed
}

TEST(RouteFollower, WholeStateSwitchingNeedsTheWholeStateSmall) {
  Fixture f;
  RouteFollowerOptions o;
  o.switch_rule = SwitchRule::kWholeState;
  o.heading_length = 0.3;
  RouteFollower r(f.memory, o);
  r.setRoute(f.route);
  r.setTarget(1);
  EXPECT_TRUE(r.reaches({-0.2, 0.0, 0.0}));
  EXPECT_FALSE(r.reaches({-0.2, 0.2, 0.0}));   // |(s, y)| = 0.28 m
  EXPECT_FALSE(r.reaches({-0.1, 0.0, 0.8}));   // 0.3 m/rad x 0.8 rad
  EXPECT_TRUE(r.reaches({0.1, 0.05, 0.1}));
  EXPECT_FALSE(r.reaches({0.5, 0.0, 0.0}));    // passed too far
}

TEST(RouteFollower, ProgressCheckRefusesTooEarlySwitches) {
  Fixture f;
  RouteFollower r(f.memory);  // half the taught distance
  r.setRoute(f.route);
  r.setTarget(1);
  r.startTravel(odo(1.0));
  EXPECT_NEAR(r.tooEarlyTravel(odo(1.2)), 0.2, 1e-12);  // 0.2 m of 0.6 m
  EXPECT_LT(r.tooEarlyTravel(odo(1.31)), 0.0);          // more than 0.3 m
  r.setTarget(4);  // first key image of another path: no taught distance to check
  EXPECT_LT(r.tooEarlyTravel(odo(1.0)), 0.0);
  RouteFollowerOptions o;
  o.min_progress_fraction = 0.0;
  RouteFollower off(f.memory, o);
  off.setRoute(f.route);
  off.setTarget(1);
  off.startTravel(odo(1.0));
  EXPECT_LT(off.tooEarlyTravel(odo(1.0)), 0.0);
}

TEST(RouteFollower, OdometricProgressForTheBaseline) {
  Fixture f;
  RouteFollower r(f.memory);
  r.setRoute(f.route);
  r.setTarget(1);
  r.startTravel(odo(0.0, 0.0));
  EXPECT_FALSE(r.reachedByOdometry(odo(0.3)));
  EXPECT_TRUE(r.reachedByOdometry(odo(0.36)));  // 0.6 - 0.25
  EXPECT_NEAR(r.travelled(odo(0.3, 0.4)), 0.5, 1e-12);
}

TEST(RouteFollower, RejectsBadOptions) {
  RouteFollowerOptions o;
  o.switch_distance = 2.5;
  o.min_progress_fraction = 1.5;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("switch_distance = 2.5"), std::string::npos) << m;
    EXPECT_NE(m.find("min_progress_fraction = 1.5"), std::string::npos) << m;
  }
}
