// The blocked-robot detector on synthetic command and estimate streams.

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "vmnav/core/error.h"
#include "vmnav/navigate/blocked_detector.h"

using namespace vmnav;

namespace {
/// Runs `seconds` at 30 Hz commanding `v`, the view moving by `seen_per_s` (m/s)
/// in s; returns the time of the first "blocked", or -1.
double run(BlockedDetector& d, double v, double seen_per_s, double seconds, double t0 = 0.0, int key = 3) {
  const double dt = 1.0 / 30;
  for (int i = 0; i * dt < seconds; ++i) {
    const double t = t0 + i * dt;
    const PlanarState est{-2.0 + seen_per_s * (t - t0), 0.0, 0.0};
    if (d.update(t, i == 0 ? 0.0 : dt, key, &est)) return t;
    d.commanded(v);
  }
  return -1.0;
}
}  // namespace

TEST(BlockedDetector, StopsARobotPushingAgainstAnObstacle) {
  BlockedDetector d;  // 5 s window, 0.3 m commanded, 20 % seen
  const double t = run(d, 0.2, 0.0, 10.0);
  EXPECT_GT(t, 4.9);
  EXPECT_LT(t, 5.2);
}

TEST(BlockedDetector, AMovingViewIsNotBlocked) {
  BlockedDetector d;
  EXPECT_LT(run(d, 0.2, 0.19, 20.0), 0.0);  // the view follows the commands
  BlockedDetector slip;
  EXPECT_GT(run(slip, 0.2, 0.02, 20.0), 0.0);  // 10 % of the commanded travel: slipping
}

TEST(BlockedDetector, StandingStillOrRetreatingAndComingBackIsNotBlocked) {
  BlockedDetector still;
  EXPECT_LT(run(still, 0.0, 0.0, 20.0), 0.0);  // no travel commanded
  // Back and forth: the net commanded travel cancels.
  BlockedDetector d;
  const double dt = 1.0 / 30;
  std::optional<std::string> why;
  for (int i = 0; i < 600 && !why; ++i) {
    const PlanarState est{-0.5, 0.0, 0.0};
    why = d.update(i * dt, i ? dt : 0.0, 1, &est);
    d.commanded((i / 30) % 2 ? -0.1 : 0.1);
  }
  EXPECT_FALSE(why);
}

TEST(BlockedDetector, OnlyEstimatesOfOneTargetAreCompared) {
  BlockedDetector d;
  const double dt = 1.0 / 30;
  bool blocked = false;
  for (int i = 0; i < 300 && !blocked; ++i) {
    const PlanarState est{-1.0, 0.0, 0.0};
    blocked = d.update(i * dt, i ? dt : 0.0, i / 60, &est).has_value();  // a new target every 2 s
    d.commanded(0.2);
  }
  EXPECT_FALSE(blocked);
}

TEST(BlockedDetector, FramesWithoutEstimateDoNotCountAsSeen) {
  BlockedDetector d;
  const double dt = 1.0 / 30;
  double at = -1;
  for (int i = 0; i < 400 && at < 0; ++i) {
    const PlanarState est{-2.0, 0.0, 0.0};
    if (d.update(i * dt, i ? dt : 0.0, 2, i % 3 ? nullptr : &est)) at = i * dt;
    d.commanded(0.2);
  }
  EXPECT_GT(at, 4.9);
}

TEST(BlockedDetector, SwitchedOffAndBadOptions) {
  BlockedDetectorOptions o;
  o.time = 0.0;
  BlockedDetector off(o);
  EXPECT_LT(run(off, 0.2, 0.0, 20.0), 0.0);
  o.time = -1.0;
  o.max_seen_fraction = 1.0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("time = -1"), std::string::npos) << m;
    EXPECT_NE(m.find("max_seen_fraction = 1"), std::string::npos) << m;
  }
}
