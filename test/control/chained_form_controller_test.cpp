#include "vmnav/control/chained_form_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "vmnav/control/unicycle.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.02;  // s
/// Convergence bounds of the issue.
constexpr double kMaxLateral = 1e-3;           // m
constexpr double kMaxHeading = 0.05 * kDeg;    // rad
/// With critical damping, y(s) = (y0 + (y0/L + tan(theta0)) s) exp(-s/L): from
/// y0 = 0.5 m, theta0 = 30 deg, |y| < 1 mm and |theta| < 0.05 deg hold after
/// 10 L (at 6 L the linear response is still 17 mm / 0.8 deg).
constexpr double kConvergenceTravel = 10.0;    // in units of L
/// With the scale of y wrong by a factor k, the effective gain is k Kp: for
/// k = 0.5 the slow root is (1 - sqrt(0.5)) / L, hence the longer travel.
constexpr double kScaledConvergenceTravel = 30.0;
/// The last speed before the final stop: min_speed plus one step of the profile.
constexpr double kFinalSpeedFactor = 1.05;

/// Drives the kinematic robot along the x axis of the target frame (target far
/// ahead, not final) and returns the pose after `travel` metres.
struct FollowRun {
  PlanarPose pose;
  double travelled = 0.0;
  double max_abs_omega = 0.0;
  bool any_stop = false;
};

FollowRun follow(const ChainedFormControllerOptions& o, double y0, double theta0, double travel, double scale = 1.0) {
  ChainedFormController c(o);
  FollowRun r;
  r.pose = PlanarPose{-50.0, y0, theta0};
  while (r.travelled < travel) {
    // Measured state: y and s scaled (wrong dk), theta exact.
    const PlanarState st{scale * r.pose.x, scale * r.pose.y, r.pose.yaw};
    const ControlOutput out = c.compute(st, false, kDt);
    r.any_stop = r.any_stop || out.stopped;
    r.max_abs_omega = std::max(r.max_abs_omega, std::abs(out.command.omega));
    r.pose = integrateUnicycle(r.pose, out.command, kDt);
    r.travelled += out.command.v * kDt;
    if (out.command.v == 0.0 && r.travelled > 0.0) break;
  }
  return r;
}

TEST(ChainedFormController, GainsFromConvergenceDistance) {
  ChainedFormControllerOptions o;
  o.convergence_distance = 2.0;
  const ChainedFormController c(o);
  EXPECT_DOUBLE_EQ(c.kp(), 0.25);
  EXPECT_DOUBLE_EQ(c.kd(), 1.0);
}

TEST(ChainedFormController, SetConvergenceDistanceKeepsTheSpeed) {
  ChainedFormControllerOptions o;
  ChainedFormController c(o);
  for (int i = 0; i < 100; ++i) c.compute({-5.0, 0.1, 0.0}, false, 0.1);  // at cruise speed
  ASSERT_DOUBLE_EQ(c.lastSpeed(), o.speed);
  c.setConvergenceDistance(0.5);
  EXPECT_DOUBLE_EQ(c.kp(), 4.0);
  EXPECT_DOUBLE_EQ(c.kd(), 4.0);
  EXPECT_DOUBLE_EQ(c.options().convergence_distance, 0.5);
  // No stop and no new acceleration from rest: the next command is at cruise speed.
  const ControlOutput out = c.compute({-5.0, 0.1, 0.0}, false, 0.1);
  EXPECT_DOUBLE_EQ(out.command.v, o.speed);
  EXPECT_NEAR(out.command.omega, -o.speed * 4.0 * 0.1, 1e-12);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(c.setConvergenceDistance(bad), InputError) << bad;
  }
  EXPECT_DOUBLE_EQ(c.kp(), 4.0);  // unchanged by the rejected values
}

