// The scripted human driver follows each default path forward only, within 5 cm.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim_test_util.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/keyboard_driver.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/scripted_driver.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

struct DriveResult {
  double max_lateral = 0;
  double min_v = 1e9;
  double max_curvature = 0;
  bool finished = false;
  bool collided = false;
  double end_error = 1e9;
};

DriveResult follow(const World& world, const TaughtPath& path, const ScriptedDriver::Options& o) {
  Simulator sim(world, loadCameraRig("perspective"));
  ScriptedDriver driver(path, o);
  sim.reset(driver.startPose());
  DriveResult r;
  const double timeout = pathLength(path) / 0.2 * 1.5 + 10;
  while (!driver.finished(sim.groundTruthPose()) && sim.time() < timeout) {
    const Pose2D p = sim.groundTruthPose();
    r.max_lateral = std::max(r.max_lateral, std::abs(driver.lateralError(p)));
    const VelocityCommand c = driver.command(p, sim.time());
    r.min_v = std::min(r.min_v, c.v);
    if (c.v > 1e-3) r.max_curvature = std::max(r.max_curvature, std::abs(c.omega / c.v));
    sim.setCommand(c);
    sim.advance(1.0 / 30);
    // Never backwards, in the ground truth as well.
    EXPECT_GT(sim.groundTruthSpeed(), -0.01);
  }
  sim.advance(0.5);  // let it settle on the final stop
  r.finished = driver.finished(sim.groundTruthPose());
  r.collided = sim.collided();
  const Pose2D end = pathEndPose(path), p = sim.groundTruthPose();
  r.end_error = std::hypot(p.x - end.x, p.y - end.y);
  return r;
}

TEST(ScriptedDriver, FollowsEveryDefaultPathWithinFiveCentimetres) {
  const World world = test::withPlainTextures(loadWorld("default"));
  for (const auto& path : loadPaths("default")) {
    const DriveResult r = follow(world, path, ScriptedDriver::Options());
    std::printf("%s: %.2f m, max lateral error %.1f mm, end error %.1f mm\n", path.name.c_str(), pathLength(path),
                1000 * r.max_lateral, 1000 * r.end_error);
    EXPECT_TRUE(r.finished) << path.name;
    EXPECT_FALSE(r.collided) << path.name;
    EXPECT_LE(r.max_lateral, 0.05) << path.name;
    EXPECT_GE(r.min_v, 0.0) << path.name;
    EXPECT_LE(r.max_curvature, ScriptedDriver::Options().max_curvature + 1e-9) << path.name;
    EXPECT_LT(r.end_error, 0.03) << path.name;
  }
}

TEST(ScriptedDriver, HumanLikeSteeringNoiseStaysWithinFiveCentimetres) {
  const World world = test::withPlainTextures(loadWorld("default"));
  ScriptedDriver::Options o;
  o.steering_noise = 0.1;
  o.seed = 4;
  const DriveResult r = follow(world, loadPaths("default")[0], o);
  EXPECT_TRUE(r.finished);
  EXPECT_GT(r.max_lateral, 0.002);  // the noise shows
  EXPECT_LE(r.max_lateral, 0.05);
  EXPECT_GE(r.min_v, 0.0);
}

TEST(ScriptedDriver, StartPoseHeadsToTheSecondWaypoint) {
  TaughtPath p;
  p.name = "s";
  p.waypoints = {{1, 1}, {1, 3}};
  const ScriptedDriver d(p);
  EXPECT_NEAR(d.startPose().yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(d.startPose().x, 1.0, 1e-12);
  ScriptedDriver::Options bad;
  bad.max_curvature = -1;
  EXPECT_THROW(ScriptedDriver(p, bad), InputError);
}

TEST(KeyboardDriver, ArrowKeysChangeSpeedAndCurvatureForwardOnly) {
  KeyboardDriver k;
  k.applyKey(65362);  // up
  k.applyKey(65362);
  EXPECT_NEAR(k.command().v, 0.1, 1e-12);
  k.applyKey(65361);  // left
  EXPECT_NEAR(k.command().omega, 0.1 * 0.25, 1e-12);
  for (int i = 0; i < 10; ++i) k.applyKey(65364);  // down, never below 0
  EXPECT_EQ(k.command().v, 0.0);
  k.applyKey(65362);
  k.applyKey(' ');
  EXPECT_EQ(k.command().v, 0.0);
  EXPECT_FALSE(k.quit());
  k.applyKey('q');
  EXPECT_TRUE(k.quit());
}

}  // namespace
}  // namespace vmnav
