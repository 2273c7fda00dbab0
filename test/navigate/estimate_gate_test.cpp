// The estimate gates on synthetic estimate streams: jumps and disagreement with
// the prediction are rejected, consistent families override within the bound,
// the gates can be switched off.

#include <gtest/gtest.h>

#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/navigate/estimate_gate.h"

using namespace vmnav;

TEST(EstimateGate, AcceptsTheFirstEstimateWithoutPrediction) {
  EstimateGate gate;
  EXPECT_FALSE(gate.hasLast());
  GateContext ctx;
  EXPECT_TRUE(gate.check({-1.0, 0.5, 0.4}, ctx).accepted);
  EXPECT_TRUE(gate.hasLast());
  EXPECT_EQ(gate.last().s, -1.0);
}

TEST(EstimateGate, RejectsAJumpFromThePredictionUntilAFamilyAgrees) {
  EstimateGate gate;  // override after 5, within 1 m
  GateContext ctx;
  const PlanarState pred{-1.0, 0.0, 0.0};
  ctx.prediction = &pred;
  ASSERT_TRUE(gate.check({-1.0, 0.01, 0.0}, ctx).accepted);
  // A consistent offset of 0.4 m in y: a drifted prediction (or a wrong plane).
  for (int i = 0; i < 4; ++i) {
    const GateDecision d = gate.check({-1.0, 0.4, 0.0}, ctx);
    EXPECT_FALSE(d.accepted) << i;
    EXPECT_EQ(d.reason, "jump");
  }
  EXPECT_TRUE(gate.check({-1.0, 0.4, 0.0}, ctx).accepted);  // the 5th member overrides
  EXPECT_NEAR(gate.last().y, 0.4, 1e-12);
}

TEST(EstimateGate, EstimatesThatDisagreeNeverOverride) {
  EstimateGate gate;
  GateContext ctx;
  const PlanarState pred{-1.0, 0.0, 0.0};
  ctx.prediction = &pred;
  ASSERT_TRUE(gate.check(pred, ctx).accepted);
  // Wrong estimates that scatter (0.2 m apart, beyond the 0.15 m jump tolerance)
  // cycle through more families than are kept: none reaches 5 members.
  for (int i = 0; i < 90; ++i) {
    const double y = 0.2 * (1 + i % 9);
    EXPECT_FALSE(gate.check({-1.0, y, 0.0}, ctx).accepted) << i;
  }
}

TEST(EstimateGate, AFamilyFarBeyondTheBoundNeverOverrides) {
  EstimateGate gate;
  GateContext ctx;
  const PlanarState pred{-1.0, 0.0, 0.0};
  ctx.prediction = &pred;
  ASSERT_TRUE(gate.check(pred, ctx).accepted);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(gate.check({-3.5, -2.0, 0.0}, ctx).accepted) << i;
  // Without the bound the same family overrides.
  EstimateGateOptions o;
  o.families.max_override_offset = INFINITY;
  EstimateGate unbounded(o);
  ASSERT_TRUE(unbounded.check(pred, ctx).accepted);
  int accepted_at = -1;
  for (int i = 0; i < 20 && accepted_at < 0; ++i)
    if (unbounded.check({-3.5, -2.0, 0.0}, ctx).accepted) accepted_at = i;
  EXPECT_EQ(accepted_at, 4);
}

TEST(EstimateGate, TheCallersConditionCanForbidTheOverride) {
  EstimateGate gate;
  GateContext ctx;
  const PlanarState pred{-1.0, 0.0, 0.0};
  ctx.prediction = &pred;
  ctx.may_override = false;  // e.g. on the target before the wheels could have got there
  ASSERT_TRUE(gate.check(pred, ctx).accepted);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(gate.check({-0.2, 0.0, 0.0}, ctx).accepted);
}

