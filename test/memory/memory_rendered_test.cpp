// Junctions and localization on views rendered in the default world
// (share/worlds/default.yaml, share/paths/default.yaml), for the perspective and
// the catadioptric camera presets.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "vmnav/core/data_dir.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/junction_finder.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Scene {
  World world;
  std::vector<TaughtPath> paths;
};

const Scene& scene() {
  static const Scene s{loadWorld("default"), loadPaths("default")};
  return s;
}

// The pose at arc length `s` of a densely sampled path.
Pose2D poseAt(const std::vector<PathSample>& samples, double s) {
  auto it = std::lower_bound(samples.begin(), samples.end(), s,
                             [](const PathSample& a, double v) { return a.s < v; });
  if (it == samples.end()) it = samples.end() - 1;
  return Pose2D{it->p.x(), it->p.y(), it->heading};
}

// `b` expressed in the frame of `a`: (dx, dy, dyaw).
Eigen::Vector3d relative(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw)};
}

vpHomogeneousMatrix cameraPose(const Pose2D& p, const CameraRig& rig) { return toHomogeneous(p) * rig.rMc; }

FeatureDetectorOptions keyOrb() {
  FeatureDetectorOptions o = FeatureDetectorOptions::memoryDefaults();
  o.max_features = 600;
  return o;
}

// A memory of the default paths, key images every `spacing` metres, their true
// poses in `truth` (by key id; never stored in the memory), dk estimated from
// the homography with the previous key image and the odometry (docs/design.md §2.3).
struct Taught {
  VisualMemory memory;
  std::map<int, Pose2D> truth;
  std::vector<std::vector<double>> key_s;  // per path: arc length of each key image (m)
  std::vector<std::vector<PathSample>> samples;
  double spacing = 0.0;
};

double estimateDk(const VisualMemory& m, const KeyImage& cur, const KeyImage& key, const Eigen::Vector3d& odo_key_to_cur) {
  const CentralCamera& cam = m.rig.camera;
  const auto matches = matchDescriptors(cur.features.descriptors, key.features.descriptors,
                                        FeatureMatchOptions::memoryDefaults());
  std::vector<Eigen::Vector3d> cr, kr;
  for (const auto& mt : matches) {
    const auto a = cam.lift(Eigen::Vector2d(cur.features.keypoints[mt.queryIdx].pt.x, cur.features.keypoints[mt.queryIdx].pt.y));
    const auto b = cam.lift(Eigen::Vector2d(key.features.keypoints[mt.trainIdx].pt.x, key.features.keypoints[mt.trainIdx].pt.y));
    if (a && b) cr.push_back(*a), kr.push_back(*b);
  }
  if (cr.size() < 12) return 1.0;
  const RayHomographyResult h = estimateRayHomography(cr, kr);
  if (!h.ok) return 1.0;
  std::vector<Eigen::Vector3d> ci, ki;
  for (std::size_t i = 0; i < cr.size(); ++i)
    if (h.inliers[i]) ci.push_back(cr[i]), ki.push_back(kr[i]);
  PlanarStateOptions po;
  po.rMc = m.rig.rMc;
  po.dk = 1.0;
  const PlanarStateEstimate st = estimatePlanarState(h.cHk, ki, ci, po);
  const double scaled = std::hypot(st.state.s, st.state.y);
  if (!st.ok || scaled < 1e-3) return 1.0;
  return std::clamp(odo_key_to_cur.head<2>().norm() / scaled, 0.2, 20.0);
}

// The default paths P0 -> P1 -> P2 -> P0 (each ends where the next starts), plus
// Q: from the north of room A south along x = 1 (crossing P2), then east to
// (3.0, 3.8), where it joins P0 half-way (P0 turns east along y = 3.8 there).
std::vector<TaughtPath> taughtPaths() {
  std::vector<TaughtPath> paths = scene().paths;
  TaughtPath q;
  q.name = "Q";
  q.waypoints = {{1.0, 6.6}, {1.0, 3.8}, {3.0, 3.8}};
  q.turn_radius = 0.7;
  paths.push_back(q);
  return paths;
}

