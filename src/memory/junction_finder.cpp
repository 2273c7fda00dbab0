#include "vmnav/memory/junction_finder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "verification_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/core/visp_eigen.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/global_descriptor.h"

namespace vmnav {

void JunctionFinderOptions::validate() const {
  std::ostringstream bad;
  auto add = [&](const char* f, const std::string& v, const char* why) {
    bad << (bad.tellp() > 0 ? "; " : "") << f << " = " << v << " (" << why << ")";
  };
  if (min_matches < 4) add("min_matches", std::to_string(min_matches), "must be >= 4");
  if (min_inliers < 4 || min_inliers > min_matches)
    add("min_inliers", std::to_string(min_inliers), "must be in [4, min_matches]");
  if (!(max_behind_fraction >= 0.0 && max_behind_fraction < 0.5))
    add("max_behind_fraction", formatValue(max_behind_fraction), "must be in [0, 0.5)");
  if (!(min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0))
    add("min_inlier_ratio", formatValue(min_inlier_ratio), "must be in [0, 1]");
  if (!(same_place_distance >= 0.0) || !std::isfinite(same_place_distance))
    add("same_place_distance", formatValue(same_place_distance), "must be finite and >= 0");
  if (!(appearance_margin >= 0.0 && appearance_margin <= 2.0))
    add("appearance_margin", formatValue(appearance_margin), "must be in [0, 2]");
  if (!(same_place_min_inlier_ratio >= 0.0 && same_place_min_inlier_ratio <= 1.0))
    add("same_place_min_inlier_ratio", formatValue(same_place_min_inlier_ratio), "must be in [0, 1]");
  if (!(max_distance > 0.0) || !std::isfinite(max_distance))
    add("max_distance", formatValue(max_distance), "must be finite and > 0");
  if (!(max_turn > 0.0 && max_turn < M_PI / 2)) add("max_turn", formatValue(max_turn), "must be in (0, pi/2)");
  if (!(min_turn_radius >= 0.0) || !std::isfinite(min_turn_radius))
    add("min_turn_radius", formatValue(min_turn_radius), "must be finite and >= 0");
  if (!(turn_cost >= 0.0) || !std::isfinite(turn_cost)) add("turn_cost", formatValue(turn_cost), "must be finite and >= 0");
  if (same_path_min_gap < 0) add("same_path_min_gap", std::to_string(same_path_min_gap), "must be >= 0");
  if (chain_max_hops < 0) add("chain_max_hops", std::to_string(chain_max_hops), "must be >= 0 (0, 1: no chain test)");
  const std::pair<const char*, double> consensus_fields[] = {{"consensus_distance", consensus_distance},
                                                            {"consensus_relative", consensus_relative},
                                                            {"consensus_heading", consensus_heading},
                                                            {"odometry_drift", odometry_drift}};
  for (const auto& [field, value] : consensus_fields)
    if (!(value >= 0.0) || !std::isfinite(value)) add(field, formatValue(value), "must be finite and >= 0");
  if (bad.tellp() > 0) throw InputError("", "JunctionFinderOptions", bad.str());
  matching.validate();
  homography.validate();
}

namespace {

struct Finder {
  const VisualMemory& m;
  const JunctionFinderOptions& o;
  std::map<int, internal::LiftedFeatures> lifted;
  std::map<std::pair<int, int>, JunctionCandidate> cache;
  int pairs_tested = 0;

  const internal::LiftedFeatures& lift(int id) {
    auto it = lifted.find(id);
    if (it == lifted.end())
      it = lifted.emplace(id, internal::liftFeatures(m.keyImage(id).features, m.rig.camera)).first;
    return it->second;
  }

  // Global descriptor similarity of two key images (heading-tolerant), -1 when unknown.
  double appearance(int a, int b) {
    const CentralCamera& cam = m.rig.camera;
    auto descriptor = [&](int id) {
      const KeyImage& k = m.keyImage(id);
      if (!k.global_descriptor.empty()) return k.global_descriptor;
      return k.image.empty() ? cv::Mat() : computeGlobalDescriptor(k.image, cam, m.descriptor_options);
    };
    const cv::Mat da = descriptor(a), db = descriptor(b);
    const cv::Size grid = globalDescriptorGrid(cam, m.descriptor_options);
    if (da.total() != static_cast<std::size_t>(grid.area()) || db.total() != da.total()) return -1.0;
    const bool pano = globalDescriptorIsPanoramic(cam);
    return compareGlobalDescriptors(da, db, grid, pano, pano ? 0 : grid.width / 5).score;
  }

