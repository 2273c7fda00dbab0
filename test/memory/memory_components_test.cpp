// Global descriptors, Hypothesis-1 admissibility, options validation and
// localization outcomes on synthetic images (the ORB detector and binary matcher
// the memory uses are tested with the tracking: test/tracking/feature_detector_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "memory_fixtures.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/memory/junction_consensus.h"
#include "vmnav/memory/junction_finder.h"
#include "vmnav/memory/localizer.h"

namespace vmnav {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GlobalDescriptor, PerspectiveIsZeroMeanUnitNormAndGainInvariant) {
  const CameraRig rig = test::smallPinholeRig();
  const cv::Mat img = test::texturedImage(3, 160, 120);
  const cv::Mat d = computeGlobalDescriptor(img, rig.camera);
  ASSERT_EQ(d.type(), CV_32FC1);
  ASSERT_EQ(d.rows, 1);
  EXPECT_EQ(d.cols, 32 * 24);
  EXPECT_NEAR(cv::sum(d)[0], 0.0, 1e-3);
  EXPECT_NEAR(cv::norm(d), 1.0, 1e-5);
  // Brightness and contrast changes do not matter.
  cv::Mat brighter;
  img.convertTo(brighter, CV_8U, 0.7, 40);
  const cv::Mat d2 = computeGlobalDescriptor(brighter, rig.camera);
  EXPECT_GT(compareGlobalDescriptors(d, d2, {32, 24}, false).score, 0.99);
  // Another image is dissimilar; a uniform one gives zeros.
  const cv::Mat other = computeGlobalDescriptor(test::texturedImage(4, 160, 120), rig.camera);
  EXPECT_LT(compareGlobalDescriptors(d, other, {32, 24}, false).score, 0.6);
  EXPECT_EQ(cv::norm(computeGlobalDescriptor(cv::Mat(120, 160, CV_8UC1, cv::Scalar(9)), rig.camera)), 0.0);
  // A horizontal shift is recovered within the allowed shift.
  cv::Mat shifted;
  const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1, 0, 15, 0, 1, 0);  // 15 px = 3 cells
  cv::warpAffine(img, shifted, warp, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const cv::Mat ds = computeGlobalDescriptor(shifted, rig.camera);
  const DescriptorSimilarity sim = compareGlobalDescriptors(ds, d, {32, 24}, false, 5);
  EXPECT_EQ(sim.shift, -3.0);
  EXPECT_GT(sim.score, compareGlobalDescriptors(ds, d, {32, 24}, false, 0).score + 0.1);
  // The input image is left untouched.
  const cv::Mat copy = img.clone();
  computeGlobalDescriptor(img, rig.camera);
  EXPECT_EQ(cv::norm(img, copy, cv::NORM_INF), 0.0);
}

TEST(GlobalDescriptor, BadInputsAndOptions) {
  const CameraRig rig = test::smallPinholeRig();
  EXPECT_NE(messageOf([&] { computeGlobalDescriptor(cv::Mat(), rig.camera); }).find("empty"), std::string::npos);
  EXPECT_NE(messageOf([&] { computeGlobalDescriptor(cv::Mat(120, 160, CV_8UC3), rig.camera); }).find("CV_8UC1"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { computeGlobalDescriptor(cv::Mat(100, 160, CV_8UC1), rig.camera); }).find("160x100"),
            std::string::npos);
  GlobalDescriptorOptions o;
  o.image_width = 2;
  o.blur_sigma = std::nan("");
  o.samples_per_cell = 0;
  const std::string msg = messageOf([&] { o.validate(); });
  for (const char* f : {"image_width = 2", "blur_sigma = nan", "samples_per_cell = 0"})
    EXPECT_NE(msg.find(f), std::string::npos) << msg;
}