// Key images every ~`spacing` m from `start_offset` m after the start to the end:
// the first key image of a path is not the last one of the previous path.
Taught teach(const CameraRig& rig, double spacing, double start_offset) {
  Taught t{VisualMemory(rig), {}, {}, {}, spacing};
  const cv::Mat mask = featureDetectionMask(rig.camera.fieldOfViewMask(), keyOrb());
  for (const TaughtPath& path : taughtPaths()) {
    const auto samples = samplePath(path, 0.01);
    const double len = samples.back().s;
    const int n = std::max(2, static_cast<int>(std::round((len - start_offset) / spacing)) + 1);
    std::vector<KeyImage> keys;
    std::vector<Pose2D> poses;
    std::vector<double> ss;
    for (int i = 0; i < n; ++i) {
      const double s = start_offset + (len - start_offset) * i / (n - 1);
      const Pose2D p = poseAt(samples, s);
      KeyImage k;
      k.image = renderView(scene().world, rig, cameraPose(p, rig));
      k.features = detectFeatures(k.image, mask, keyOrb());
      if (i > 0) k.odo_from_previous = relative(poses.back(), p);
      keys.push_back(std::move(k));
      poses.push_back(p);
      ss.push_back(s);
    }
    // Plane distances: key i's from the pair (current i-1, key i); the first from (current 1, key 0).
    for (int i = 0; i < n; ++i) {
      const int other = i == 0 ? 1 : i - 1;
      keys[i].dk = estimateDk(t.memory, keys[other], keys[i], relative(poses[i], poses[other]));
      keys[i].dk_estimated = true;
    }
    const int pid = t.memory.addPath(path.name, std::move(keys));
    const auto& ids = t.memory.path(pid).key_ids;
    for (int i = 0; i < n; ++i) t.truth[ids[i]] = poses[i];
    t.key_s.push_back(ss);
    t.samples.push_back(samples);
  }
  return t;
}

// True admissibility of a junction: the finder's criteria on the true poses,
// with tolerances for the estimation errors.
bool trulyAdmissible(const Pose2D& from, const Pose2D& to, const JunctionFinderOptions& o, std::string* why) {
  const Eigen::Vector3d r = relative(to, from);  // `from` in `to`'s frame
  JunctionFinderOptions lenient = o;
  lenient.max_turn = o.max_turn + 10 * kDeg;
  lenient.min_turn_radius = 0.0;
  lenient.same_place_distance = o.same_place_distance + 0.15;
  lenient.max_distance = o.max_distance + 0.5;
  std::ostringstream os;
  os << "true pose of from in to's frame: s " << r.x() << " y " << r.y() << " theta " << r.z();
  *why = os.str();
  return admissibleTransition(r.x(), r.y(), r.z(), lenient);
}

