// RejectedEstimates: which families of rejected estimates override the gates.
// Property tests over seeded random references and offsets, then the cases of
// the randomized trials that shaped the rules.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/navigate/rejected_estimates.h"

using namespace vmnav;

namespace {

constexpr double kTol = 0.15;         // position tolerance of a family (m), the navigator's jump gate
constexpr double kHeadingTol = 0.15;  // heading tolerance (rad)

PlanarState plus(const PlanarState& a, double ds, double dy, double dtheta) {
  return {a.s + ds, a.y + dy, std::remainder(a.theta + dtheta, 2 * M_PI)};
}

}  // namespace

TEST(RejectedEstimates, AConsistentFamilyOverridesOnItsFifthMember) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ref_d(-2.0, 2.0), off_d(-0.9, 0.9), noise(-0.02, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    RejectedEstimates r;
    const double ds = off_d(rng), dy = off_d(rng), dth = 0.5 * off_d(rng);
    for (int k = 1; k <= 5; ++k) {
      // The reference moves with the odometry; the offset stays (a drifted prediction).
      const PlanarState ref{ref_d(rng), ref_d(rng), ref_d(rng)};
      const bool overrides = r.add(plus(ref, ds + noise(rng), dy + noise(rng), dth + noise(rng)), ref, kTol, kHeadingTol);
      EXPECT_EQ(overrides, k == 5) << "trial " << trial << ", member " << k;
    }
    EXPECT_EQ(r.families(), 1u);
  }
}

TEST(RejectedEstimates, EstimatesThatDisagreeNeverOverride) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> ref_d(-2.0, 2.0), noise(-0.05, 0.05);
  RejectedEstimates r;
  // 49 offsets on a 0.3 m grid within the override bound, in random order: no
  // two agree within the 0.15 m tolerance, so none forms a family.
  std::vector<std::pair<double, double>> offsets;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) offsets.emplace_back(0.3 * i, 0.3 * j);
  std::shuffle(offsets.begin(), offsets.end(), rng);
  for (const auto& [ds, dy] : offsets) {
    const PlanarState ref{ref_d(rng), ref_d(rng), 0.0};
    EXPECT_FALSE(r.add(plus(ref, ds, dy, noise(rng)), ref, 0.1, kHeadingTol)) << ds << " " << dy;
  }
  EXPECT_EQ(r.families(), 8u) << "the 8 most recent families are kept";
}

TEST(RejectedEstimates, AFamilyFarFromTheReferenceNeverOverrides) {
  // Perspective trial 24 of seed 1: an occluder's features matched to the key
  // image gave estimates that agreed with each other 2.5 m behind and 2.0 m
  // beside the reference; they overrode the gates and the robot turned away.
  for (const auto& [ds, dy] : {std::pair{-2.49, -0.23}, std::pair{0.01, -2.0}, std::pair{1.55, -3.95}}) {
    RejectedEstimates r;
    const PlanarState ref{-0.8, 0.1, 0.0};
    for (int k = 0; k < 20; ++k) EXPECT_FALSE(r.add(plus(ref, ds, dy, 0.01), ref, kTol, kHeadingTol)) << ds << " " << dy;
    EXPECT_EQ(r.families(), 1u);
  }
  // Just within the bound it overrides; the bound is an option.
  RejectedEstimates r;
  const PlanarState ref{-0.8, 0.1, 0.0};
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(r.add(plus(ref, -0.99, 0.99, 0.0), ref, kTol, kHeadingTol), k == 5);
  RejectedEstimatesOptions wide;
  wide.max_override_offset = 3.0;
  RejectedEstimates w(wide);
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(w.add(plus(ref, -2.49, -0.23, 0.0), ref, kTol, kHeadingTol), k == 5);
}

TEST(RejectedEstimates, TheCallersConditionBarsTheOverrideButTheFamilyCounts) {
  RejectedEstimates r;
  const PlanarState ref{-0.3, 0.0, 0.0};
  // A family that would put the robot on the target too early (the navigator's
  // progress check) keeps counting, and overrides once the condition allows it.
  for (int k = 1; k <= 7; ++k) EXPECT_FALSE(r.add(plus(ref, 0.4, 0.0, 0.0), ref, kTol, kHeadingTol, false));
  EXPECT_TRUE(r.add(plus(ref, 0.4, 0.0, 0.0), ref, kTol, kHeadingTol, true));
}

TEST(RejectedEstimates, TheRightFamilyOutlivesSevenWrongOnes) {
  // Perspective trial 27 of seed 1: on the goal key image the estimates scatter;
  // the right family must survive the wrong ones in between (4 kept: evicted).
  RejectedEstimates r;
  const PlanarState ref{-0.54, -0.11, 0.0};
  int k = 0;
  bool overridden = false;
  for (int round = 0; round < 5 && !overridden; ++round) {
    overridden = r.add(plus(ref, 0.15, 0.04, 0.0), ref, kTol, kHeadingTol);  // the right one
    for (int wrong = 0; wrong < 7 && !overridden; ++wrong, ++k)
      EXPECT_FALSE(r.add(plus(ref, -0.9 + 0.4 * wrong - 1.0 * (wrong % 2), 0.5 * (wrong % 3), 0.0), ref, kTol, kHeadingTol));
  }
  EXPECT_TRUE(overridden);
  RejectedEstimatesOptions four;
  four.max_families = 4;
  RejectedEstimates r4(four);
  bool overridden4 = false;
  for (int round = 0; round < 5; ++round) {
    overridden4 |= r4.add(plus(ref, 0.15, 0.04, 0.0), ref, kTol, kHeadingTol);
    for (int wrong = 0; wrong < 7; ++wrong)
      r4.add(plus(ref, -0.9 + 0.4 * wrong - 1.0 * (wrong % 2), 0.5 * (wrong % 3), 0.0), ref, kTol, kHeadingTol);
  }
  EXPECT_FALSE(overridden4) << "with 4 families kept the right one is evicted";
}

TEST(RejectedEstimates, ClearForgetsAndHeadingsWrap) {
  RejectedEstimates r;
  const PlanarState ref{0.0, 0.0, 3.1};
  for (int k = 0; k < 4; ++k) r.add(PlanarState{0.3, 0.0, -3.1}, ref, kTol, kHeadingTol);  // offset +0.083 rad, wrapped
  EXPECT_EQ(r.families(), 1u);
  EXPECT_TRUE(r.add(PlanarState{0.3, 0.0, -3.12}, ref, kTol, kHeadingTol));
  r.clear();
  EXPECT_EQ(r.families(), 0u);
  EXPECT_FALSE(r.add(PlanarState{0.3, 0.0, -3.1}, ref, kTol, kHeadingTol));
}

TEST(RejectedEstimates, ValidationNamesEveryBadField) {
  RejectedEstimatesOptions o;
  o.override_frames = 0;
  o.max_override_offset = std::nan("");
  o.max_families = 0;
  try {
    RejectedEstimates r(o);
    FAIL() << "bad options accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* f : {"override_frames", "max_override_offset", "nan", "max_families"})
      EXPECT_NE(m.find(f), std::string::npos) << m;
  }
  o = {};
  o.max_override_offset = -1.0;
  EXPECT_THROW(o.validate(), InputError);
}
