// chooseRouteStart: the localizer's answer, or a near-equally supported candidate
// with a cheaper route, on a memory of two paths taught through the same place
// in opposite directions (P1's key i is where P0's key 9 - i is).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/navigate/route_start.h"

using namespace vmnav;

namespace {

struct LoopMemory {
  VisualMemory memory;
  std::vector<int> a, b, c;  // key ids of P0, P1 and of an unconnected P2
  LoopMemory() {
    a = memory.path(memory.addPath("P0", std::vector<KeyImage>(10))).key_ids;
    b = memory.path(memory.addPath("P1", std::vector<KeyImage>(10))).key_ids;
    c = memory.path(memory.addPath("P2", std::vector<KeyImage>(3))).key_ids;
    EXPECT_TRUE(memory.addJunction(a.back(), b.front()));
    EXPECT_TRUE(memory.addJunction(b.back(), a.front()));
  }
};

LocalizationCandidate candidate(int id, double score, int inliers, bool verified = true) {
  LocalizationCandidate c;
  c.key_id = id;
  c.global_score = score;
  c.verified = verified;
  c.inliers = inliers;
  c.matches = inliers * 2;
  return c;
}

/// A localization answering `answer` first, then the other candidates in order.
LocalizationResult localized(const std::vector<LocalizationCandidate>& candidates) {
  LocalizationResult r;
  r.found = true;
  r.key_id = candidates.front().key_id;
  r.score = candidates.front().inliers;
  r.candidates = candidates;
  return r;
}

}  // namespace

// At P0:5 = P1:4, goal P0:7: the answer P1:4 (opposite direction) routes round
// the loop (6 + 8 key images), the alternative P0:5 in 3.
TEST(RouteStart, TakesTheNearEqualCandidateWithTheCheaperRoute) {
  LoopMemory m;
  const LocalizationResult loc = localized({candidate(m.b[4], 0.53, 30), candidate(m.a[5], 0.47, 73),
                                            candidate(m.a[8], 0.40, 60), candidate(m.b[5], 0.52, 20)});
  const RouteStart s = chooseRouteStart(m.memory, loc, m.a[7]);
  EXPECT_EQ(s.key_id, m.a[5]);
  EXPECT_TRUE(s.changed);
  // P0:8 is 0.13 below the answer's score (margin 0.1), P1:5 has 20 < 0.8 x 30 inliers.
  EXPECT_EQ(s.alternatives, 1);
  ASSERT_TRUE(s.route.found);
  EXPECT_EQ(s.route.size(), 3);
  EXPECT_EQ(s.route.steps.front().key_id, m.a[5]);
  EXPECT_EQ(s.route.steps.back().key_id, m.a[7]);

  const RouteStart answer_only = chooseRouteStart(m.memory, loc, m.a[7], [] {
    RouteStartOptions o;
    o.enabled = false;
    return o;
  }());
  EXPECT_EQ(answer_only.key_id, m.b[4]);
  EXPECT_FALSE(answer_only.changed);
  EXPECT_EQ(answer_only.route.size(), 6 + 8);
}

TEST(RouteStart, KeepsTheAnswerWithoutASupportedAlternative) {
  LoopMemory m;
  // Too few inliers, too low a score, not verified: none is an alternative.
  for (const LocalizationCandidate& other :
       {candidate(m.a[5], 0.50, 23), candidate(m.a[5], 0.42, 73), candidate(m.a[5], 0.53, 73, false),
        candidate(m.a[5], 0.53, 14)}) {
    const LocalizationResult loc = localized({candidate(m.b[4], 0.53, 29), other});
    const RouteStart s = chooseRouteStart(m.memory, loc, m.a[7]);
    EXPECT_EQ(s.key_id, m.b[4]) << other.inliers << " inliers, score " << other.global_score;
    EXPECT_FALSE(s.changed);
    EXPECT_EQ(s.alternatives, 0);
  }
  // An alternative whose route costs more is considered, not taken.
  const RouteStart s = chooseRouteStart(m.memory, localized({candidate(m.a[5], 0.53, 30), candidate(m.b[4], 0.5, 40)}),
                                        m.a[7]);
  EXPECT_EQ(s.key_id, m.a[5]);
  EXPECT_EQ(s.alternatives, 1);
  EXPECT_FALSE(s.changed);
}

TEST(RouteStart, TieKeepsTheLocalizersOrder) {
  LoopMemory m;
  // P0:5 and P0:6 (equal inliers) route to P0:7 in 3 and 2 key images; P0:6 and
  // a second P0:6-like candidate tie: the first ranked stays.
  const RouteStart s =
      chooseRouteStart(m.memory, localized({candidate(m.a[5], 0.6, 40), candidate(m.a[6], 0.6, 40)}), m.a[7]);
  EXPECT_EQ(s.key_id, m.a[6]);
  const RouteStart tie =
      chooseRouteStart(m.memory, localized({candidate(m.a[6], 0.6, 40), candidate(m.a[6], 0.6, 40)}), m.a[7]);
  EXPECT_EQ(tie.key_id, m.a[6]);
  EXPECT_FALSE(tie.changed);
}

TEST(RouteStart, AnAlternativeWithARouteBeatsAnAnswerWithout) {
  LoopMemory m;
  const LocalizationResult loc = localized({candidate(m.c[1], 0.6, 40), candidate(m.a[2], 0.58, 38)});
  const RouteStart s = chooseRouteStart(m.memory, loc, m.a[7]);
  EXPECT_EQ(s.key_id, m.a[2]);
  EXPECT_TRUE(s.route.found);
  // Without one, the answer's unfound route and its reason.
  const RouteStart none = chooseRouteStart(m.memory, localized({candidate(m.c[1], 0.6, 40)}), m.a[7]);
  EXPECT_EQ(none.key_id, m.c[1]);
  EXPECT_FALSE(none.route.found);
  EXPECT_FALSE(none.route.reason.empty());
}

TEST(RouteStart, BadInputs) {
  LoopMemory m;
  LocalizationResult not_found;
  EXPECT_THROW(chooseRouteStart(m.memory, not_found, m.a[7]), InputError);
  RouteStartOptions o;
  EXPECT_NO_THROW(o.validate());
  o.inlier_ratio = 0.0;
  o.min_inliers = 3;
  o.score_margin = std::nan("");
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("inlier_ratio = 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("min_inliers = 3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("score_margin = nan"), std::string::npos) << msg;
  }
}
