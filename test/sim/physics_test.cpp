// ODE robot: commanded lines and arcs give the expected ground-truth motion, the
// robot stops against walls, odometry drifts as configured.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/sim_image_source.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

CameraRig rig() { return loadCameraRig("perspective"); }

/// Drives `cmd` for `duration` seconds at 30 Hz command updates.
void drive(Simulator& sim, const VelocityCommand& cmd, double duration) {
  const int n = static_cast<int>(std::lround(duration * 30));
  for (int i = 0; i < n; ++i) {
    sim.setCommand(cmd);
    sim.advance(1.0 / 30);
  }
}

TEST(Physics, RobotRestsOnItsWheelsAtTheSpawnPose) {
  const World w = test::plainRoom();
  Simulator sim(w, rig());
  sim.advance(1.0);
  const Pose2D p = sim.groundTruthPose();
  EXPECT_NEAR(p.x, w.spawn.x, 2e-3);
  EXPECT_NEAR(p.y, w.spawn.y, 2e-3);
  EXPECT_NEAR(p.yaw, w.spawn.yaw, 2e-3);
  EXPECT_NEAR(sim.wMr()[2][3], 0.0, 2e-3);  // origin on the floor
  // wMc = wMr * rMc.
  const vpHomogeneousMatrix d = sim.wMc() * (sim.wMr() * sim.rig().rMc).inverse();
  EXPECT_NEAR(d.getTranslationVector().frobeniusNorm(), 0.0, 1e-12);
  EXPECT_FALSE(sim.collided());
  EXPECT_NEAR(sim.time(), 1.0, 1e-9);
}

TEST(Physics, StraightLineOverFiveMetres) {
  World w = test::plainRoom();
  w.spawn = {1.0, 3.0, 0.0};
  Simulator sim(w, rig());
  drive(sim, {0.2, 0.0}, 25.0);
  drive(sim, {0.0, 0.0}, 1.0);
  const Pose2D p = sim.groundTruthPose();
  const double travelled = p.x - 1.0;
  EXPECT_NEAR(travelled, 5.0, 0.02 * 5.0);
  EXPECT_NEAR(p.y, 3.0, 0.02);
  EXPECT_NEAR(p.yaw, 0.0, 0.01);
  EXPECT_FALSE(sim.collided());
}

TEST(Physics, ConstantCurvatureArcsOverFiveMetres) {
  for (const double radius : {1.0, -1.2}) {  // circles that stay inside the room
    World w = test::plainRoom();
    w.spawn = {5.0, 3.0, 0.0};
    Simulator sim(w, rig());
    const double v = 0.2, omega = v / radius, T = 5.0 / v;
    drive(sim, {v, omega}, T);
    const Pose2D p = sim.groundTruthPose();
    // Expected pose on the circle after 5 m of arc.
    const double phi = omega * T;
    const double ex = 5.0 + radius * std::sin(phi), ey = 3.0 + radius * (1 - std::cos(phi));
    EXPECT_LT(std::hypot(p.x - ex, p.y - ey), 0.02 * 5.0) << "radius " << radius;
    EXPECT_NEAR(std::remainder(p.yaw - phi, 2 * M_PI), 0.0, 0.02 * std::abs(phi)) << "radius " << radius;
    // The robot stays on a circle of the commanded radius.
    const double cx = 5.0, cy = 3.0 + radius;
    EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), std::abs(radius), 0.02 * std::abs(radius));
  }
}

TEST(Physics, StopsAgainstAWallInsteadOfPassingThrough) {
  World w = test::plainRoom();
  w.spawn = {8.0, 3.0, 0.0};  // 1.95 m from the east wall's face (x = 9.95)
  Simulator sim(w, rig());
  drive(sim, {0.4, 0.0}, 12.0);  // would travel 4.8 m
  const Pose2D p = sim.groundTruthPose();
  EXPECT_TRUE(sim.collided());
  // The chassis front (0.225 - 0.05 = 0.175 m ahead of the axle) is at the wall.
  EXPECT_LT(p.x, 9.95 - 0.15);
  EXPECT_GT(p.x, 9.95 - 0.3);
  EXPECT_NEAR(sim.wMr()[2][3], 0.0, 0.05);  // still on the floor
}