TEST(ChainedFormController, LawMatchesEquationFour) {
  ChainedFormControllerOptions o;
  o.max_accel = 1e3;  // reach the nominal speed in one step
  o.max_omega = 10.0;
  ChainedFormController c(o);
  const double y = 0.3, th = -0.4;
  const ControlOutput out = c.compute({-5.0, y, th}, false, 0.1);
  const double v = o.speed;
  const double expected = -v * std::pow(std::cos(th), 3) * c.kp() * y -
                          std::abs(v * std::pow(std::cos(th), 3)) * c.kd() * std::tan(th);
  EXPECT_DOUBLE_EQ(out.command.v, v);
  EXPECT_NEAR(out.command.omega, expected, 1e-15);
  EXPECT_FALSE(out.saturated);
}

TEST(ChainedFormController, ConvergesFromOffsets) {
  ChainedFormControllerOptions o;
  const double L = o.convergence_distance;
  double worst_y = 0.0, worst_th = 0.0;
  for (double y0 : {-0.5, -0.25, 0.0, 0.25, 0.5}) {
    for (double th0_deg : {-30.0, -15.0, 0.0, 15.0, 30.0}) {
      const FollowRun r = follow(o, y0, th0_deg * kDeg, kConvergenceTravel * L);
      EXPECT_FALSE(r.any_stop);
      EXPECT_LT(std::abs(r.pose.y), kMaxLateral) << "y0 " << y0 << " theta0 " << th0_deg;
      EXPECT_LT(std::abs(r.pose.yaw), kMaxHeading) << "y0 " << y0 << " theta0 " << th0_deg;
      EXPECT_LE(r.max_abs_omega, o.max_omega);
      worst_y = std::max(worst_y, std::abs(r.pose.y));
      worst_th = std::max(worst_th, std::abs(r.pose.yaw));
    }
  }
  std::printf("after %.0f L: worst |y| %.2e m, |theta| %.2e deg\n", kConvergenceTravel, worst_y, worst_th / kDeg);
}

TEST(ChainedFormController, FollowsTheLinearChainedResponse) {
  // Unsaturated, the closed loop in s is a2'' + Kd a2' + Kp a2 = 0: y(s) is known.
  ChainedFormControllerOptions o;
  o.max_accel = 1e3;
  o.speed = 0.1;
  const double L = o.convergence_distance;
  const double y0 = 0.2, th0 = 10 * kDeg;
  ChainedFormController c(o);
  PlanarPose p{-50.0, y0, th0};
  const double s0 = p.x;
  double max_dev = 0.0;
  for (int i = 0; i < 20000 && p.x - s0 < 5 * L; ++i) {
    const ControlOutput out = c.compute({p.x, p.y, p.yaw}, false, 0.002);
    p = integrateUnicycle(p, out.command, 0.002);
    const double s = p.x - s0;
    const double expected = (y0 + (y0 / L + std::tan(th0)) * s) * std::exp(-s / L);
    max_dev = std::max(max_dev, std::abs(p.y - expected));
  }
  EXPECT_LT(max_dev, 2e-4);  // discretization of the 2 ms steps only
}

TEST(ChainedFormController, ConvergesWithWrongScale) {
  ChainedFormControllerOptions o;
  const double L = o.convergence_distance;
  for (double scale : {0.5, 1.5}) {
    for (double y0 : {-0.5, 0.5}) {
      for (double th0_deg : {-30.0, 30.0}) {
        const FollowRun r = follow(o, y0, th0_deg * kDeg, kScaledConvergenceTravel * L, scale);
        EXPECT_LT(std::abs(r.pose.y), kMaxLateral) << "scale " << scale << " y0 " << y0 << " th0 " << th0_deg;
        EXPECT_LT(std::abs(r.pose.yaw), kMaxHeading) << "scale " << scale << " y0 " << y0 << " th0 " << th0_deg;
      }
    }
  }
}

