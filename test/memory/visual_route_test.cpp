// Route planning and connectivity of the visual memory graph, checked against
// brute force (Floyd–Warshall) on seeded random multigraphs.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "vmnav/core/error.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<KeyImage> blankKeys(int n) { return std::vector<KeyImage>(static_cast<std::size_t>(n)); }

struct Brute {
  std::vector<int> ids;                 // slot -> id
  std::map<int, int> slot;              // id -> slot
  std::vector<std::vector<double>> w;   // direct edge weight (min over parallel edges)
  std::vector<std::vector<double>> d;   // shortest distances
};

Brute bruteForce(const VisualMemory& m) {
  Brute b;
  for (const auto& k : m.keyImages()) {
    b.slot[k.id] = static_cast<int>(b.ids.size());
    b.ids.push_back(k.id);
  }
  const std::size_t n = b.ids.size();
  b.w.assign(n, std::vector<double>(n, kInf));
  for (const auto& p : m.paths())
    for (std::size_t i = 1; i < p.key_ids.size(); ++i) {
      double& e = b.w[b.slot[p.key_ids[i - 1]]][b.slot[p.key_ids[i]]];
      e = std::min(e, 1.0);
    }
  for (const auto& j : m.junctions()) {
    double& e = b.w[b.slot[j.from]][b.slot[j.to]];
    e = std::min(e, j.weight);
  }
  b.d = b.w;
  for (std::size_t i = 0; i < n; ++i) b.d[i][i] = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (b.d[i][k] + b.d[k][j] < b.d[i][j]) b.d[i][j] = b.d[i][k] + b.d[k][j];
  return b;
}

VisualMemory randomMemory(std::mt19937& rng, bool weighted) {
  VisualMemory m;
  std::uniform_int_distribution<int> npaths(1, 7), len(1, 14);
  const int P = npaths(rng);
  for (int p = 0; p < P; ++p) m.addPath("p" + std::to_string(p), blankKeys(len(rng)));
  const int n = static_cast<int>(m.size());
  std::uniform_int_distribution<int> njunctions(0, 2 * P + 2), any(0, n - 1), weight(1, 3);
  const int J = njunctions(rng);
  for (int j = 0; j < J; ++j) {
    Junction jn;
    // Mostly path ends to anywhere (like real junctions), sometimes anything.
    const VisualPath& src = m.paths()[std::uniform_int_distribution<int>(0, P - 1)(rng)];
    jn.from = (rng() % 3 != 0) ? src.key_ids.back() : m.keyImages()[any(rng)].id;
    jn.to = m.keyImages()[any(rng)].id;
    if (jn.from == jn.to) continue;
    jn.weight = weighted ? weight(rng) : 1.0;
    m.addJunction(jn);
  }
  return m;
}

bool hasJunction(const VisualMemory& m, int from, int to) {
  for (const auto& j : m.junctions())
    if (j.from == from && j.to == to) return true;
  return false;
}

