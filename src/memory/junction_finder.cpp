#include "vmnav/memory/junction_finder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "core/option_errors_internal.h"
#include "verification_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/core/visp_eigen.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/global_descriptor.h"
#include "vmnav/memory/junction_consensus.h"

namespace vmnav {

void JunctionFinderOptions::validate() const {
  internal::OptionErrors e("JunctionFinderOptions");
  auto finiteAtLeast0 = [](double v) { return std::isfinite(v) && v >= 0.0; };
  e.require(min_matches >= 4, "min_matches", min_matches, ">= 4");
  e.require(min_inliers >= 4 && min_inliers <= min_matches, "min_inliers", min_inliers, "in [4, min_matches]");
  e.require(max_behind_fraction >= 0.0 && max_behind_fraction < 0.5, "max_behind_fraction", max_behind_fraction,
            "in [0, 0.5)");
  e.require(min_inlier_ratio >= 0.0 && min_inlier_ratio <= 1.0, "min_inlier_ratio", min_inlier_ratio, "in [0, 1]");
  e.require(finiteAtLeast0(same_place_distance), "same_place_distance", same_place_distance, "finite and >= 0");
  e.require(appearance_margin >= 0.0 && appearance_margin <= 2.0, "appearance_margin", appearance_margin, "in [0, 2]");
  e.require(same_place_min_inlier_ratio >= 0.0 && same_place_min_inlier_ratio <= 1.0, "same_place_min_inlier_ratio",
            same_place_min_inlier_ratio, "in [0, 1]");
  e.require(std::isfinite(max_distance) && max_distance > 0.0, "max_distance", max_distance, "finite and > 0");
  e.require(max_turn > 0.0 && max_turn < M_PI / 2, "max_turn", max_turn, "in (0, pi/2)");
  e.require(finiteAtLeast0(min_turn_radius), "min_turn_radius", min_turn_radius, "finite and >= 0");
  e.require(finiteAtLeast0(turn_cost), "turn_cost", turn_cost, "finite and >= 0");
  e.require(same_path_min_gap >= 0, "same_path_min_gap", same_path_min_gap, ">= 0");
  e.require(chain_max_hops >= 0, "chain_max_hops", chain_max_hops, ">= 0 (0, 1: no chain test)");
  e.require(finiteAtLeast0(consensus_distance), "consensus_distance", consensus_distance, "finite and >= 0");
  e.require(finiteAtLeast0(consensus_relative), "consensus_relative", consensus_relative, "finite and >= 0");
  e.require(finiteAtLeast0(consensus_heading), "consensus_heading", consensus_heading, "finite and >= 0");
  e.require(finiteAtLeast0(odometry_drift), "odometry_drift", odometry_drift, "finite and >= 0");
  e.nested("matching", matching);
  e.nested("homography", homography);
  e.throwIfAny();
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

}  // namespace vmnav
