// The steering laws behind one interface: law (4) on the line, the taught arc,
// the retreat, the bearing baseline and the in-place turn.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "vmnav/control/bearing_law.h"
#include "vmnav/control/chained_form_law.h"
#include "vmnav/control/in_place_turn.h"
#include "vmnav/control/taught_arc_law.h"
#include "vmnav/core/error.h"

using namespace vmnav;

namespace {
SteeringInput input(double s, double y, double theta, double dt = 1.0 / 30) {
  SteeringInput in;
  in.state = {s, y, theta};
  in.dt = dt;
  return in;
}
}  // namespace

TEST(SteeringLaws, EveryLawBehindTheInterfaceGivesFiniteBoundedCommands) {
  ChainedFormControllerOptions c;
  std::vector<std::unique_ptr<SteeringLaw>> laws;
  laws.push_back(std::make_unique<ChainedFormLaw>(c));
  laws.push_back(std::make_unique<TaughtArcLaw>(c));
  laws.push_back(std::make_unique<RetreatLaw>(c, 0.5));
  laws.push_back(std::make_unique<BearingLaw>(c, BearingControllerOptions{}));
  laws.push_back(std::make_unique<InPlaceTurn>());
  for (auto& law : laws) {
    for (double y : {-3.0, -0.2, 0.0, 0.4}) {
      for (double th : {-3.0, -0.5, 0.0, 1.2}) {
        SteeringInput in = input(-1.0, y, th);
        in.curvature = 0.8;
        in.bearing = th;
        in.bearing_ok = true;
        in.remaining = 1.0;
        const ControlOutput out = law->steer(in);
        EXPECT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.omega)) << law->name();
        EXPECT_LE(std::abs(out.command.omega), c.max_omega + 1e-12) << law->name();
      }
    }
    law->reset();
    EXPECT_FALSE(law->name().empty());
  }
}

TEST(SteeringLaws, ChainedFormLawIsLawFourOnTheLineAndIgnoresCurvature) {
  ChainedFormControllerOptions c;
  c.convergence_distance = 0.3;
  ChainedFormLaw law(c);
  ChainedFormController ref(c);
  SteeringInput in = input(-1.0, 0.1, 0.05);
  in.curvature = 1.0;
  for (int i = 0; i < 20; ++i) {
    const ControlOutput a = law.steer(in), b = ref.compute(in.state, false, in.dt);
    EXPECT_EQ(a.command.v, b.command.v);
    EXPECT_EQ(a.command.omega, b.command.omega);
  }
  // A robot left of the line, heading along it, turns right (omega < 0).
  EXPECT_LT(law.steer(in).command.omega, 0.0);
  EXPECT_EQ(law.progress(), ProgressSource::kVisual);
}

TEST(SteeringLaws, TheConvergenceDistanceOfTheInputChangesTheGains) {
  ChainedFormLaw law;
  SteeringInput in = input(-1.0, 0.1, 0.0);
  in.convergence_distance = 0.15;
  law.steer(in);
  EXPECT_NEAR(law.controller().kp(), 1.0 / (0.15 * 0.15), 1e-9);
  EXPECT_NEAR(law.controller().kd(), 2.0 / 0.15, 1e-9);
}

TEST(SteeringLaws, TaughtArcWithZeroCurvatureIsTheLineAndOnTheArcGoesStraightOn) {
  TaughtArcLaw arc;
  ChainedFormLaw line;
  SteeringInput in = input(-0.8, 0.05, -0.1);
  const ControlOutput a = arc.steer(in), b = line.steer(in);
  EXPECT_EQ(a.command.omega, b.command.omega);
  // On the arc of curvature c that ends at the key pose, tangent to it: only the
  // feedforward v c remains.
  const double c = 0.5, phi = 0.3;  // 0.6 m of arc before the key
  PlanarState on;
  on.s = -std::sin(phi) / c;
  on.y = (1 - std::cos(phi)) / c;
  on.theta = -phi;
  const PlanarState rel = relativeToArc(on, c);
  EXPECT_NEAR(rel.y, 0.0, 1e-12);
  EXPECT_NEAR(rel.theta, 0.0, 1e-12);
  EXPECT_NEAR(rel.s, -phi / c, 1e-12);
  TaughtArcLaw follow;
  SteeringInput in2;
  in2.state = on;
  in2.curvature = c;
  in2.dt = 10.0;  // at cruise speed at once
  const ControlOutput out = follow.steer(in2);
  EXPECT_NEAR(out.command.omega, out.command.v * c, 1e-9);
}

TEST(SteeringLaws, RetreatBacksUpOntoThePoseBehindAndStopsThere) {
  RetreatLaw back(ChainedFormControllerOptions{}, 0.5);
  SteeringInput in = input(-0.01, 0.0, 0.0, 1.0);
  const ControlOutput out = back.steer(in);
  EXPECT_LT(out.command.v, 0.0);
  EXPECT_FALSE(out.goal_reached);
  EXPECT_TRUE(back.steer(input(-0.5, 0.0, 0.0)).goal_reached);
  EXPECT_THROW(RetreatLaw(ChainedFormControllerOptions{}, 0.0), InputError);
}

TEST(SteeringLaws, BearingBaselineSteersOnTheBearingAndStopsOnOdometry) {
  BearingControllerOptions o;
  o.gain = 1.0;
  BearingLaw law(ChainedFormControllerOptions{}, o);
  EXPECT_EQ(law.progress(), ProgressSource::kOdometric);
  SteeringInput in = input(0.0, 0.0, 0.0, 1.0);
  in.remaining = 2.0;
  in.bearing = 0.1;
  in.bearing_ok = true;
  EXPECT_NEAR(law.steer(in).command.omega, 0.1, 1e-12);
  in.bearing_ok = false;
  EXPECT_EQ(law.steer(in).command.omega, 0.0);
  in.final_target = true;
  in.remaining = 0.001;
  const ControlOutput stop = law.steer(in);
  EXPECT_TRUE(stop.goal_reached);
  EXPECT_EQ(stop.command.v, 0.0);
}

TEST(SteeringLaws, InPlaceTurnTurnsTowardsTheHeadingAndSaysWhenAligned) {
  InPlaceTurn turn;  // gain 1.5, 0.02-0.6 rad/s, 0.005 rad
  SteeringInput in;
  in.state.theta = 0.2;
  ControlOutput out = turn.steer(in);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_NEAR(out.command.omega, -0.3, 1e-12);
  EXPECT_FALSE(out.goal_reached);
  in.state.theta = -1.0;
  EXPECT_NEAR(turn.steer(in).command.omega, 0.6, 1e-12);  // saturated
  in.state.theta = 0.004;
  out = turn.steer(in);
  EXPECT_TRUE(out.goal_reached);
  EXPECT_NEAR(out.command.omega, -0.02, 1e-12);  // still turning at the slowest rate
  in.state.theta = std::nan("");
  out = turn.steer(in);
  EXPECT_TRUE(out.stopped);
  EXPECT_EQ(out.command.omega, 0.0);
  InPlaceTurnOptions bad;
  bad.min_omega = 1.0;  // above max_omega
  EXPECT_THROW(InPlaceTurn{bad}, InputError);
}