void checkRoute(const VisualMemory& m, const Brute& b, int start, int goal) {
  SCOPED_TRACE("route " + std::to_string(start) + " -> " + std::to_string(goal));
  const Route r = m.planRoute(start, goal);
  const double expected = b.d[b.slot.at(start)][b.slot.at(goal)];
  ASSERT_EQ(r.found, expected < kInf);
  EXPECT_EQ(m.canReach(start, goal), r.found);
  if (!r.found) {
    EXPECT_TRUE(r.steps.empty());
    EXPECT_TRUE(r.segments.empty());
    EXPECT_NE(r.reason.find("cannot be reached"), std::string::npos) << r.reason;
    return;
  }
  EXPECT_TRUE(r.reason.empty());
  EXPECT_DOUBLE_EQ(r.cost, expected);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.front().key_id, start);
  EXPECT_EQ(r.steps.back().key_id, goal);
  // Every transition is an edge of the graph, and the weights add up to the cost.
  double cost = 0.0;
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const RouteStep& s = r.steps[i];
    const KeyImage& k = m.keyImage(s.key_id);
    EXPECT_EQ(s.path_id, k.path_id);
    EXPECT_EQ(s.index, k.index);
    if (i > 0) {
      const double w = b.w[b.slot.at(r.steps[i - 1].key_id)][b.slot.at(s.key_id)];
      ASSERT_LT(w, kInf) << "no edge " << r.steps[i - 1].key_id << " -> " << s.key_id;
      cost += w;
    }
  }
  EXPECT_DOUBLE_EQ(cost, expected);
  // The segments concatenate (⊕) to the steps, in order, each a run of one path.
  std::vector<int> concat;
  for (std::size_t si = 0; si < r.segments.size(); ++si) {
    const RouteSegment& seg = r.segments[si];
    EXPECT_EQ(seg.first_step, static_cast<int>(concat.size()));
    ASSERT_LE(seg.first_index, seg.last_index);
    const VisualPath& p = m.path(seg.path_id);
    ASSERT_LT(seg.last_index, p.weight());
    for (int i = seg.first_index; i <= seg.last_index; ++i) concat.push_back(p.key_ids[i]);
    if (si > 0) {
      const RouteSegment& prev = r.segments[si - 1];
      const int a = m.path(prev.path_id).key_ids[prev.last_index];
      const int c = p.key_ids[seg.first_index];
      EXPECT_TRUE(hasJunction(m, a, c)) << "segments " << si - 1 << " and " << si << " not joined by a junction";
    }
  }
  std::vector<int> ids;
  for (const auto& s : r.steps) ids.push_back(s.key_id);
  EXPECT_EQ(concat, ids);
  EXPECT_EQ(r.size(), static_cast<int>(ids.size()));
}

TEST(VisualRoute, MatchesBruteForceOnRandomMultigraphs) {
  int graphs = 0, found = 0, unreachable = 0;
  for (int seed = 1; seed <= 240; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const VisualMemory m = randomMemory(rng, seed % 2 == 0);
    const Brute b = bruteForce(m);
    ++graphs;
    const int n = static_cast<int>(m.size());
    // All pairs on small graphs, a sample on larger ones.
    if (n <= 25) {
      for (int a : b.ids)
        for (int c : b.ids) {
          checkRoute(m, b, a, c);
          (b.d[b.slot.at(a)][b.slot.at(c)] < kInf ? found : unreachable)++;
        }
    } else {
      std::uniform_int_distribution<int> any(0, n - 1);
      for (int t = 0; t < 80; ++t) {
        const int a = b.ids[any(rng)], c = b.ids[any(rng)];
        checkRoute(m, b, a, c);
        (b.d[b.slot.at(a)][b.slot.at(c)] < kInf ? found : unreachable)++;
      }
    }
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(graphs, 200);
  // The sample exercises both outcomes.
  EXPECT_GT(found, 1000);
  EXPECT_GT(unreachable, 1000);
}

TEST(VisualRoute, ConnectivityMatchesBruteForce) {
  int connected = 0, disconnected = 0;
  for (int seed = 1000; seed < 1220; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const VisualMemory m = randomMemory(rng, false);
    const Brute b = bruteForce(m);
    const ConnectivityReport r = m.connectivity();
    const std::size_t n = b.ids.size();
    bool all = true;
    int keys_missing_goals = 0;
    for (std::size_t i = 0; i < n; ++i) {
      bool reaches_all = true;
      for (std::size_t j = 0; j < n; ++j)
        if (b.d[i][j] == kInf) reaches_all = all = false;
      keys_missing_goals += reaches_all ? 0 : 1;
    }
    EXPECT_EQ(r.strongly_connected, all);
    (all ? connected : disconnected)++;
    EXPECT_EQ(r.num_key_images_with_unreachable_goals, keys_missing_goals);
    // Components partition the key images; same component <=> mutually reachable.
    std::map<int, int> comp;
    for (std::size_t c = 0; c < r.components.size(); ++c)
      for (int id : r.components[c]) EXPECT_TRUE(comp.emplace(id, static_cast<int>(c)).second);
    ASSERT_EQ(comp.size(), n);
    ASSERT_EQ(r.unreachable.size(), r.components.size());
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const int ci = comp[b.ids[i]], cj = comp[b.ids[j]];
        const bool mutual = b.d[i][j] < kInf && b.d[j][i] < kInf;
        EXPECT_EQ(ci == cj, mutual);
        const auto& un = r.unreachable[ci];
        const bool listed = std::binary_search(un.begin(), un.end(), cj);
        EXPECT_EQ(listed, b.d[i][j] == kInf) << b.ids[i] << " -> " << b.ids[j];
        if (b.d[i][j] < kInf) {
          EXPECT_LE(ci, cj) << "components not in topological order";
        }
      }
    EXPECT_FALSE(r.summary.empty());
  }
  EXPECT_GT(connected, 5);
  EXPECT_GT(disconnected, 5);
}