// For a catadioptric camera a rotation of the image about the principal point
// (a heading change of the robot) is a circular shift of the panorama.
TEST(GlobalDescriptor, PanoramaTurnsIntoACircularShift) {
  const CameraRig rig = loadCameraRig("catadioptric");
  const auto& p = rig.camera.parameters();
  const cv::Mat mask = rig.camera.fieldOfViewMask();
  cv::Mat img = test::texturedImage(8, p.width, p.height);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
  img.setTo(0, mask == 0);
  const cv::Size grid = globalDescriptorGrid(rig.camera, {});
  EXPECT_TRUE(globalDescriptorIsPanoramic(rig.camera));
  const cv::Mat d = computeGlobalDescriptor(img, rig.camera);
  for (double deg : {-120.0, -45.0, 30.0, 90.0, 170.0}) {
    SCOPED_TRACE(deg);
    cv::Mat rot;
    cv::warpAffine(img, rot, cv::getRotationMatrix2D(cv::Point2f(p.u0, p.v0), deg, 1.0), img.size());
    rot.setTo(0, mask == 0);
    const cv::Mat dr = computeGlobalDescriptor(rot, rig.camera);
    const DescriptorSimilarity sim = compareGlobalDescriptors(dr, d, grid, true);
    EXPECT_GT(sim.score, 0.9);
    // cv rotation by +deg (counter-clockwise on screen) turns the azimuth of
    // the camera frame (x right, y down) by -deg: query column c = key column c + shift.
    EXPECT_NEAR(std::remainder(sim.shift - deg * M_PI / 180.0, 2 * M_PI), 0.0, 2.0 * 2 * M_PI / grid.width);
  }
}

// The memory detects and matches with the tracking's feature stack, with its own
// defaults (those of the former memory/orb_features.h).
TEST(MemoryFeatureOptions, KeepTheMemorysDefaults) {
  for (const FeatureDetectorOptions& o :
       {LocalizerOptions{}.orb, FeatureDetectorOptions::memoryDefaults()}) {
    EXPECT_EQ(o.max_features, 600);
    EXPECT_FALSE(o.bucketing);
    EXPECT_EQ(o.scale_factor, 1.2);
    EXPECT_EQ(o.pyramid_levels, 4);
    EXPECT_EQ(o.edge_threshold.value_or(-1), 19);
    EXPECT_EQ(o.patch_size, 31);
    EXPECT_EQ(o.fast_threshold, 12);
    EXPECT_FALSE(o.erode_mask);
  }
  for (const FeatureMatchOptions& o : {LocalizerOptions{}.matching, JunctionFinderOptions{}.matching}) {
    EXPECT_EQ(o.ratio, 0.8);
    EXPECT_EQ(o.max_distance, 64);
    EXPECT_EQ(o.mode, MatchMode::kUniqueTrain);
  }
  // The localizer names the bad fields of its nested options.
  LocalizerOptions bad;
  bad.orb.max_features = 2;
  bad.matching.max_distance = -1;
  const std::string msg = messageOf([&] { bad.validate(); });
  EXPECT_NE(msg.find("max_features = 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max_distance = -1"), std::string::npos) << msg;
}

TEST(JunctionAdmissibility, ForwardOnlyBoundedTurns) {
  const JunctionFinderOptions o;
  // A behind B on B's line, same heading: admissible.
  EXPECT_TRUE(admissibleTransition(-1.0, 0.0, 0.0, o));
  // Same place, same heading (the paper's "same key image" case).
  EXPECT_TRUE(admissibleTransition(0.02, 0.01, 0.1, o));
  // Same place, turned around.
  EXPECT_FALSE(admissibleTransition(0.0, 0.0, 2.0, o));
  // B behind A.
  std::string why;
  EXPECT_FALSE(admissibleTransition(1.0, 0.0, 0.0, o, &why));
  EXPECT_NE(why.find("not ahead"), std::string::npos) << why;
  // Side by side, parallel lanes 2 m apart: turning 80 deg each way is not admissible.
  EXPECT_FALSE(admissibleTransition(-0.3, 2.0, 0.0, o, &why));
  EXPECT_NE(why.find("turn"), std::string::npos) << why;
  // A gentle lane change over 2 m: admissible; the same over 0.1 m: the arcs do not fit.
  EXPECT_TRUE(admissibleTransition(-2.0, 0.3, 0.0, o));
  EXPECT_FALSE(admissibleTransition(-0.12, 0.08, 0.0, o, &why));
  EXPECT_NE(why.find("radius"), std::string::npos) << why;
  // Heading already pointing at B.
  EXPECT_TRUE(admissibleTransition(-1.0, 0.5, -std::atan2(0.5, 1.0), o));
  // Too far.
  EXPECT_FALSE(admissibleTransition(-5.0, 0.0, 0.0, o));
  EXPECT_FALSE(admissibleTransition(std::nan(""), 0.0, 0.0, o));
  // The straighter transition is the cheaper one.
  EXPECT_LT(transitionCost(-1.1, 0.1, -0.1, o), transitionCost(-0.45, 0.47, -0.96, o));
  JunctionFinderOptions bad;
  bad.min_inliers = 100;  // > min_matches
  bad.max_turn = 2.0;
  bad.turn_cost = -1;
  const std::string msg = messageOf([&] { bad.validate(); });
  for (const char* f : {"min_inliers = 100", "max_turn = 2", "turn_cost = -1"})
    EXPECT_NE(msg.find(f), std::string::npos) << msg;
}