TEST(ChainedFormController, RecoversFromLargeHeading) {
  // Beyond the chained form's domain the robot turns back and then converges.
  ChainedFormControllerOptions o;
  for (double th0_deg : {-150.0, 100.0, 179.0}) {
    const FollowRun r = follow(o, 0.3, th0_deg * kDeg, 20.0);
    EXPECT_LT(std::abs(r.pose.y), 1e-2) << th0_deg;
    EXPECT_LT(std::abs(r.pose.yaw), 1.0 * kDeg) << th0_deg;
  }
}

TEST(ChainedFormController, StopsPreciselyOnTheFinalKeyImage) {
  ChainedFormControllerOptions o;
  ChainedFormController c(o);
  PlanarPose p{-3.0, 0.1, 5 * kDeg};  // target at the origin
  bool reached = false;
  double prev_v = 0.0, t = 0.0;
  double v_at_decel_start = -1.0, last_v = 0.0;
  for (int i = 0; i < 100000 && !reached; ++i) {
    const ControlOutput out = c.compute({p.x, p.y, p.yaw}, true, kDt);
    if (out.goal_reached) {
      reached = true;
      EXPECT_TRUE(out.stopped);
      EXPECT_EQ(out.command.v, 0.0);
      EXPECT_EQ(out.command.omega, 0.0);
      EXPECT_LE(prev_v, kFinalSpeedFactor * o.min_speed);  // slowed down before stopping
      last_v = prev_v;
      break;
    }
    EXPECT_LE(std::abs(out.command.v - prev_v), o.max_accel * kDt + 1e-12);
    if (-p.x < o.decel_distance) {
      if (v_at_decel_start < 0.0) v_at_decel_start = out.command.v;
      EXPECT_LE(out.command.v, prev_v + 1e-12);  // monotone deceleration
      EXPECT_GE(out.command.v, o.min_speed - 1e-12);
    }
    prev_v = out.command.v;
    p = integrateUnicycle(p, out.command, kDt);
    t += kDt;
  }
  ASSERT_TRUE(reached);
  EXPECT_NEAR(v_at_decel_start, o.speed, 0.01);
  // Stopped within the tolerance (at most one step beyond it).
  EXPECT_GE(p.x, -o.stop_tolerance - 1e-12);
  EXPECT_LE(p.x, -o.stop_tolerance + last_v * kDt + 1e-9);
  std::printf("stopped at s = %.4f m after %.1f s\n", p.x, t);
  // Once there, it stays stopped; beyond it too.
  EXPECT_TRUE(c.compute({p.x, p.y, p.yaw}, true, kDt).goal_reached);
  EXPECT_TRUE(c.compute({0.3, 0.0, 0.0}, true, kDt).goal_reached);
}

TEST(ChainedFormController, ProfileSpeed) {
  ChainedFormControllerOptions o;
  ChainedFormController c(o);
  EXPECT_DOUBLE_EQ(c.profileSpeed(10.0), o.speed);
  EXPECT_DOUBLE_EQ(c.profileSpeed(o.decel_distance), o.speed);
  EXPECT_NEAR(c.profileSpeed(o.stop_tolerance), o.min_speed, 1e-15);
  EXPECT_NEAR(c.profileSpeed(0.0), o.min_speed, 1e-15);
  // Constant deceleration: v^2 linear in the distance.
  const double d1 = 0.2, d2 = 0.4;
  const double a1 = (o.speed * o.speed - std::pow(c.profileSpeed(d1), 2)) / (o.decel_distance - d1);
  const double a2 = (o.speed * o.speed - std::pow(c.profileSpeed(d2), 2)) / (o.decel_distance - d2);
  EXPECT_NEAR(a1, a2, 1e-12);
}

