// Navigator options and goal naming (bad input), without rendering.

#include <gtest/gtest.h>

#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/navigate/goal.h"
#include "vmnav/navigate/navigator.h"

using namespace vmnav;

TEST(NavigatorOptions, ValidationNamesEveryBadField) {
  NavigatorOptions o;
  EXPECT_NO_THROW(o.validate());
  o.min_correspondences = 2;
  o.lost_timeout = std::nan("");
  o.estimator.nominal_dk = -1;
  o.final_convergence_distance = -0.1;
  o.gates.families.override_frames = 0;
  o.goal.max_floor_shift = -0.01;
  o.gates.goal_jump_base = 0.0;
  o.gates.families.max_override_offset = 0.0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("min_correspondences"), std::string::npos) << m;
    EXPECT_NE(m.find("lost_timeout"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
    EXPECT_NE(m.find("nominal_dk"), std::string::npos) << m;
    EXPECT_NE(m.find("final_convergence_distance"), std::string::npos) << m;
    EXPECT_NE(m.find("override_frames"), std::string::npos) << m;
    EXPECT_NE(m.find("max_floor_shift"), std::string::npos) << m;
    EXPECT_NE(m.find("goal_jump_base"), std::string::npos) << m;
    EXPECT_NE(m.find("max_override_offset"), std::string::npos) << m;
  }
}

TEST(NavigatorOptions, ParsesKinds) {
  EXPECT_EQ(parseTrackerKind("pattern"), TrackerKind::kPattern);
  EXPECT_EQ(parseControllerKind("bearing"), ControllerKind::kBearing);
  EXPECT_THROW(parseTrackerKind("sift"), InputError);
  EXPECT_THROW(parseControllerKind("pid"), InputError);
  EXPECT_EQ(toString(StopReason::kUnreachableGoal), "unreachable_goal");
}

TEST(Goal, ResolvesIdsPathIndicesAndRejectsTheRest) {
  VisualMemory memory;
  std::vector<KeyImage> a(5), b(3);
  const int pa = memory.addPath("P0", a);
  const int pb = memory.addPath("P1", b);
  const auto& ka = memory.path(pa).key_ids;
  const auto& kb = memory.path(pb).key_ids;
  EXPECT_EQ(resolveGoal(memory, std::to_string(kb[1])), kb[1]);
  EXPECT_EQ(resolveGoal(memory, "P0:-1"), ka.back());
  EXPECT_EQ(resolveGoal(memory, "P0:0"), ka.front());
  EXPECT_EQ(resolveGoal(memory, "P1:mid"), kb[1]);
  EXPECT_THROW(resolveGoal(memory, "999"), InputError);
  EXPECT_THROW(resolveGoal(memory, "P9:1"), InputError);
  EXPECT_THROW(resolveGoal(memory, "P0:7"), InputError);
  EXPECT_THROW(resolveGoal(memory, "P0:x"), InputError);
  EXPECT_THROW(resolveGoal(memory, "/no/such/image.png"), InputError);
}