TEST(Localizer, FindsTheKeyImageOrReportsNotFound) {
  const CameraRig rig = test::smallPinholeRig(320, 240, 220.0);
  VisualMemory m(rig);
  std::vector<KeyImage> keys;
  const FeatureDetectorOptions orb = FeatureDetectorOptions::memoryDefaults();
  const cv::Mat detect = featureDetectionMask(rig.camera.fieldOfViewMask(), orb);
  for (unsigned i = 0; i < 12; ++i) {
    KeyImage k;
    k.image = test::texturedImage(50 + i, 320, 240);
    k.features = detectFeatures(k.image, detect, orb);
    keys.push_back(k);
  }
  m.addPath("a", keys);
  const Localizer loc(m);
  // A slightly moved view of key image 7.
  cv::Mat q;
  const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1.02, 0.01, 5, -0.01, 1.02, -3);
  cv::warpAffine(m.keyImage(7).image, q, warp, cv::Size(320, 240), cv::INTER_LINEAR,
                 cv::BORDER_REFLECT);
  const LocalizationResult r = loc.localize(q);
  ASSERT_TRUE(r.found) << r.reason;
  EXPECT_EQ(r.key_id, 7);
  EXPECT_TRUE(r.confident) << r.reason;
  EXPECT_GE(r.score, 30);
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_TRUE(r.candidates.front().verified);
  EXPECT_EQ(r.candidates.front().key_id, 7);
  // A view of nothing in the memory: not found, with a reason, no exception.
  const LocalizationResult none = loc.localize(test::texturedImage(999, 320, 240));
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.key_id, -1);
  EXPECT_FALSE(none.confident);
  EXPECT_NE(none.reason.find("no key image verified"), std::string::npos) << none.reason;
  // A blank image (no features at all) too.
  EXPECT_FALSE(loc.localize(cv::Mat(240, 320, CV_8UC1, cv::Scalar(128))).found);
  // Bad images and options are input errors.
  EXPECT_THROW(loc.localize(cv::Mat(10, 10, CV_8UC1)), InputError);
  LocalizerOptions bad;
  bad.rerank = 0;
  bad.confident_inliers = 3;
  bad.homography.max_iterations = 0;  // nested options are named with the struct's own fields
  const std::string msg = messageOf([&] { bad.validate(); });
  EXPECT_NE(msg.find("homography: RayHomographyOptions: max_iterations = 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rerank = 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("confident_inliers = 3"), std::string::npos) << msg;
  EXPECT_THROW(
      {
        const VisualMemory no_camera;
        const Localizer l(no_camera);
      },
      InputError);
  // Descriptor ranking alone.
  const auto ranked = loc.rankByDescriptor(m.keyImage(3).image);
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(ranked.front().key_id, 3);
  EXPECT_NEAR(ranked.front().global_score, 1.0, 1e-4);
}

TEST(Localizer, AmbiguousPlacesAreNotConfident) {
  const CameraRig rig = test::smallPinholeRig(320, 240, 220.0);
  VisualMemory m(rig);
  const FeatureDetectorOptions orb = FeatureDetectorOptions::memoryDefaults();
  const cv::Mat detect = featureDetectionMask(rig.camera.fieldOfViewMask(), orb);
  auto key = [&](unsigned seed) {
    KeyImage k;
    k.image = test::texturedImage(seed, 320, 240);
    k.features = detectFeatures(k.image, detect, orb);
    return k;
  };
  // The same view taught twice, in two unconnected paths.
  m.addPath("a", {key(1), key(2), key(3), key(4)});
  m.addPath("b", {key(5), key(6), key(3), key(7)});
  // Query: that view with other sensor noise.
  cv::Mat noise(240, 320, CV_8UC1), query;
  cv::RNG(77).fill(noise, cv::RNG::UNIFORM, 0, 10);
  cv::add(m.keyImage(2).image, noise, query);
  const LocalizationResult r = Localizer(m).localize(query);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.key_id == 2 || r.key_id == 6);
  EXPECT_FALSE(r.confident);
  EXPECT_NE(r.reason.find("ambiguous"), std::string::npos) << r.reason;
}