TEST(ChainedFormController, NonFiniteInputsStop) {
  ChainedFormController c;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const PlanarState bad[] = {{nan, 0, 0}, {0, nan, 0}, {0, 0, nan}, {-inf, 0, 0}, {0, inf, 0}, {0, 0, -inf}};
  for (const PlanarState& st : bad) {
    for (bool final_target : {false, true}) {
      c.compute({-5.0, 0.0, 0.0}, false, kDt);  // moving
      const ControlOutput out = c.compute(st, final_target, kDt);
      EXPECT_TRUE(out.stopped);
      EXPECT_FALSE(out.goal_reached);
      EXPECT_EQ(out.command.v, 0.0);
      EXPECT_EQ(out.command.omega, 0.0);
      EXPECT_NE(out.reason.find("non-finite"), std::string::npos) << out.reason;
      EXPECT_EQ(c.lastSpeed(), 0.0);
    }
  }
  for (double dt : {nan, -0.1, inf}) {
    const ControlOutput out = c.compute({-5.0, 0.0, 0.0}, false, dt);
    EXPECT_TRUE(out.stopped);
    EXPECT_NE(out.reason.find("dt"), std::string::npos) << out.reason;
  }
}

TEST(ChainedFormController, OutputsAlwaysWithinLimits) {
  // Property test over seeded random states, time steps and options.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto wild = [&](double scale) {
    const double r = u(rng);
    if (r < 0.02) return std::numeric_limits<double>::quiet_NaN();
    if (r < 0.04) return std::numeric_limits<double>::infinity() * (u(rng) < 0.5 ? -1 : 1);
    if (r < 0.06) return 1e300 * (u(rng) < 0.5 ? -1 : 1);
    return scale * (2.0 * u(rng) - 1.0);
  };
  for (int trial = 0; trial < 50; ++trial) {
    ChainedFormControllerOptions o;
    o.convergence_distance = 0.2 + 3.0 * u(rng);
    o.speed = 0.05 + u(rng);
    o.max_omega = 0.1 + 2.0 * u(rng);
    o.max_accel = 0.05 + u(rng);
    o.decel_distance = 2.0 * u(rng);
    o.min_speed = o.speed * (0.01 + 0.5 * u(rng));
    ChainedFormController c(o);
    double prev_v = 0.0;
    for (int step = 0; step < 400; ++step) {
      const PlanarState st{wild(5.0), wild(2.0), wild(4.0)};
      const double dt = u(rng) < 0.02 ? wild(1.0) : 0.2 * u(rng);
      const ControlOutput out = c.compute(st, u(rng) < 0.3, dt);
      ASSERT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.omega));
      EXPECT_GE(out.command.v, 0.0);
      EXPECT_LE(out.command.v, o.speed + 1e-12);
      EXPECT_LE(std::abs(out.command.omega), o.max_omega + 1e-12);
      if (out.stopped) {
        EXPECT_EQ(out.command.v, 0.0);
        EXPECT_EQ(out.command.omega, 0.0);
        EXPECT_FALSE(out.reason.empty());
      } else {
        EXPECT_LE(std::abs(out.command.v - prev_v), o.max_accel * dt + 1e-12);
      }
      prev_v = out.command.v;
    }
  }
}