  // The next key image of `id`'s path (else the previous one) and its odometric distance (m).
  std::pair<int, double> pathNeighbour(int id) const {
    const KeyImage& k = m.keyImage(id);
    const VisualPath& p = m.path(k.path_id);
    if (k.index + 1 < p.weight()) {
      const int nb = p.key_ids[k.index + 1];
      return {nb, m.keyImage(nb).odo_from_previous.head<2>().norm()};
    }
    if (k.index > 0) return {p.key_ids[k.index - 1], k.odo_from_previous.head<2>().norm()};
    return {-1, 0.0};
  }

  // True when the plane of the decomposition is the floor: its normal along the
  // robot's vertical and its points below the camera.
  bool floorPlane(const Eigen::Vector3d& nk, const std::vector<Eigen::Vector3d>& key_rays) const {
    const vpHomogeneousMatrix& rMc = m.rig.rMc;
    const Eigen::Matrix3d rRc = rotationOf(rMc);
    const Eigen::Vector3d n_r = rRc * nk.normalized();
    if (std::abs(n_r.z()) < std::cos(0.25)) return false;
    int below = 0;
    for (const auto& r : key_rays) below += (rRc * r).z() < 0.0 ? 1 : 0;
    return below > 0.8 * static_cast<double>(key_rays.size());
  }