TEST(Localizer, TheAnswerDoesNotDependOnTheThreads) {
  const CameraRig rig = test::smallPinholeRig(320, 240, 220.0);
  VisualMemory m(rig);
  const FeatureDetectorOptions orb = FeatureDetectorOptions::memoryDefaults();
  const cv::Mat detect = featureDetectionMask(rig.camera.fieldOfViewMask(), orb);
  std::vector<KeyImage> keys;
  for (unsigned i = 0; i < 16; ++i) {
    KeyImage k;
    k.image = test::texturedImage(300 + i, 320, 240);
    k.features = detectFeatures(k.image, detect, orb);
    k.global_descriptor = computeGlobalDescriptor(k.image, rig.camera, m.descriptor_options);
    keys.push_back(k);
  }
  m.addPath("a", keys);
  LocalizerOptions one, three;
  one.threads = 1;
  three.threads = 3;
  one.rerank = three.rerank = 8;  // more verifications than threads
  const Localizer sequential(m, one), parallel(m, three);
  for (int target : {2, 9, 15}) {
    cv::Mat q;
    const cv::Mat warp = (cv::Mat_<double>(2, 3) << 1.01, 0.02, 4, -0.02, 1.01, -2);
    cv::warpAffine(m.keyImage(target).image, q, warp, cv::Size(320, 240), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    const LocalizationResult a = sequential.localize(q), b = parallel.localize(q);
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_EQ(a.key_id, target);
    EXPECT_EQ(b.key_id, a.key_id);
    EXPECT_EQ(b.confident, a.confident);
    EXPECT_EQ(b.score, a.score);
    EXPECT_EQ(b.query_features, a.query_features);
    ASSERT_EQ(b.candidates.size(), a.candidates.size());
    for (std::size_t i = 0; i < a.candidates.size(); ++i) {
      EXPECT_EQ(b.candidates[i].key_id, a.candidates[i].key_id);
      EXPECT_EQ(b.candidates[i].inliers, a.candidates[i].inliers);
      EXPECT_EQ(b.candidates[i].matches, a.candidates[i].matches);
      EXPECT_EQ(b.candidates[i].global_score, a.candidates[i].global_score);
    }
  }
  LocalizerOptions bad;
  bad.threads = 0;
  EXPECT_NE(messageOf([&] { bad.validate(); }).find("threads = 0"), std::string::npos);
}

}  // namespace
}  // namespace vmnav

namespace vmnav {
namespace {

// Junction consensus (docs/design.md §2.7.1): candidates between two paths must
// agree on where one path's odometric frame lies in the other's. Two parallel
// lanes 0.4 m apart (P0, P1) and a third path (P2); true candidates with
// estimate noise agree; a candidate aliased one door period (4 m) along the
// lanes and one through a twin poster (turned 90°) are outvoted; a lone
// candidate is kept, with no support.
TEST(JunctionConsensus, OutvotesAliasedCandidates) {
  const CameraRig rig = test::smallPinholeRig();
  VisualMemory m(rig);
  unsigned seed = 500;
  for (int p = 0; p < 3; ++p) {
    std::vector<KeyImage> keys;
    for (int i = 0; i < 12; ++i) {
      KeyImage k = test::texturedKey(++seed, rig);
      k.odo_from_previous = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5, 0.0, 0.0);
      keys.push_back(std::move(k));
    }
    m.addPath("P" + std::to_string(p), std::move(keys));
  }
  // Key i of a lane is at x = 0.5 i in its path's frame; P1's frame is P0's moved by y = +0.4.
  const PlanarPose p1P0{0.0, -0.4, 0.0};
  auto candidate = [&](int from_path, int i, int to_path, int j, const PlanarPose& error) {
    const PlanarPose w_from{0.5 * i, 0.0, 0.0}, w_to{0.5 * j, 0.0, 0.0};
    const PlanarPose toPfrom = from_path == 0 ? p1P0 : inverse(p1P0);  // frame of from's path in to's
    const PlanarPose bPa = compose(compose(inverse(w_to), compose(toPfrom, w_from)), error);
    JunctionCandidate c;
    c.accepted = true;
    c.junction.from = m.paths()[from_path].key_ids[i];
    c.junction.to = m.paths()[to_path].key_ids[j];
    c.junction.s = bPa.x;
    c.junction.y = bPa.y;
    c.junction.theta = bPa.yaw;
    return c;
  };
  std::vector<JunctionCandidate> cands = {
      candidate(0, 11, 1, 10, {0.05, -0.03, 0.02}),   // true, P0 -> P1
      candidate(0, 11, 1, 11, {-0.04, 0.02, -0.03}),  // true
      candidate(0, 11, 1, 9, {0.08, 0.05, 0.04}),     // true
      candidate(1, 3, 0, 4, {-0.06, 0.04, 0.01}),     // true, P1 -> P0
      candidate(0, 11, 1, 3, {-4.0, 0.0, 0.0}),       // aliased: one door period along the lanes
      candidate(1, 2, 0, 3, {0.3, 0.2, 1.57}),        // aliased: a twin poster on a wall at 90°
  };
  JunctionCandidate lone;  // P1 -> P2, nothing else between them
  lone.accepted = true;
  lone.junction.from = m.paths()[1].key_ids.back();
  lone.junction.to = m.paths()[2].key_ids.front();
  lone.junction.s = -0.5;
  lone.junction.y = 0.1;
  lone.junction.theta = 0.2;
  cands.push_back(lone);

