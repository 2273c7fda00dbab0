// The repeat check's estimates (docs/design.md §2.10.18): the median and the
// robust scatter of the last estimates, each carried by odometry to the frame
// of the decision, on seeded random estimates with wrong planes among them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/navigate/repeated_estimates.h"

using namespace vmnav;

namespace {

Odometry at(double x, double y, double yaw) {
  Odometry o;
  o.oPr = {x, y, yaw};
  return o;
}

}  // namespace

TEST(RepeatedEstimates, TheMedianIgnoresAMinorityOfWrongPlanesAndTheScatterIsTheNoise) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.003);         // 3 mm
    std::uniform_real_distribution<double> wrong(-0.15, 0.15);  // a wrong plane: anywhere
    // 4 wrong planes among the last 15 estimates, at random places.
    std::vector<bool> bad(15, false);
    std::fill(bad.begin(), bad.begin() + 4, true);
    std::shuffle(bad.begin(), bad.end(), rng);
    const PlanarState truth{0.004, -0.006, 0.01};
    RepeatedEstimates r;
    for (int i = 0; i < 10; ++i) r.add({1.0, 1.0, 0.5}, at(0, 0, 0));  // older: dropped beyond count
    for (int i = 0; i < 15; ++i)
      r.add({truth.s + (bad[i] ? wrong(rng) : noise(rng)), truth.y + (bad[i] ? wrong(rng) : noise(rng)),
             truth.theta},
            at(0, 0, 0));
    EXPECT_EQ(r.size(), RepeatedEstimatesOptions{}.count);
    const RepeatedEstimate e = r.at(at(0, 0, 0));
    ASSERT_EQ(e.count, 15) << seed;
    EXPECT_NEAR(e.median.s, truth.s, 0.005) << seed;
    EXPECT_NEAR(e.median.y, truth.y, 0.005) << seed;
    EXPECT_NEAR(e.median.theta, truth.theta, 1e-12) << seed;
    // About the 3 mm of the noise, far below the wrong planes' 9 cm.
    EXPECT_GT(e.scatter_s, 0.0005) << seed;
    EXPECT_LT(e.scatter_s, 0.012) << seed;
    EXPECT_LT(e.scatter_y, 0.012) << seed;
  }
}

TEST(RepeatedEstimates, EstimatesAreCarriedByOdometryToTheFrameOfTheDecision) {
  // The robot drives 5 cm straight on, then turns in place by 0.2 rad; each
  // estimate is exact where it was taken. Carried to the end, all say the same.
  RepeatedEstimates r;
  const PlanarPose start{-0.05, 0.01, 0.03};  // the robot in the key frame at the first estimate
  const PlanarPose odo0{2.0, -1.0, 0.7};      // its odometry then (any frame)
  for (int i = 0; i < 15; ++i) {
    const double forward = i < 10 ? 0.005 * i : 0.045, turn = i < 10 ? 0.0 : 0.04 * (i - 9);
    const PlanarPose moved{forward, 0.0, turn};
    const PlanarPose key = compose(start, moved), odo = compose(odo0, moved);
    r.add({key.x, key.y, key.yaw}, at(odo.x, odo.y, odo.yaw));
  }
  const PlanarPose last_moved{0.045, 0.0, 0.2};
  const PlanarPose now = compose(start, last_moved), odo_now = compose(odo0, last_moved);
  const RepeatedEstimate e = r.at(at(odo_now.x, odo_now.y, odo_now.yaw));
  ASSERT_EQ(e.count, 15);
  EXPECT_NEAR(e.median.s, now.x, 1e-9);
  EXPECT_NEAR(e.median.y, now.y, 1e-9);
  EXPECT_NEAR(e.median.theta, now.yaw, 1e-9);
  EXPECT_LT(e.scatter_s, 1e-9);
  EXPECT_LT(e.scatter_y, 1e-9);
  // 20 cm further on, every estimate was taken more than max_travel away.
  const PlanarPose far = compose(odo_now, PlanarPose{0.2, 0.0, 0.0});
  EXPECT_EQ(r.at(at(far.x, far.y, far.yaw)).count, 0);
  EXPECT_LT(r.at(at(far.x, far.y, far.yaw)).scatter_s, 0.0);
  // 7.5 cm on: only those taken within 10 cm of there.
  const PlanarPose mid = compose(odo_now, PlanarPose{0.075, 0.0, 0.0});
  const int within = r.at(at(mid.x, mid.y, mid.yaw)).count;
  EXPECT_GT(within, 0);
  EXPECT_LT(within, 15);
}

TEST(RepeatedEstimates, HeadingsAcrossTheWrapHaveTheirMedianThere) {
  RepeatedEstimates r;
  for (double t : {M_PI - 0.01, -M_PI + 0.01, M_PI - 0.005, -M_PI + 0.02, M_PI - 0.002})
    r.add({0.0, 0.0, t}, at(0, 0, 0));
  const RepeatedEstimate e = r.at(at(0, 0, 0));
  EXPECT_NEAR(std::abs(wrapAngle(e.median.theta - M_PI)), 0.002, 1e-9);
}

TEST(RepeatedEstimates, OffKeepsNothingAndNonFiniteEstimatesAreNotKept) {
  RepeatedEstimatesOptions off;
  off.count = 0;
  RepeatedEstimates none(off);
  none.add({0, 0, 0}, at(0, 0, 0));
  EXPECT_EQ(none.size(), 0);
  RepeatedEstimates r;
  r.add({std::nan(""), 0, 0}, at(0, 0, 0));
  r.add({0, std::numeric_limits<double>::infinity(), 0}, at(0, 0, 0));
  EXPECT_EQ(r.size(), 0);
  r.add({0.01, 0.0, 0.0}, at(0, 0, 0));
  EXPECT_EQ(r.size(), 1);
  r.clear();
  EXPECT_EQ(r.at(at(0, 0, 0)).count, 0);
}

TEST(RepeatedEstimates, BadOptionsNameTheirField) {
  auto message = [](const RepeatedEstimatesOptions& o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RepeatedEstimatesOptions o;
  o.count = -1;
  EXPECT_NE(message(o).find("count = -1"), std::string::npos) << message(o);
  o = {};
  o.min_count = 16;  // more than are kept
  EXPECT_NE(message(o).find("min_count = 16"), std::string::npos) << message(o);
  o = {};
  o.min_count = 0;
  EXPECT_NE(message(o).find("min_count = 0"), std::string::npos) << message(o);
  o = {};
  o.max_travel = std::nan("");
  EXPECT_NE(message(o).find("max_travel = nan"), std::string::npos) << message(o);
  EXPECT_THROW(RepeatedEstimates{o}, InputError);
  o = {};
  o.count = 0;  // off: min_count is not checked against it
  EXPECT_EQ(message(o), "");
}