TEST(Physics, OdometryDriftIsSmallByDefaultAndFollowsConfiguredErrors) {
  World w = test::plainRoom();
  {
    w.spawn = {3.0, 1.5, 0.0};
    Simulator sim(w, rig());
    drive(sim, {0.2, 0.08}, 25.0);  // 5 m of a 2.5 m radius arc
    const Odometry o = sim.odometry();
    const Pose2D p = sim.groundTruthPose();
    EXPECT_FALSE(sim.collided());
    // Odometry starts at 0 in the reset frame (here aligned with the world's axes).
    const double gx = p.x - 3.0, gy = p.y - 1.5;
    const double err = std::hypot(o.oPr.x - gx, o.oPr.y - gy);
    EXPECT_GT(err, 0.0);              // it is integrated, not copied
    EXPECT_LT(err, 0.01 * 5.0);       // but accurate without errors
    EXPECT_NEAR(o.timestamp, sim.time(), 1e-9);
  }
  w.spawn = {1.0, 3.0, 0.0};
  {
    Simulator::Options opt;
    opt.robot.odometry_radius_error_left = -0.01;
    opt.robot.odometry_radius_error_right = 0.01;
    Simulator sim(w, rig(), opt);
    drive(sim, {0.2, 0.0}, 25.0);
    const Odometry o = sim.odometry();
    // Straight line, but odometry believes it turned: 5 m * 2 % / axle track.
    const double expected = 5.0 * 0.02 / opt.robot.axle_track;
    EXPECT_NEAR(o.oPr.yaw, expected, 0.1 * expected);
    EXPECT_NEAR(sim.groundTruthPose().yaw, 0.0, 0.01);
  }
  {
    Simulator::Options opt;
    opt.robot.odometry_radius_error_left = opt.robot.odometry_radius_error_right = 0.03;
    Simulator sim(w, rig(), opt);
    drive(sim, {0.2, 0.0}, 25.0);
    const double travelled = sim.groundTruthPose().x - 1.0;
    EXPECT_NEAR(sim.odometry().oPr.x, 1.03 * travelled, 0.005);
  }
}

TEST(Physics, WheelSlipMakesOdometryOverCount) {
  World w = test::plainRoom();
  w.spawn = {1.0, 3.0, 0.0};
  Simulator::Options opt;
  opt.robot.wheel_slip = 0.01;
  opt.robot.wheel_friction = 0.3;
  Simulator sim(w, rig(), opt);
  // Hard accelerations and stops make the wheels slip.
  for (int k = 0; k < 5; ++k) {
    drive(sim, {0.8, 0.0}, 1.0);
    drive(sim, {0.0, 0.0}, 0.5);
  }
  const double travelled = sim.groundTruthPose().x - 1.0;
  EXPECT_GT(travelled, 1.0);
  EXPECT_GT(std::abs(sim.odometry().oPr.x - travelled), 0.005);
}

TEST(Physics, CommandsAreClippedAndNonFiniteIgnored) {
  const World w = test::plainRoom();
  Simulator sim(w, rig());
  sim.setCommand({100.0, -100.0});
  EXPECT_DOUBLE_EQ(sim.command().v, sim.options().robot.max_speed);
  EXPECT_DOUBLE_EQ(sim.command().omega, -sim.options().robot.max_omega);
  sim.setCommand({std::nan(""), std::numeric_limits<double>::infinity()});
  EXPECT_EQ(sim.command().v, 0.0);
  EXPECT_EQ(sim.command().omega, 0.0);
}

TEST(Physics, ImageSourceAndDriveInterfaces) {
  const World w = test::plainRoom();
  Simulator sim(w, rig());
  SimImageSource source(sim, 0.5);
  SimDrive drive(sim);
  drive.send({0.2, 0.0});
  int n = 0;
  double last_t = 0;
  while (auto f = source.next()) {
    EXPECT_EQ(f->index, n);
    EXPECT_GT(f->timestamp, last_t);
    EXPECT_EQ(f->image.type(), CV_8UC1);
    last_t = f->timestamp;
    ++n;
  }
  EXPECT_EQ(n, 15);  // 0.5 s at 30 Hz
  EXPECT_NEAR(last_t, 0.5, 1e-9);
  EXPECT_GT(drive.odometry().oPr.x, 0.05);
}

TEST(Physics, BadOptionsAreRejected) {
  const World w = test::plainRoom();
  Simulator::Options o;
  o.physics_step = -1;
  EXPECT_THROW(Simulator sim(w, rig(), o), InputError);
  o = Simulator::Options();
  o.robot.wheel_radius = std::nan("");
  EXPECT_THROW(Simulator sim(w, rig(), o), InputError);
  o = Simulator::Options();
  o.effects.drop_probability = 2;
  EXPECT_THROW(Simulator sim(w, rig(), o), InputError);
}

}  // namespace
}  // namespace vmnav