  JunctionCandidate evaluate(int from, int to) {
    const auto key = std::make_pair(from, to);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    JunctionCandidate c;
    c.junction.from = from;
    c.junction.to = to;
    c.junction.automatic = true;
    ++pairs_tested;
    const internal::PairEvidence ev = internal::verifyPair(lift(from), lift(to), o.matching, o.homography, o.min_matches);
    c.junction.matches = ev.matches;
    c.junction.inliers = ev.inliers;
    auto reject = [&](const std::string& why) {
      c.reason = why;
      cache.emplace(key, c);
      return c;
    };
    if (ev.matches < o.min_matches)
      return reject(std::to_string(ev.matches) + " matches < " + std::to_string(o.min_matches));
    if (!ev.homography_ok || ev.inliers < o.min_inliers)
      return reject(std::to_string(ev.inliers) + " homography inliers < " + std::to_string(o.min_inliers));
    if (ev.inliers < o.min_inlier_ratio * ev.matches)
      return reject("inlier ratio " + formatValue(static_cast<double>(ev.inliers) / ev.matches) + " < " +
                    formatValue(o.min_inlier_ratio));
    PlanarStateOptions po;
    po.rMc = m.rig.rMc;
    po.dk = m.keyImage(to).dk;
    po.selection.max_behind_fraction = o.max_behind_fraction;
    // current view = from (A), key view = to (B): the state is A's pose in B's robot frame.
    PlanarStateEstimate st = estimatePlanarState(ev.cHk, ev.key_inlier_rays, ev.cur_inlier_rays, po);
    const Eigen::Vector3d& nk_taught = m.keyImage(to).nk;
    if (!st.ok && nk_taught.norm() > 0.5) {
      // Near the identity (two views of one place, the end of a path and the
      // start of the next) the decomposition's normals are noise and none may
      // pass the visibility test: refine from no motion with B's taught plane.
      PlanarStateOptions fixed = po;
      fixed.previous_normal_k = nk_taught.normalized();
      fixed.fix_normal = true;
      const PlanarStateEstimate near = estimatePlanarState(ev.cHk, ev.key_inlier_rays, ev.cur_inlier_rays, fixed);
      if (near.ok) st = near;
    }
    if (!st.ok) return reject("homography decomposition failed: " + st.reason);
    // The floor's distance is known: when the homography's plane is the floor, use
    // the camera height rather than B's dk (which may belong to another plane).
    if (o.use_floor_distance) {
      const double height = m.rig.rMc[2][3];
      if (floorPlane(st.solution.nk, ev.key_inlier_rays) && height > 0.02 && std::abs(height - po.dk) > 1e-9) {
        po.dk = height;
        const PlanarStateEstimate floor = estimatePlanarState(ev.cHk, ev.key_inlier_rays, ev.cur_inlier_rays, po);
        if (floor.ok) st = floor;
      }
    }
    const double s = st.state.s, y = st.state.y, th = st.state.theta;
    c.junction.s = s;
    c.junction.y = y;
    c.junction.theta = th;
    if (!(std::isfinite(s) && std::isfinite(y) && std::isfinite(th))) return reject("non-finite relative pose");
    std::string why;
    if (!admissibleTransition(s, y, th, o, &why)) return reject(why);
    const double d = std::hypot(s, y);
    if (d <= o.same_place_distance && ev.inliers < o.same_place_min_inlier_ratio * ev.matches)
      return reject("same place but only " + std::to_string(ev.inliers) + " of " + std::to_string(ev.matches) +
                    " matches fit the homography (parallax: not the same place)");
    // Appearance must agree with the geometry: if A is closer to B than B's
    // neighbour in its path is, A should look about as much like B as that
    // neighbour does. A homography of a repeated texture (floor tiles seen from
    // places a period apart) fails this.
    const double sim = appearance(from, to);
    c.similarity = sim;
    const auto [nb, nb_distance] = pathNeighbour(to);
    if (nb >= 0 && sim > -1.0 && d <= nb_distance) {
      const double ref = appearance(nb, to);
      c.reference_similarity = ref;
      if (ref > -1.0 && sim < ref - o.appearance_margin)
        return reject("looks less like the target (global similarity " + formatValue(sim) +
                      ") than the target's neighbour " + formatValue(nb_distance) + " m away does (" + formatValue(ref) +
                      ") although estimated closer (" + formatValue(d) + " m): a repeated texture?");
    }
    c.accepted = true;
    cache.emplace(key, c);
    return c;
  }
};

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

namespace {

std::string poseText(double s, double y, double th) {
  std::ostringstream os;
  os << " (s " << s << " m, y " << y << " m, theta " << th << " rad)";
  return os.str();
}

bool pathEdge(const VisualMemory& m, int from, int to) {
  const KeyImage& a = m.keyImage(from);
  const KeyImage& b = m.keyImage(to);
  return a.path_id == b.path_id && b.index == a.index + 1;
}

}  // namespace

bool admissibleTransition(double s, double y, double th, const JunctionFinderOptions& o, std::string* why) {
  auto no = [&](const std::string& reason) {
    if (why) *why = reason + poseText(s, y, th);
    return false;
  };
  if (!(std::isfinite(s) && std::isfinite(y) && std::isfinite(th))) return no("non-finite relative pose");
  const double d = std::hypot(s, y);
  if (d <= o.same_place_distance) {
    if (std::abs(th) > o.max_turn) return no("same place but the heading differs too much");
    return true;
  }
  if (d > o.max_distance) return no("too far");
  const double phi = std::atan2(-y, -s);  // direction of the segment A -> B in B's frame
  if (std::abs(phi) >= M_PI / 2) return no("target not ahead");
  const double a1 = wrapAngle(phi - th), a2 = -phi;
  if (std::abs(a1) > o.max_turn) return no("turn at the start too large (" + formatValue(a1) + " rad)");
  if (std::abs(a2) > o.max_turn) return no("turn at the target too large (" + formatValue(a2) + " rad)");
  if (o.min_turn_radius * (std::tan(std::abs(a1) / 2) + std::tan(std::abs(a2) / 2)) > d)
    return no("the turns do not fit with the minimum turn radius");
  return true;
}

double transitionCost(double s, double y, double th, const JunctionFinderOptions& o) {
  const double d = std::hypot(s, y);
  if (d <= o.same_place_distance) return d + o.turn_cost * std::abs(th);
  const double phi = std::atan2(-y, -s);
  return d + o.turn_cost * (std::abs(wrapAngle(phi - th)) + std::abs(phi));
}

JunctionCandidate evaluateJunction(const VisualMemory& memory, int from, int to, const JunctionFinderOptions& options) {
  options.validate();
  memory.keyImage(from);
  memory.keyImage(to);
  if (memory.rig.camera.width() <= 0) throw InputError("", "camera", "the memory has no valid camera");
  Finder f{memory, options, {}, {}, 0};
  return f.evaluate(from, to);
}

std::vector<Junction> findJunctions(VisualMemory& memory, const JunctionFinderOptions& o, JunctionSearchReport* out) {
  o.validate();
  if (memory.rig.camera.width() <= 0) throw InputError("", "camera", "the memory has no valid camera");
  JunctionSearchReport report;
  Finder f{memory, o, {}, {}, 0};
  // Every accepted candidate, with its (A's path, B's path, direction) group.
  std::vector<JunctionCandidate> accepted;
  std::vector<int> group_of;
  int groups = 0;
  auto consider = [&](const std::vector<std::pair<int, int>>& edges) {
    for (auto [a, b] : edges) {
      if (a == b || pathEdge(memory, a, b)) continue;
      JunctionCandidate c = f.evaluate(a, b);
      if (c.junction.matches >= o.min_matches) report.examined.push_back(c);
      if (c.accepted) {
        accepted.push_back(c);
        group_of.push_back(groups);
      }
    }
    ++groups;
  };
  const auto& paths = memory.paths();
  for (const VisualPath& p : paths) {
    if (p.key_ids.empty()) continue;
    const int last = p.key_ids.back(), first = p.key_ids.front();
    for (const VisualPath& q : paths) {
      const bool same = p.id == q.id;
      if (same && o.same_path_min_gap <= 0) continue;
      std::vector<std::pair<int, int>> leaving, entering;
      for (std::size_t i = 0; i < q.key_ids.size(); ++i) {
        const int c = q.key_ids[i];
        if (same) {
          const int n = static_cast<int>(p.key_ids.size());
          // leaving: last -> c needs c at least `gap` before the end; entering: c -> first, c after the gap.
          if (n - 1 - static_cast<int>(i) >= o.same_path_min_gap) leaving.emplace_back(last, c);
          if (static_cast<int>(i) >= o.same_path_min_gap) entering.emplace_back(c, first);
        } else {
          leaving.emplace_back(last, c);
          entering.emplace_back(c, first);
        }
      }
      consider(leaving);
      consider(entering);
    }
  }
  // Aliasing: candidates must agree with the others between the same two paths.
  // An edge can be a candidate of two groups (P's leaving, Q's entering): the
  // consensus sees it once.
  std::vector<JunctionCandidate> agreed;
  std::vector<int> agreed_group;
  {
    std::vector<JunctionCandidate> unique;
    std::set<std::pair<int, int>> seen;
    for (const auto& c : accepted)
      if (seen.insert({c.junction.from, c.junction.to}).second) unique.push_back(c);
    std::map<std::pair<int, int>, JunctionCandidate> kept;
    for (const auto& c : filterByConsensus(memory, unique, o, &report)) kept.emplace(std::make_pair(c.junction.from, c.junction.to), c);
    for (std::size_t i = 0; i < accepted.size(); ++i) {
      const auto it = kept.find({accepted[i].junction.from, accepted[i].junction.to});
      if (it == kept.end()) continue;
      agreed.push_back(it->second);
      agreed_group.push_back(group_of[i]);
    }
  }
  // Per group, keep the easiest transition: the shortest and straightest.
  std::vector<JunctionCandidate> chosen;
  std::map<int, std::size_t> best;
  for (std::size_t i = 0; i < agreed.size(); ++i) {
    if (!o.one_per_path_pair) {
      chosen.push_back(agreed[i]);
      continue;
    }
    const auto cost = [&](std::size_t k) {
      return transitionCost(agreed[k].junction.s, agreed[k].junction.y, agreed[k].junction.theta, o);
    };
    auto it = best.find(agreed_group[i]);
    if (it == best.end()) best.emplace(agreed_group[i], i);
    else if (cost(i) < cost(it->second)) it->second = i;
  }
  if (o.one_per_path_pair)
    for (const auto& [g, i] : best) chosen.push_back(agreed[i]);
  // An edge chosen for two groups (P's leaving, Q's entering) is listed once.
  std::set<std::pair<int, int>> listed;
  for (const auto& c : chosen)
    if (!c.corroborated() && listed.insert({c.junction.from, c.junction.to}).second)
      report.uncorroborated.push_back(c.junction);
  report.pairs_tested = f.pairs_tested;
  for (const auto& c : chosen)
    if (memory.addJunction(c.junction)) report.added.push_back(c.junction);
  std::vector<Junction> added = report.added;
  if (out) *out = std::move(report);
  return added;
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