void checkJunctions(const Taught& t, const JunctionFinderOptions& o) {
  VisualMemory m = t.memory;
  JunctionSearchReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Junction> added = findJunctions(m, o, &report);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  junction search: " << report.pairs_tested << " pairs in " << secs << " s, " << added.size()
            << " junctions\n";
  if (std::getenv("VMNAV_TEST_VERBOSE"))
    for (const JunctionCandidate& c : report.examined) {
      const KeyImage& a = m.keyImage(c.junction.from);
      const KeyImage& b = m.keyImage(c.junction.to);
      std::string why;
      trulyAdmissible(t.truth.at(c.junction.from), t.truth.at(c.junction.to), o, &why);
      std::cout << "    examined " << m.path(a.path_id).name << ":" << a.index << " -> " << m.path(b.path_id).name << ":"
                << b.index << " " << c.junction.inliers << "/" << c.junction.matches << " sim " << c.similarity << " ref "
                << c.reference_similarity << (c.accepted ? " ACCEPTED " : " ")
                << c.reason << " | " << why << "\n";
    }
  for (const Junction& j : added) {
    const KeyImage& a = m.keyImage(j.from);
    const KeyImage& b = m.keyImage(j.to);
    std::string why;
    const bool ok = trulyAdmissible(t.truth.at(j.from), t.truth.at(j.to), o, &why);
    std::cout << "    " << m.path(a.path_id).name << ":" << a.index << " -> " << m.path(b.path_id).name << ":"
              << b.index << "  " << j.inliers << "/" << j.matches << "  est s " << j.s << " y " << j.y << " th "
              << j.theta << " | " << why << "\n";
    EXPECT_TRUE(ok) << "false junction " << j.from << " -> " << j.to << ": " << why;
  }
  // Expected: each default path's end joins the next path near its start (the
  // default paths chain P0 -> P1 -> P2 -> P0), and Q's end joins P0 half-way,
  // on its eastbound leg (mid-path junction, paper Fig. 3).
  const auto& paths = m.paths();
  auto junctionTo = [&](const VisualPath& a, const std::string& b_name, int max_index) -> const Junction* {
    for (const Junction& j : added) {
      const KeyImage& to = m.keyImage(j.to);
      if (j.from == a.key_ids.back() && m.path(to.path_id).name == b_name && to.index <= max_index) return &j;
    }
    return nullptr;
  };
  const std::map<std::string, std::string> next = {{"P0", "P1"}, {"P1", "P2"}, {"P2", "P0"}};
  for (const VisualPath& a : paths) {
    if (!next.count(a.name)) continue;
    EXPECT_NE(junctionTo(a, next.at(a.name), 2), nullptr)
        << "no junction from the end of " << a.name << " to the start of " << next.at(a.name);
  }
  const VisualPath& q = paths.back();
  ASSERT_EQ(q.name, "Q");
  const Junction* mid = junctionTo(q, "P0", 1000);
  ASSERT_NE(mid, nullptr) << "no junction from the end of Q into P0";
  const Pose2D target = t.truth.at(mid->to);
  EXPECT_GT(m.keyImage(mid->to).index, 2) << "Q should join P0 half-way";
  EXPECT_NEAR(target.y, 3.8, 0.15) << "Q should join P0 on its eastbound leg";
  EXPECT_LT(std::abs(wrapAngle(target.yaw)), 25 * kDeg);
  // Nothing enters Q (no path leads to its start): only Q's key images reach everything.
  const ConnectivityReport c = m.connectivity();
  EXPECT_FALSE(c.strongly_connected);
  // Q is a chain: each of its key images is its own component and only Q[0] reaches everything.
  EXPECT_EQ(c.num_key_images_with_unreachable_goals, static_cast<int>(m.size()) - 1) << c.summary;
  EXPECT_EQ(c.components.size(), static_cast<std::size_t>(q.weight()) + 1) << c.summary;
  for (int id : q.key_ids) EXPECT_FALSE(m.canReach(paths[0].key_ids.front(), id));
  EXPECT_TRUE(m.planRoute(q.key_ids.front(), paths[2].key_ids.back()).found);
  // Without Q the default paths form one strongly connected memory.
  for (const VisualPath& a : paths)
    for (const VisualPath& b : paths)
      if (a.name != "Q" && b.name != "Q") {
        EXPECT_TRUE(m.canReach(a.key_ids.front(), b.key_ids.back()));
      }
  // Without the junctions nothing is connected.
  EXPECT_FALSE(t.memory.connectivity().strongly_connected);
}

struct QueryStats {
  int total = 0, good = 0, found = 0, confident = 0;
  int heading_good = 0;  // panoramas: heading relative to the key image within 15 deg
  double max_ms = 0.0, sum_ms = 0.0;
};