  JunctionSearchReport report;
  const std::vector<JunctionCandidate> kept = filterByConsensus(m, cands, JunctionFinderOptions{}, &report);
  ASSERT_EQ(kept.size(), 5u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(kept[i].junction.from, cands[i].junction.from);
    EXPECT_EQ(kept[i].junction.to, cands[i].junction.to);
    EXPECT_EQ(kept[i].support, 3) << i;
  }
  EXPECT_EQ(kept[4].junction.from, lone.junction.from);
  EXPECT_EQ(kept[4].support, 0);
  ASSERT_EQ(report.outvoted.size(), 2u);
  EXPECT_EQ(report.outvoted[0].junction.to, cands[4].junction.to);
  EXPECT_EQ(report.outvoted[1].junction.to, cands[5].junction.to);
  for (const auto& c : report.outvoted) {
    EXPECT_FALSE(c.accepted);
    EXPECT_NE(c.reason.find("aliasing"), std::string::npos) << c.reason;
  }

  // The same audit on stored junctions: the aliased ones are suspect.
  for (const auto& c : cands) ASSERT_TRUE(m.addJunction(c.junction));
  int alone = -1;
  const std::vector<SuspectJunction> suspect = suspectJunctions(m, JunctionFinderOptions{}, &alone);
  ASSERT_EQ(suspect.size(), 2u);
  EXPECT_EQ(suspect[0].junction.to, cands[4].junction.to);
  EXPECT_EQ(suspect[1].junction.to, cands[5].junction.to);
  EXPECT_EQ(alone, 1);

  // Without the test every candidate is kept; bad options are named.
  JunctionFinderOptions off;
  off.consensus = false;
  EXPECT_EQ(filterByConsensus(m, cands, off).size(), cands.size());
  JunctionFinderOptions bad;
  bad.odometry_drift = -1.0;
  bad.consensus_heading = std::numeric_limits<double>::quiet_NaN();
  try {
    bad.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odometry_drift"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("consensus_heading"), std::string::npos) << e.what();
  }
}


// Consensus around cycles of paths (docs/design.md §2.7.1): four paths of a
// square loop, each ending where the next starts, turned 90°. A junction alone
// between its two paths (P0[2] -> P2[0], an alias through a twin view across the
// loop) is rejected because the chains through the other paths contradict it
// and chains confirm each of theirs; the true ones are corroborated by chains.
// On a cycle of three paths with one aliased junction, nothing tells which is
// wrong: all three are kept and listed as contested.
TEST(JunctionConsensus, ChainsRejectAnAliasedJunctionAlone) {
  const CameraRig rig = test::smallPinholeRig();
  VisualMemory m(rig);
  unsigned seed = 900;
  const double side = 4.5;  // each path: 10 key images 0.5 m apart
  std::vector<PlanarPose> wPpath;  // each path's frame in the world: the loop's corners
  for (int p = 0; p < 4; ++p) {
    std::vector<KeyImage> keys;
    for (int i = 0; i < 10; ++i) {
      KeyImage k = test::texturedKey(++seed, rig);
      k.odo_from_previous = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5, 0.0, 0.0);
      keys.push_back(std::move(k));
    }
    m.addPath("P" + std::to_string(p), std::move(keys));
    const double corner[4][2] = {{0, 0}, {side, 0}, {side, side}, {0, side}};
    wPpath.push_back({corner[p][0], corner[p][1], p * M_PI / 2});
  }
  auto world = [&](int path, int i) { return compose(wPpath[path], PlanarPose{0.5 * i, 0.0, 0.0}); };
  auto candidate = [&](int pa, int i, int pb, int j, const PlanarPose& error) {
    const PlanarPose bPa = compose(compose(inverse(world(pb, j)), world(pa, i)), error);
    JunctionCandidate c;
    c.accepted = true;
    c.junction.from = m.paths()[pa].key_ids[i];
    c.junction.to = m.paths()[pb].key_ids[j];
    c.junction.s = bPa.x;
    c.junction.y = bPa.y;
    c.junction.theta = bPa.yaw;
    return c;
  };
  JunctionCandidate alias;  // P0[2] placed 0.6 m behind P2[0] (they are 4.9 m apart)
  alias.accepted = true;
  alias.junction.from = m.paths()[0].key_ids[2];
  alias.junction.to = m.paths()[2].key_ids[0];
  alias.junction.s = -0.6;
  alias.junction.y = 0.3;
  alias.junction.theta = 0.05;
  const std::vector<JunctionCandidate> ring = {
      candidate(0, 9, 1, 0, {0.03, -0.02, 0.01}), candidate(1, 9, 2, 0, {-0.02, 0.03, -0.02}),
      candidate(2, 9, 3, 0, {0.02, 0.02, 0.02}), candidate(3, 9, 0, 0, {-0.03, -0.01, -0.01})};