TEST(EstimateGate, OnANewTargetTheFirstEstimateMustAgreeWithThePrediction) {
  EstimateGate gate;
  const PlanarState pred{-0.8, 0.05, 0.02};
  GateContext ctx;
  ctx.prediction = &pred;
  const GateDecision d = gate.check({-0.3, 0.05, 0.02}, ctx);  // 0.5 m off in s
  EXPECT_FALSE(d.accepted);
  EXPECT_EQ(d.reason, "disagrees with the odometric prediction");
  EXPECT_TRUE(gate.check({-0.75, 0.06, 0.0}, ctx).accepted);  // within 0.3 m and 0.3 rad
  gate.reset();
  EXPECT_FALSE(gate.check({-0.8, 0.05, 0.5}, ctx).accepted);  // theta 0.48 rad off
  gate.reset();
  ctx.prediction_gate = false;  // odometric-progress laws do not use it
  EXPECT_TRUE(gate.check({-0.3, 0.05, 0.02}, ctx).accepted);
}

TEST(EstimateGate, OnTheGoalTheJumpToleranceShrinksWithTheDistance) {
  EstimateGate gate;
  const PlanarState far{-1.0, 0.0, 0.0}, near{-0.05, 0.0, 0.0};
  GateContext ctx;
  ctx.final_target = true;
  ctx.prediction = &far;
  EXPECT_NEAR(gate.jumpTolerance(ctx), 0.11, 1e-12);  // 0.01 + 0.1 * 1.0
  ctx.prediction = &near;
  EXPECT_NEAR(gate.jumpTolerance(ctx), 0.015, 1e-12);
  ASSERT_TRUE(gate.check(near, ctx).accepted);
  EXPECT_FALSE(gate.check({-0.05, 0.02, 0.0}, ctx).accepted);  // 2 cm: more than 1.5 cm
  ctx.final_target = false;
  EXPECT_NEAR(gate.jumpTolerance(ctx), 0.15, 1e-12);
}

TEST(EstimateGate, SwitchedOffAcceptsEverything) {
  EstimateGateOptions o;
  o.enabled = false;
  EstimateGate gate(o);
  const PlanarState pred{-1.0, 0.0, 0.0};
  GateContext ctx;
  ctx.prediction = &pred;
  EXPECT_TRUE(gate.check({3.0, -2.0, 1.0}, ctx).accepted);
  EXPECT_TRUE(gate.check({-1.0, 0.0, 0.0}, ctx).accepted);
  EXPECT_EQ(gate.last().s, -1.0);
}

TEST(EstimateGate, AcceptReplacesTheLastEstimate) {
  EstimateGate gate;
  GateContext ctx;
  ASSERT_TRUE(gate.check({-1.0, 0.0, 0.0}, ctx).accepted);
  gate.accept({-0.2, 0.1, 0.0});  // e.g. the goal check's floor registration
  EXPECT_TRUE(gate.check({-0.21, 0.1, 0.0}, ctx).accepted);
  EXPECT_FALSE(gate.check({-1.0, 0.0, 0.0}, ctx).accepted);
}

TEST(EstimateGate, WithoutAPriorTheGatesDeferToTheEstimate) {
  // Measure or defer (docs/design.md §2.10.3): nothing to compare with, so the
  // gates say so and accept the estimate, however far it is.
  EstimateGate gate;
  GateContext ctx;
  GateDecision d = gate.check({-4.0, 2.0, 1.0}, ctx);  // first estimate on the target, no prediction
  EXPECT_TRUE(d.accepted);
  EXPECT_TRUE(d.deferred);
  EXPECT_EQ(d.decided_by, "gate_deferred");
  EXPECT_NE(d.reason.find("no prior"), std::string::npos) << d.reason;
  // The next estimate has the last one to compare with: measured.
  d = gate.check({-4.0, 2.01, 1.0}, ctx);
  EXPECT_TRUE(d.accepted);
  EXPECT_FALSE(d.deferred);
  EXPECT_EQ(d.decided_by, "gate");
  // Measured and disagrees: a veto, as without deferral.
  d = gate.check({-3.0, 2.0, 1.0}, ctx);
  EXPECT_FALSE(d.accepted);
  EXPECT_FALSE(d.deferred);
  EXPECT_EQ(d.decided_by, "gate");
  // A new target with an odometric prediction: the prediction gate measures.
  gate.reset();
  const PlanarState pred{-0.8, 0.0, 0.0};
  ctx.prediction = &pred;
  d = gate.check({-0.8, 0.01, 0.0}, ctx);
  EXPECT_TRUE(d.accepted);
  EXPECT_FALSE(d.deferred);
  EXPECT_EQ(d.decided_by, "gate");
  // ... unless the law does not use the prediction gate: nothing to compare the first estimate with.
  gate.reset();
  ctx.prediction_gate = false;
  d = gate.check({-0.2, 0.3, 0.2}, ctx);
  EXPECT_TRUE(d.accepted);
  EXPECT_TRUE(d.deferred);
  EXPECT_EQ(d.decided_by, "gate_deferred");
}