QueryStats checkLocalization(const Taught& t, int queries, double heading_range, unsigned seed) {
  const CameraRig& rig = t.memory.rig;
  Localizer loc(t.memory);
  std::mt19937 rng(seed);
  QueryStats st;
  const auto& paths = t.memory.paths();
  for (int q = 0; q < queries; ++q) {
    const int p = static_cast<int>(rng() % paths.size());
    const int n = paths[p].weight();
    const int k = static_cast<int>(rng() % (n - 1));
    const double f = std::uniform_real_distribution<double>(0.2, 0.8)(rng);
    const double lateral = std::uniform_real_distribution<double>(-0.2, 0.2)(rng);
    const double dyaw = std::uniform_real_distribution<double>(-heading_range, heading_range)(rng);
    Pose2D pose = poseAt(t.samples[p], t.key_s[p][k] + f * (t.key_s[p][k + 1] - t.key_s[p][k]));
    pose.x += -std::sin(pose.yaw) * lateral;
    pose.y += std::cos(pose.yaw) * lateral;
    pose.yaw = wrapAngle(pose.yaw + dyaw);
    const cv::Mat img = renderView(scene().world, rig, cameraPose(pose, rig));
    const auto t0 = std::chrono::steady_clock::now();
    const LocalizationResult r = loc.localize(img);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    st.max_ms = std::max(st.max_ms, ms);
    st.sum_ms += ms;
    ++st.total;
    st.found += r.found;
    st.confident += r.confident;
    bool good = false;
    std::string detail = r.reason;
    if (r.found) {
      const KeyImage& got = t.memory.keyImage(r.key_id);
      // The right key image (k or k + 1) or a neighbour (k - 1, k + 2) on the query's path...
      good = got.path_id == paths[p].id && got.index >= k - 1 && got.index <= k + 2;
      // ... or, where paths overlap, a key image of another path as close as those.
      if (!good) {
        const Pose2D g = t.truth.at(r.key_id);
        double nearest = 1e9;
        for (const auto& [id, tp] : t.truth) nearest = std::min(nearest, std::hypot(tp.x - pose.x, tp.y - pose.y));
        const double d = std::hypot(g.x - pose.x, g.y - pose.y);
        const bool heading_ok = heading_range > M_PI / 2 || std::abs(wrapAngle(g.yaw - pose.yaw)) < 35 * kDeg;
        good = heading_ok && d <= nearest + 1.05 * t.spacing;
        detail = "got " + paths[got.path_id].name + ":" + std::to_string(got.index) + " at " + std::to_string(d) +
                 " m (nearest key " + std::to_string(nearest) + " m)";
      }
    }
    st.good += good;
    if (r.found) {
      for (const LocalizationCandidate& c : r.candidates)
        if (c.key_id == r.key_id) {
          const double truth = wrapAngle(pose.yaw - t.truth.at(r.key_id).yaw);
          if (std::abs(wrapAngle(c.heading - truth)) < 15 * kDeg) ++st.heading_good;
        }
    }
    if (!good && std::getenv("VMNAV_TEST_VERBOSE"))
      for (const auto& c : r.candidates)
        if (c.verified) {
          const KeyImage& k = t.memory.keyImage(c.key_id);
          const Pose2D g = t.truth.at(c.key_id);
          std::cout << "      cand " << paths[k.path_id].name << ":" << k.index << " d " << std::hypot(g.x - pose.x, g.y - pose.y)
                    << " global " << c.global_score << " matches " << c.matches << " inliers " << c.inliers << "\n";
        }
    if (!good)
      std::cout << "    miss: query near " << paths[p].name << ":" << k << "+" << f << " lateral " << lateral
                << " dyaw " << dyaw / kDeg << " deg: " << (r.found ? "" : "not found: ") << detail << "\n";
  }
  std::cout << "  localization: " << st.good << "/" << st.total << " right key image or neighbour, " << st.found
            << " found, " << st.confident << " confident, heading within 15 deg " << st.heading_good << "; " << st.sum_ms / st.total << " ms mean, " << st.max_ms
            << " ms max\n";
  return st;
}

