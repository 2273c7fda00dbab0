// The consensus of junction candidates (docs/design.md §2.7.1): within each pair of
// paths, then around cycles of paths.

#include "vmnav/memory/junction_consensus.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

namespace {

// Odometric pose of every key image in its path's frame (the path's first key
// image), and its path length from there (m).
struct PathPoses {
  std::map<int, PlanarPose> pose;
  std::map<int, double> length;
  explicit PathPoses(const VisualMemory& m) {
    for (const VisualPath& p : m.paths()) {
      PlanarPose w;
      double l = 0.0;
      for (std::size_t i = 0; i < p.key_ids.size(); ++i) {
        const KeyImage& k = m.keyImage(p.key_ids[i]);
        if (i > 0) {
          w = compose(w, PlanarPose{k.odo_from_previous.x(), k.odo_from_previous.y(), k.odo_from_previous.z()});
          l += k.odo_from_previous.head<2>().norm();
        }
        pose[k.id] = w;
        length[k.id] = l;
      }
    }
  }
};

// Where the candidate places the frame of the lower-numbered of its two paths
// in the frame of the other: `hiPlo`.
PlanarPose placement(const VisualMemory& m, const PathPoses& poses, const Junction& j) {
  const PlanarPose bPa{j.s, j.y, j.theta};
  // Frame of A's path in the frame of B's path: W(B) * bPa * W(A)^-1.
  const PlanarPose qPp = compose(compose(poses.pose.at(j.to), bPa), inverse(poses.pose.at(j.from)));
  return m.keyImage(j.from).path_id < m.keyImage(j.to).path_id ? qPp : inverse(qPp);
}

// The junction's key image on `path` (its from when both are on it).
int anchorOn(const VisualMemory& m, const Junction& j, int path) {
  return m.keyImage(j.from).path_id == path ? j.from : j.to;
}

// A point given in a path's frame, mapped by a placement.
Eigen::Vector2d mapped(const PlanarPose& T, const PlanarPose& point) {
  const PlanarPose q = compose(T, PlanarPose{point.x, point.y, 0.0});
  return {q.x, q.y};
}

// How far apart two placements of path `lo` in path `hi` (hiPlo) are where it
// matters: at the key images of the junctions behind them (`lo_anchors` in lo's
// frame, `hi_anchors` in hi's), and in heading (m, rad).
void placementOffset(const PlanarPose& a, const PlanarPose& b, const std::vector<PlanarPose>& lo_anchors,
                     const std::vector<PlanarPose>& hi_anchors, double* dpos, double* dyaw) {
  *dpos = 0.0;
  for (const PlanarPose& x : lo_anchors) *dpos = std::max(*dpos, (mapped(a, x) - mapped(b, x)).norm());
  const PlanarPose ai = inverse(a), bi = inverse(b);
  for (const PlanarPose& x : hi_anchors) *dpos = std::max(*dpos, (mapped(ai, x) - mapped(bi, x)).norm());
  *dyaw = std::abs(wrapAngle(a.yaw - b.yaw));
}

// The candidates of one pair of paths that survived the first stage.
struct PairGroup {
  std::pair<int, int> paths;         // (lo, hi)
  std::size_t seed = 0;              // the candidate the others agree with
  std::vector<std::size_t> members;  // kept candidates, seed included
};

// A chain of junctions from a pair's lo path to its hi path through other paths.
struct Chain {
  std::vector<std::size_t> groups;  // the pair groups it goes through, in order
  std::vector<int> paths;           // the paths it visits, lo first, hi last
  double dpos = 0.0, dyaw = 0.0;    // offset from the pair's own placement (m, rad)
};

std::string chainText(const Chain& c) {
  std::string t;
  for (std::size_t i = 0; i < c.paths.size(); ++i) t += (i ? " -> " : "") + std::to_string(c.paths[i]);
  return t;
}

// Second stage of filterByConsensus(): each pair's placement against the chains
// of junctions through other paths (docs/design.md §2.7.1).
struct ChainConsensus {
  const VisualMemory& m;
  const PathPoses& poses;
  const JunctionFinderOptions& o;
  const std::vector<JunctionCandidate>& cands;
  const std::vector<PairGroup>& groups;
  std::vector<std::vector<Chain>> agree, disagree;  // per group

  ChainConsensus(const VisualMemory& m_, const PathPoses& p, const JunctionFinderOptions& o_,
                 const std::vector<JunctionCandidate>& c, const std::vector<PairGroup>& g)
      : m(m_), poses(p), o(o_), cands(c), groups(g), agree(g.size()), disagree(g.size()) {
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      if (groups[gi].paths.first == groups[gi].paths.second) continue;  // a loop within one path
      std::vector<Chain> chains;
      Chain c;
      c.paths.push_back(groups[gi].paths.first);
      extend(gi, c, chains);
      for (Chain& ch : chains) (measure(gi, ch) ? agree : disagree)[gi].push_back(ch);
    }
  }