// The paper's Fig. 3 situation: start in the middle of one path, cross two
// others, stop in the middle of a fourth; the route is a concatenation of subsets.
TEST(VisualRoute, PaperFigure3Concatenation) {
  VisualMemory m;
  const int p13 = m.addPath("room1/path3", blankKeys(6));  // ids 0..5
  const int p21 = m.addPath("room2/path1", blankKeys(5));  // ids 6..10
  const int p31 = m.addPath("room3/path1", blankKeys(4));  // ids 11..14
  const int p22 = m.addPath("room2/path2", blankKeys(5));  // ids 15..19
  m.addJunction(5, 6);    // end of 1Ψ3 -> start of 2Ψ1
  m.addJunction(10, 11);  // end of 2Ψ1 -> start of 3Ψ1
  m.addJunction(14, 15);  // end of 3Ψ1 -> start of 2Ψ2
  m.addJunction(19, 0);   // close the loop
  EXPECT_TRUE(m.connectivity().strongly_connected);
  const Route r = m.planRoute(/*start*/ 3, /*goal*/ 17);
  ASSERT_TRUE(r.found) << r.reason;
  ASSERT_EQ(r.segments.size(), 4u);
  EXPECT_EQ(r.segments[0].path_id, p13);
  EXPECT_EQ(r.segments[0].first_index, 3);
  EXPECT_EQ(r.segments[0].last_index, 5);
  EXPECT_EQ(r.segments[1].path_id, p21);
  EXPECT_EQ(r.segments[1].size(), 5);
  EXPECT_EQ(r.segments[2].path_id, p31);
  EXPECT_EQ(r.segments[2].size(), 4);
  EXPECT_EQ(r.segments[3].path_id, p22);
  EXPECT_EQ(r.segments[3].first_index, 0);
  EXPECT_EQ(r.segments[3].last_index, 2);
  EXPECT_EQ(r.size(), 3 + 5 + 4 + 3);
  EXPECT_DOUBLE_EQ(r.cost, r.size() - 1);
  // Start == goal: one key image.
  const Route same = m.planRoute(7, 7);
  ASSERT_TRUE(same.found);
  EXPECT_EQ(same.size(), 1);
  EXPECT_EQ(same.segments.size(), 1u);
}