TEST(ChainedFormController, ReverseRegulatesOntoThePoseBehind) {
  // Backwards, law (4) with the damping on |V| is still the critically damped
  // y'' + Kd y' + Kp y = 0 in the distance driven: from seeded random offsets the
  // robot backs onto the pose behind it with y and theta reduced, never moving
  // forward, and stops on it.
  ChainedFormControllerOptions o;
  o.convergence_distance = 0.3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ys(-0.2, 0.2), ths(-15 * kDeg, 15 * kDeg);
  for (int trial = 0; trial < 20; ++trial) {
    ChainedFormController c(o);
    // Target pose at the origin, the robot 1 m ahead of it, facing +x.
    PlanarPose p{1.0, ys(rng), ths(rng)};
    const double y0 = std::abs(p.y);
    bool reached = false;
    double prev_v = 0.0;
    for (int i = 0; i < 5000 && !reached; ++i) {
      const ControlOutput out = c.computeReverse({p.x, p.y, p.yaw}, kDt);
      if (out.goal_reached) {
        reached = true;
        EXPECT_EQ(out.command.v, 0.0);
        break;
      }
      ASSERT_LE(out.command.v, 0.0);
      EXPECT_GE(out.command.v, -o.reverse_speed - 1e-12);
      EXPECT_LE(std::abs(out.command.v - prev_v), o.max_accel * kDt + 1e-12);
      EXPECT_LE(std::abs(out.command.omega), o.max_omega);
      prev_v = out.command.v;
      p = integrateUnicycle(p, out.command, kDt);
    }
    ASSERT_TRUE(reached) << "trial " << trial;
    EXPECT_LE(p.x, o.stop_tolerance + 1e-9);
    EXPECT_GE(p.x, -0.01);
    // Over 1 m with L = 0.3 m the response decays below (1 + 1/L) e^(-1/L) ~ 0.15
    // of the offset (plus the heading's contribution).
    EXPECT_LT(std::abs(p.y), 0.2 * y0 + 0.02) << "trial " << trial << " y0 " << y0;
    EXPECT_LT(std::abs(p.yaw), 6 * kDeg) << "trial " << trial;
  }
  // Already on or behind the pose: a stop.
  ChainedFormController c(o);
  EXPECT_TRUE(c.computeReverse({0.0, 0.05, 0.0}, kDt).goal_reached);
  EXPECT_TRUE(c.computeReverse({-0.3, 0.0, 0.0}, kDt).goal_reached);
  const ControlOutput bad = c.computeReverse({std::nan(""), 0.0, 0.0}, kDt);
  EXPECT_TRUE(bad.stopped);
  EXPECT_FALSE(bad.goal_reached);
}

TEST(ChainedFormController, OptionsValidationNamesEveryBadField) {
  ChainedFormControllerOptions o;
  EXPECT_NO_THROW(o.validate());
  o.convergence_distance = 0.0;
  o.speed = -0.2;
  o.max_omega = std::nan("");
  o.max_accel = 0.0;
  o.decel_distance = -1.0;
  o.min_speed = 5.0;
  o.stop_tolerance = -0.01;
  o.reverse_speed = 0.0;
  try {
    ChainedFormController c(o);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* f : {"convergence_distance", "speed", "max_omega", "max_accel", "decel_distance", "min_speed",
                          "stop_tolerance", "reverse_speed", "-0.2", "nan", "-0.01"})
      EXPECT_NE(m.find(f), std::string::npos) << f << " in: " << m;
  }
}

TEST(Unicycle, ExactArcs) {
  // A full circle returns to the start.
  PlanarPose p{1.0, 2.0, 0.3};
  const VelocityCommand cmd{0.5, 0.25};
  const double period = 2 * M_PI / cmd.omega;
  PlanarPose q = p;
  for (int i = 0; i < 100; ++i) q = integrateUnicycle(q, cmd, period / 100);
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.y, p.y, 1e-12);
  EXPECT_NEAR(std::remainder(q.yaw - p.yaw, 2 * M_PI), 0.0, 1e-12);
  // One step equals many small steps (exact integration).
  const PlanarPose a = integrateUnicycle(p, cmd, 2.0);
  PlanarPose b = p;
  for (int i = 0; i < 1000; ++i) b = integrateUnicycle(b, cmd, 0.002);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  // Half a turn on radius v/omega = 2 m: displaced by the diameter.
  const PlanarPose h = integrateUnicycle(PlanarPose{0, 0, 0}, cmd, M_PI / cmd.omega);
  EXPECT_NEAR(h.x, 0.0, 1e-12);
  EXPECT_NEAR(h.y, 4.0, 1e-12);
  EXPECT_NEAR(std::abs(h.yaw), M_PI, 1e-12);
  // Straight line.
  const PlanarPose s = integrateUnicycle(PlanarPose{0, 0, M_PI / 2}, {1.0, 0.0}, 3.0);
  EXPECT_NEAR(s.x, 0.0, 1e-12);
  EXPECT_NEAR(s.y, 3.0, 1e-12);
}

}  // namespace
}  // namespace vmnav