  // The true loop alone: every junction corroborated by the chain round the rest.
  JunctionSearchReport clean;
  const std::vector<JunctionCandidate> loop = filterByConsensus(m, ring, JunctionFinderOptions{}, &clean);
  ASSERT_EQ(loop.size(), 4u);
  for (const auto& c : loop) {
    EXPECT_EQ(c.support, 0);
    EXPECT_EQ(c.chain_support, 1);
    EXPECT_TRUE(c.corroborated());
  }
  EXPECT_TRUE(clean.outvoted.empty());
  EXPECT_TRUE(clean.contested.empty());

  // With the alias: it is rejected, naming a chain; the true ones stay corroborated.
  std::vector<JunctionCandidate> cands = ring;
  cands.push_back(alias);
  JunctionSearchReport report;
  const std::vector<JunctionCandidate> kept = filterByConsensus(m, cands, JunctionFinderOptions{}, &report);
  ASSERT_EQ(kept.size(), 4u);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].junction.to, ring[i].junction.to);
    EXPECT_GE(kept[i].chain_support, 1) << i;
  }
  ASSERT_EQ(report.outvoted.size(), 1u);
  EXPECT_EQ(report.outvoted[0].junction.from, alias.junction.from);
  EXPECT_NE(report.outvoted[0].reason.find("chain of junctions through paths 0 -> "), std::string::npos)
      << report.outvoted[0].reason;
  EXPECT_TRUE(report.contested.empty());
  // Without the chain test the alias stands, alone between P0 and P2.
  JunctionFinderOptions pairs_only;
  pairs_only.chain_max_hops = 0;
  EXPECT_EQ(filterByConsensus(m, cands, pairs_only).size(), 5u);

  // A cycle of three paths (P0, P1, P2) with the alias: undecidable, all contested.
  JunctionSearchReport three;
  const std::vector<JunctionCandidate> triangle =
      filterByConsensus(m, {ring[0], ring[1], alias}, JunctionFinderOptions{}, &three);
  EXPECT_EQ(triangle.size(), 3u);
  EXPECT_TRUE(three.outvoted.empty());
  EXPECT_EQ(three.contested.size(), 3u);
  for (const auto& c : three.contested)
    EXPECT_NE(c.reason.find("no other chain tells which junction is wrong"), std::string::npos) << c.reason;

  // The audit of stored junctions names the alias.
  for (const auto& c : cands) ASSERT_TRUE(m.addJunction(c.junction));
  int alone = -1;
  const std::vector<SuspectJunction> suspect = suspectJunctions(m, JunctionFinderOptions{}, &alone);
  ASSERT_EQ(suspect.size(), 1u);
  EXPECT_EQ(suspect[0].junction.from, alias.junction.from);
  EXPECT_EQ(alone, 0);
  JunctionFinderOptions bad;
  bad.chain_max_hops = -1;
  EXPECT_THROW(bad.validate(), InputError);
}

}  // namespace
}  // namespace vmnav