  const Junction& seedOf(std::size_t g) const { return cands[groups[g].seed].junction; }
  double along(int a, int b) const { return std::abs(poses.length.at(a) - poses.length.at(b)); }

  // Depth-first: every simple chain of 2 to chain_max_hops junctions from the
  // pair's lo path to its hi path that does not use the pair itself.
  void extend(std::size_t target, Chain& c, std::vector<Chain>& out) const {
    const int here = c.paths.back();
    if (static_cast<int>(c.groups.size()) >= o.chain_max_hops) return;
    for (std::size_t h = 0; h < groups.size(); ++h) {
      const auto [lo, hi] = groups[h].paths;
      if (h == target || lo == hi || (lo != here && hi != here)) continue;
      const int next = lo == here ? hi : lo;
      if (std::find(c.paths.begin(), c.paths.end(), next) != c.paths.end()) continue;
      c.groups.push_back(h);
      c.paths.push_back(next);
      if (next == groups[target].paths.second) {
        if (c.groups.size() >= 2) out.push_back(c);
      } else {
        extend(target, c, out);
      }
      c.groups.pop_back();
      c.paths.pop_back();
    }
  }

  // Composes the chain's placements, sets its offset from the pair's own and
  // returns whether they agree.
  bool measure(std::size_t g, Chain& c) const {
    const Junction& own = seedOf(g);
    const auto [lo, hi] = groups[g].paths;
    PlanarPose T{0.0, 0.0, 0.0};  // lo's frame into the frame of the path reached
    int anchor = anchorOn(m, own, lo);
    double path_length = 0.0, lengths = std::hypot(own.s, own.y);
    for (std::size_t i = 0; i < c.groups.size(); ++i) {
      const Junction& j = seedOf(c.groups[i]);
      const int from_path = c.paths[i], to_path = c.paths[i + 1];
      path_length += along(anchor, anchorOn(m, j, from_path));
      const PlanarPose pl = placement(m, poses, j);
      T = compose(from_path < to_path ? pl : inverse(pl), T);
      lengths += std::hypot(j.s, j.y);
      anchor = anchorOn(m, j, to_path);
    }
    path_length += along(anchor, anchorOn(m, own, hi));
    placementOffset(placement(m, poses, own), T, {poses.pose.at(anchorOn(m, own, lo))},
                    {poses.pose.at(anchorOn(m, own, hi))}, &c.dpos, &c.dyaw);
    return c.dpos <= o.consensus_distance + o.consensus_relative * lengths + o.odometry_drift * path_length &&
           c.dyaw <= o.consensus_heading + o.odometry_drift * path_length;
  }

  // A chain through `h` that agrees with h's placement without using `g`.
  bool confirmedWithout(std::size_t h, std::size_t g) const {
    for (const Chain& c : agree[h])
      if (std::find(c.groups.begin(), c.groups.end(), g) == c.groups.end()) return true;
    return false;
  }

  // The chain that rejects group g: no chain agrees with g and this one, whose
  // junctions other chains confirm, contradicts it. nullptr: g stands.
  const Chain* rejecting(std::size_t g) const {
    if (!agree[g].empty()) return nullptr;
    for (const Chain& c : disagree[g]) {
      bool confirmed = true;
      for (const std::size_t h : c.groups) confirmed = confirmed && confirmedWithout(h, g);
      if (confirmed) return &c;
    }
    return nullptr;
  }
};

}  // namespace


