// Regaining a view of the goal on synthetic odometry (a perfect unicycle): the
// stages in order, their bounds, the return to the start pose, the prediction
// carried by odometry, when a manoeuvre may start, the options.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vmnav/control/unicycle.h"
#include "vmnav/core/error.h"
#include "vmnav/navigate/regain_view.h"

using namespace vmnav;

namespace {

constexpr double kDt = 1.0 / 30;  // (s)

/// Runs `regain` on a perfect unicycle from `start` until it fails (or
/// `seconds` pass); returns the poses, one per frame.
std::vector<PlanarPose> drive(RegainView& regain, PlanarPose start, double seconds,
                                std::vector<RegainStage>* stages = nullptr) {
  std::vector<PlanarPose> poses{start};
  double t = 0.0;
  PlanarPose p = start;
  for (int i = 0; i < seconds / kDt && !regain.failed(); ++i) {
    const VelocityCommand c = regain.step(Odometry{t, {p.x, p.y, p.yaw}});
    EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.omega));
    EXPECT_LE(std::abs(c.v), regain.options().speed + 1e-12);
    EXPECT_LE(std::abs(c.omega), regain.options().scan_rate + 1e-12);
    if (stages && (stages->empty() || stages->back() != regain.stage())) stages->push_back(regain.stage());
    p = integrateUnicycle(p, c, kDt);
    t += kDt;
    poses.push_back(p);
  }
  return poses;
}

}  // namespace

TEST(RegainView, BacksOffScansBothWaysAndComesBack) {
  RegainView regain;  // 0.3 m back, +-0.3 rad
  const PlanarPose start{2.0, 1.0, 0.4};
  const PlanarState last{-0.01, 0.002, 0.01};
  regain.start(&last, Odometry{0.0, {start.x, start.y, start.yaw}});
  EXPECT_TRUE(regain.hasPrior());
  EXPECT_TRUE(regain.active());
  std::vector<RegainStage> stages;
  const std::vector<PlanarPose> poses = drive(regain, start, 60.0, &stages);
  ASSERT_TRUE(regain.failed());
  const std::vector<RegainStage> expected{RegainStage::kBackOff,   RegainStage::kScanLeft, RegainStage::kScanRight,
                                          RegainStage::kScanBack,  RegainStage::kReturn,   RegainStage::kFailed};
  EXPECT_EQ(stages, expected);
  double farthest = 0.0, max_turn = 0.0;
  for (const PlanarPose& p : poses) {
    farthest = std::max(farthest, std::hypot(p.x - start.x, p.y - start.y));
    max_turn = std::max(max_turn, std::abs(std::remainder(p.yaw - start.yaw, 2 * M_PI)));
    // Backwards only: along the start heading, never ahead of the start.
    EXPECT_LE(std::cos(start.yaw) * (p.x - start.x) + std::sin(start.yaw) * (p.y - start.y), 0.003);
  }
  EXPECT_NEAR(farthest, 0.3, 0.005);
  EXPECT_NEAR(max_turn, 0.3, 0.01);
  const PlanarPose& end = poses.back();
  EXPECT_LT(std::hypot(end.x - start.x, end.y - start.y), 0.003);  // back at the start pose
  EXPECT_LT(std::abs(std::remainder(end.yaw - start.yaw, 2 * M_PI)), 0.01);
  // The prediction followed the odometry from the start state.
  EXPECT_NEAR(regain.predicted().s, -0.01, 0.004);
  EXPECT_NEAR(regain.predicted().y, 0.002, 0.004);
  EXPECT_NE(regain.describe().find("backed off 0.3"), std::string::npos) << regain.describe();
  // A failed manoeuvre commands a stop.
  const VelocityCommand c = regain.step(Odometry{100.0, {end.x, end.y, end.yaw}});
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.omega, 0.0);
}

TEST(RegainView, ThePredictionFollowsTheBackOff) {
  RegainView regain;
  const PlanarState on_goal{0.0, 0.0, 0.0};
  regain.start(&on_goal, Odometry{0.0, {0.0, 0.0, 0.0}});
  PlanarPose p;
  double t = 0.0;
  while (regain.stage() == RegainStage::kBackOff || t == 0.0) {
    const VelocityCommand c = regain.step(Odometry{t, {p.x, p.y, p.yaw}});
    p = integrateUnicycle(p, c, kDt);
    t += kDt;
    ASSERT_LT(t, 20.0);
  }
  EXPECT_NEAR(regain.predicted().s, -0.3, 0.01);  // backed off 0.3 m behind the goal pose
  EXPECT_NEAR(regain.predicted().y, 0.0, 1e-6);
}

TEST(RegainView, WithoutBackOffOnlyScans) {
  RegainViewOptions o;
  o.back_off_distance = 0.0;  // a robot that must not reverse
  RegainView regain(o);
  regain.start(nullptr, Odometry{});  // no prior: the manoeuvre runs on odometry alone
  EXPECT_FALSE(regain.hasPrior());
  std::vector<RegainStage> stages;
  const auto poses = drive(regain, {}, 60.0, &stages);
  const std::vector<RegainStage> expected{RegainStage::kScanLeft, RegainStage::kScanRight, RegainStage::kScanBack,
                                          RegainStage::kFailed};
  EXPECT_EQ(stages, expected);
  for (const PlanarPose& p : poses) EXPECT_LT(std::hypot(p.x, p.y), 1e-9);
}

TEST(RegainView, StartsOnlyNearTheGoalAndWithinItsAttempts) {
  RegainView regain;  // within 0.5 m, 2 attempts
  const PlanarState near{-0.4, 0.1, 0.0}, behind{-0.6, 0.0, 0.0}, aside{0.0, 0.55, 0.0}, bad{std::nan(""), 0.0, 0.0};
  EXPECT_TRUE(regain.mayStart(&near));
  EXPECT_FALSE(regain.mayStart(&behind));
  EXPECT_FALSE(regain.mayStart(&aside));
  EXPECT_FALSE(regain.mayStart(&bad));
  EXPECT_TRUE(regain.mayStart(nullptr));  // no estimate to carry: the caller knows it is on the goal
  regain.start(nullptr, Odometry{});
  regain.stop();
  EXPECT_FALSE(regain.active());
  regain.start(&near, Odometry{});
  EXPECT_EQ(regain.attempts(), 2);
  EXPECT_FALSE(regain.mayStart(nullptr));
  RegainViewOptions off;
  off.enabled = false;
  EXPECT_FALSE(RegainView(off).mayStart(nullptr));
}

TEST(RegainView, ValidationNamesEveryBadField) {
  RegainViewOptions o;
  o.speed = 0.0;
  o.scan_rate = -1.0;
  o.max_attempts = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("speed = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("scan_rate = -1"), std::string::npos) << m;
    EXPECT_NE(m.find("max_attempts = 0"), std::string::npos) << m;
  }
  RegainViewOptions still;
  still.back_off_distance = 0.0;
  still.scan_angle = 0.0;
  EXPECT_THROW(still.validate(), InputError);  // a manoeuvre that does not move
  still.enabled = false;
  EXPECT_NO_THROW(still.validate());
}