TEST(VisualRoute, UnreachableGoalIsReportedNotThrown) {
  VisualMemory m;
  m.addPath("a", blankKeys(3));  // 0..2
  m.addPath("b", blankKeys(3));  // 3..5
  m.addJunction(2, 3);
  const Route back = m.planRoute(4, 0);
  EXPECT_FALSE(back.found);
  EXPECT_NE(back.reason.find("goal key image 0"), std::string::npos) << back.reason;
  EXPECT_TRUE(m.planRoute(0, 5).found);
  const ConnectivityReport r = m.connectivity();
  EXPECT_FALSE(r.strongly_connected);
  EXPECT_EQ(r.components.size(), 6u);  // chains: every key image its own component
  EXPECT_EQ(r.num_key_images_with_unreachable_goals, 5);  // only key image 0 reaches all
  EXPECT_NE(r.summary.find("NOT strongly connected"), std::string::npos);
  EXPECT_NE(r.summary.find("a[0]"), std::string::npos) << r.summary;
}

TEST(VisualRoute, UnknownIdsAndBadJunctionsThrow) {
  VisualMemory m;
  m.addPath("a", blankKeys(2));
  EXPECT_THROW(m.planRoute(0, 7), InputError);
  EXPECT_THROW(m.planRoute(-1, 0), InputError);
  EXPECT_THROW(m.keyImage(42), InputError);
  EXPECT_THROW(m.addJunction(0, 9), InputError);
  EXPECT_THROW(m.addJunction(1, 1), InputError);
  Junction j;
  j.from = 1;
  j.to = 0;
  j.weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(m.addJunction(j), InputError);
  EXPECT_TRUE(m.addJunction(1, 0));
  EXPECT_FALSE(m.addJunction(1, 0));  // duplicate ignored
  EXPECT_EQ(m.junctions().size(), 1u);
  EXPECT_TRUE(m.connectivity().strongly_connected);
  m.clearJunctions();
  EXPECT_TRUE(m.junctions().empty());
  EXPECT_FALSE(m.planRoute(1, 0).found);
  EXPECT_TRUE(m.planRoute(0, 1).found);
}

TEST(VisualMemory, AddPathAssignsIdsAndValidates) {
  VisualMemory m;
  auto keys = blankKeys(3);
  keys[1].odo_from_previous = Eigen::Vector3d(0.5, 0.0, 0.1);
  const int p = m.addPath("x", keys);
  EXPECT_EQ(p, 0);
  ASSERT_EQ(m.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.keyImages()[i].id, i);
    EXPECT_EQ(m.keyImages()[i].path_id, p);
    EXPECT_EQ(m.keyImages()[i].index, i);
  }
  EXPECT_EQ(m.path(p).weight(), 3);
  EXPECT_EQ(m.successors(0), std::vector<int>{1});
  EXPECT_EQ(m.predecessors(2), std::vector<int>{1});
  EXPECT_THROW(m.addPath("empty", {}), InputError);
  auto bad = blankKeys(2);
  bad[1].dk = -1.0;
  EXPECT_THROW(m.addPath("bad dk", bad), InputError);
  bad[1].dk = 1.0;
  bad[1].odo_from_previous.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(m.addPath("bad odo", bad), InputError);
  bad[1].odo_from_previous.setZero();
  bad[1].image = cv::Mat(4, 4, CV_8UC3);
  EXPECT_THROW(m.addPath("bad image", bad), InputError);
  EXPECT_EQ(m.size(), 3u);  // failures change nothing
  // Copies are independent.
  VisualMemory copy = m;
  copy.addPath("more", blankKeys(2));
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(copy.size(), 5u);
  EXPECT_TRUE(copy.planRoute(3, 4).found);
  // restorePath keeps ids and rejects duplicates.
  auto restored = blankKeys(2);
  restored[0].id = 100;
  restored[1].id = 50;
  EXPECT_EQ(m.restorePath(7, "r", restored), 7);
  EXPECT_EQ(m.keyImage(50).index, 1);
  EXPECT_EQ(m.addPath("after", blankKeys(1)), 8);
  EXPECT_EQ(m.keyImages().back().id, 101);
  restored[0].id = 101;
  restored[1].id = 200;
  EXPECT_THROW(m.restorePath(9, "dup", restored), InputError);
}

}  // namespace
}  // namespace vmnav