std::vector<JunctionCandidate> filterByConsensus(const VisualMemory& m, std::vector<JunctionCandidate> accepted,
                                                 const JunctionFinderOptions& o, JunctionSearchReport* report) {
  if (!o.consensus) return accepted;
  const PathPoses poses(m);
  auto pathsOf = [&](const JunctionCandidate& c) {
    const int a = m.keyImage(c.junction.from).path_id, b = m.keyImage(c.junction.to).path_id;
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_pair;
  for (std::size_t i = 0; i < accepted.size(); ++i) by_pair[pathsOf(accepted[i])].push_back(i);
  // Whether two candidates of one pair of paths place the paths alike.
  auto agreeing = [&](const JunctionCandidate& ci, const JunctionCandidate& cj, double* dpos, double* dyaw) {
    const int lo = pathsOf(ci).first, hi = pathsOf(ci).second;
    placementOffset(placement(m, poses, ci.junction), placement(m, poses, cj.junction),
                    {poses.pose.at(anchorOn(m, ci.junction, lo)), poses.pose.at(anchorOn(m, cj.junction, lo))},
                    {poses.pose.at(anchorOn(m, ci.junction, hi)), poses.pose.at(anchorOn(m, cj.junction, hi))}, dpos,
                    dyaw);
    // The path length between the two candidates' key images, along each path.
    double along = 0.0;
    for (const int ki : {ci.junction.from, ci.junction.to})
      for (const int kj : {cj.junction.from, cj.junction.to})
        if (m.keyImage(ki).path_id == m.keyImage(kj).path_id) along += std::abs(poses.length.at(ki) - poses.length.at(kj));
    const double di = std::hypot(ci.junction.s, ci.junction.y), dj = std::hypot(cj.junction.s, cj.junction.y);
    return *dpos <= o.consensus_distance + o.consensus_relative * (di + dj) + o.odometry_drift * along &&
           *dyaw <= o.consensus_heading + o.odometry_drift * along;
  };
  std::vector<bool> keep(accepted.size(), true);
  auto outvote = [&](std::size_t i, const std::string& reason) {
    keep[i] = false;
    JunctionCandidate c = accepted[i];
    c.accepted = false;
    c.reason = reason;
    if (report) report->outvoted.push_back(c);
  };
  // Stage 1: within each pair of paths.
  std::vector<PairGroup> groups;
  for (const auto& [paths, members] : by_pair) {
    // Support of each candidate: the others that agree with it.
    std::size_t seed = members.front();
    for (const std::size_t i : members) {
      int support = 0;
      for (const std::size_t j : members) {
        double dp = 0.0, dy = 0.0;
        if (i != j && agreeing(accepted[i], accepted[j], &dp, &dy)) ++support;
      }
      accepted[i].support = support;
      const double cost_i = transitionCost(accepted[i].junction.s, accepted[i].junction.y, accepted[i].junction.theta, o);
      const double cost_s =
          transitionCost(accepted[seed].junction.s, accepted[seed].junction.y, accepted[seed].junction.theta, o);
      if (support > accepted[seed].support || (support == accepted[seed].support && cost_i < cost_s)) seed = i;
    }
    PairGroup g;
    g.paths = paths;
    g.seed = seed;
    for (const std::size_t i : members) {
      double dp = 0.0, dy = 0.0;
      if (i == seed || agreeing(accepted[i], accepted[seed], &dp, &dy)) {
        g.members.push_back(i);
        continue;
      }
      outvote(i, "disagrees with the placement of paths " + std::to_string(paths.first) + " and " +
                     std::to_string(paths.second) + " that " + std::to_string(accepted[seed].support + 1) +
                     " candidate(s) agree on, by " + formatValue(dp) + " m and " + formatValue(dy) +
                     " rad: aliasing (a repeated or twin view)?");
    }
    groups.push_back(std::move(g));
  }
  // Stage 2: each pair against the chains of junctions through other paths.
  if (o.chain_max_hops >= 2) {
    const ChainConsensus chains(m, poses, o, accepted, groups);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto [lo, hi] = groups[g].paths;
      const std::string pair = "paths " + std::to_string(lo) + " and " + std::to_string(hi);
      const Chain* against = chains.rejecting(g);
      for (const std::size_t i : groups[g].members) {
        accepted[i].chain_support = static_cast<int>(chains.agree[g].size());
        if (against) {
          outvote(i, "its placement of " + pair + " disagrees with the chain of junctions through paths " +
                         chainText(*against) + ", which other chains confirm, by " + formatValue(against->dpos) +
                         " m and " + formatValue(against->dyaw) + " rad: aliasing (a repeated or twin view)?");
        } else if (chains.agree[g].empty() && !chains.disagree[g].empty() && report) {
          JunctionCandidate c = accepted[i];
          const Chain& d = chains.disagree[g].front();
          c.reason = "its placement of " + pair + " disagrees with the chain of junctions through paths " +
                     chainText(d) + " by " + formatValue(d.dpos) + " m and " + formatValue(d.dyaw) +
                     " rad; no other chain tells which junction is wrong";
          report->contested.push_back(c);
        }
      }
    }
  }
  std::vector<JunctionCandidate> kept;
  for (std::size_t i = 0; i < accepted.size(); ++i)
    if (keep[i]) kept.push_back(accepted[i]);
  return kept;
}

std::vector<SuspectJunction> suspectJunctions(const VisualMemory& memory, const JunctionFinderOptions& options,
                                              int* uncorroborated) {
  options.validate();
  std::vector<JunctionCandidate> stored;
  for (const Junction& j : memory.junctions()) {
    if (!(std::isfinite(j.s) && std::isfinite(j.y) && std::isfinite(j.theta))) continue;
    JunctionCandidate c;
    c.junction = j;
    c.accepted = true;
    stored.push_back(c);
  }
  JunctionFinderOptions o = options;
  o.consensus = true;
  JunctionSearchReport report;
  const std::vector<JunctionCandidate> kept = filterByConsensus(memory, stored, o, &report);
  if (uncorroborated) {
    *uncorroborated = 0;
    for (const auto& c : kept) *uncorroborated += c.corroborated() ? 0 : 1;
  }
  std::vector<SuspectJunction> out;
  for (const auto& c : report.outvoted) out.push_back({c.junction, c.reason});
  for (const auto& c : report.contested) out.push_back({c.junction, c.reason});
  return out;
}

}  // namespace vmnav