TEST(EstimateGate, NamesAFamilyOverrideAndTheGatesOff) {
  EstimateGate gate;
  GateContext ctx;
  const PlanarState pred{-1.0, 0.0, 0.0};
  ctx.prediction = &pred;
  ASSERT_TRUE(gate.check(pred, ctx).accepted);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(gate.check({-1.0, 0.4, 0.0}, ctx).decided_by, "gate");
  const GateDecision d = gate.check({-1.0, 0.4, 0.0}, ctx);
  EXPECT_TRUE(d.accepted);
  EXPECT_TRUE(d.overridden);
  EXPECT_EQ(d.decided_by, "gate_override");
  EstimateGateOptions o;
  o.enabled = false;
  EstimateGate off(o);
  const GateDecision e = off.check({3.0, 0.0, 0.0}, ctx);
  EXPECT_TRUE(e.accepted);
  EXPECT_FALSE(e.deferred);
  EXPECT_EQ(e.decided_by, "estimate");
}

TEST(EstimateGate, ValidationNamesEveryBadField) {
  EstimateGateOptions o;
  o.max_state_jump = 0.0;
  o.max_prediction_heading_gap = std::nan("");
  o.families.override_frames = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("max_state_jump = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("max_prediction_heading_gap = nan"), std::string::npos) << m;
    EXPECT_NE(m.find("override_frames = 0"), std::string::npos) << m;
  }
}

TEST(EstimateGate, WithoutAPredictionTheFirstEstimatesMustAgreeWithTheLocalizersHeading) {
  // The localizer measured the robot 2.9 rad (166 deg) off the key image's
  // heading: an estimate that puts it on the key image, facing its way, is a
  // wrong decomposition, however good it looks (docs/design.md §2.10.15).
  for (const bool gates_on : {true, false}) {
    EstimateGateOptions o;
    o.enabled = gates_on;  // the heading prior is checked whether or not the other gates are on
    EstimateGate gate(o);
    GateContext ctx;
    const double heading = 2.9;
    ctx.heading_prior = &heading;
    ctx.heading_prior_gap = 0.3;
    const GateDecision wrong = gate.check({0.05, 0.1, 0.02}, ctx);
    EXPECT_FALSE(wrong.accepted) << gates_on;
    EXPECT_EQ(wrong.reason, "disagrees with the localizer's heading");
    EXPECT_EQ(wrong.decided_by, "gate");
    EXPECT_FALSE(gate.hasLast());
    // Across the wrap at pi: -3.1 rad is 0.28 rad from 2.9 rad.
    const GateDecision right = gate.check({0.05, 0.1, -3.1}, ctx);
    EXPECT_TRUE(right.accepted) << gates_on;
    EXPECT_FALSE(right.deferred);  // measured against the heading, not deferred
    EXPECT_EQ(right.decided_by, "gate");
    EXPECT_TRUE(gate.hasLast());
  }
}

TEST(EstimateGate, TheLocalizersHeadingYieldsToTheOdometricPrediction) {
  EstimateGate gate;
  GateContext ctx;
  const double heading = 1.0;
  const PlanarState pred{-0.5, 0.0, 0.0};
  ctx.heading_prior = &heading;
  ctx.prediction = &pred;
  // With a prediction, the prediction gate decides (the heading prior is for
  // the frames that have none).
  EXPECT_TRUE(gate.check({-0.5, 0.01, 0.01}, ctx).accepted);
}