TEST(MemoryRendered, PerspectiveJunctionsAndLocalization) {
  const CameraRig rig = loadCameraRig("perspective");
  const auto t0 = std::chrono::steady_clock::now();
  const Taught t = teach(rig, 0.5, 0.3);
  std::cout << "  taught " << t.memory.size() << " key images in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  checkJunctions(t, JunctionFinderOptions{});
  const QueryStats st = checkLocalization(t, 100, 10 * kDeg, 7);
  EXPECT_GE(st.good, static_cast<int>(std::ceil(0.95 * st.total)));
}

TEST(MemoryRendered, CatadioptricJunctionsAndLocalizationAnyHeading) {
  const CameraRig rig = loadCameraRig("catadioptric");
  const auto t0 = std::chrono::steady_clock::now();
  const Taught t = teach(rig, 0.6, 0.3);
  std::cout << "  taught " << t.memory.size() << " key images in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  checkJunctions(t, JunctionFinderOptions{});
  const QueryStats st = checkLocalization(t, 100, M_PI, 11);
  EXPECT_GE(st.good, static_cast<int>(std::ceil(0.95 * st.total)));
  // The panorama shift gives the heading relative to the key image.
  EXPECT_GE(st.heading_good, static_cast<int>(std::ceil(0.9 * st.found)));
}

// The end of one taught path and the start of the next, a few millimetres apart
// (the default paths chain end to start): the homography is nearly the identity,
// the decomposition's normals are noise and may fail the visibility test. With
// the target's taught plane normal, the junction is still found, onto the first
// key image of the next path (not its second: nothing else leads to the first).
TEST(MemoryRendered, SamePlaceJunctionUsesTheTaughtNormal) {
  for (const char* preset : {"perspective", "catadioptric"}) {
    const CameraRig rig = loadCameraRig(preset);
    const cv::Mat mask = featureDetectionMask(rig.camera.fieldOfViewMask(), keyOrb());
    const auto samples = samplePath(scene().paths[0], 0.01);
    const double end = samples.back().s;
    auto key = [&](const Pose2D& p) {
      KeyImage k;
      k.image = renderView(scene().world, rig, cameraPose(p, rig));
      k.features = detectFeatures(k.image, mask, keyOrb());
      k.dk = 2.0;
      return k;
    };
    const Pose2D a0 = poseAt(samples, end - 0.5), a1 = poseAt(samples, end);
    Pose2D b0 = a1;  // 3 mm ahead, 0.2 deg to the left
    b0.x += 0.003 * std::cos(a1.yaw);
    b0.y += 0.003 * std::sin(a1.yaw);
    b0.yaw += 0.2 * kDeg;
    VisualMemory m(rig);
    std::vector<KeyImage> pa{key(a0), key(a1)}, pb{key(b0)};
    pa[1].odo_from_previous = relative(a0, a1);
    const vpRotationMatrix R = rig.rMc.getRotationMatrix();
    pb[0].nk = Eigen::Vector3d(-R[2][0], -R[2][1], -R[2][2]);  // the floor, as taught
    const int from = m.path(m.addPath("A", std::move(pa))).key_ids.back();
    const int to = m.path(m.addPath("B", std::move(pb))).key_ids.front();
    const JunctionCandidate c = evaluateJunction(m, from, to);
    std::cout << "  " << preset << ": " << c.junction.inliers << "/" << c.junction.matches << " inliers, s "
              << c.junction.s << " m, y " << c.junction.y << " m, theta " << c.junction.theta << " rad "
              << c.reason << "\n";
    EXPECT_TRUE(c.accepted) << preset << ": " << c.reason;
    const Eigen::Vector3d truth = relative(b0, a1);  // from in to's frame
    EXPECT_NEAR(c.junction.s, truth.x(), 0.01) << preset;
    EXPECT_NEAR(c.junction.y, truth.y(), 0.01) << preset;
    EXPECT_NEAR(c.junction.theta, truth.z(), 0.2 * kDeg) << preset;
  }
}

}  // namespace
}  // namespace vmnav
