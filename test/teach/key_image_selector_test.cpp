#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../tracking/tracking_scenes.h"
#include "vmnav/core/error.h"
#include "vmnav/teach/key_image_selector.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/pattern_correspondence_source.h"

namespace vmnav {
namespace {

// Independent check of Hypothesis 2 between two stored key images: their stored
// features matched from scratch, verified by the ray homography.
int verifiedBetween(const CentralCamera& cam, const KeyFeatures& a, const KeyFeatures& b) {
  const auto m = matchFeatures(a, b);
  std::vector<Eigen::Vector3d> ra, rb;
  for (const auto& d : m) {
    ra.push_back(*cam.lift(Eigen::Vector2d(a.keypoints[d.queryIdx].pt.x, a.keypoints[d.queryIdx].pt.y)));
    rb.push_back(*cam.lift(Eigen::Vector2d(b.keypoints[d.trainIdx].pt.x, b.keypoints[d.trainIdx].pt.y)));
  }
  if (ra.size() < 4) return 0;
  const auto h = estimateRayHomography(rb, ra);
  return h.ok ? h.num_inliers : 0;
}

struct Drive {
  std::vector<KeyImageDecision> keys;
  int frames = 0;
};

// The textured corridor with every texture's contrast scaled by `gain` about
// mid-grey (0: a uniform grey corridor, no feature at all).
test::RayCastScene dimCorridor(double gain) {
  const test::RayCastScene bright = test::texturedCorridor();
  test::RayCastScene s;
  for (const auto& q : bright.quads) {
    cv::Mat t;
    q.mips.front().convertTo(t, CV_8U, gain, 128.0 * (1.0 - gain));
    s.quads.emplace_back(q.origin, q.u, q.v, t);
  }
  return s;
}

// Teach drive through `scene` (default: the textured corridor): `pose(k)` gives
// the robot pose of frame k (k < n); with `step_m` > 0 the selector is given the
// path length k × step_m.
template <typename PoseFn>
Drive teach(const CameraRig& rig, CorrespondenceSource& src, const KeyImageSelectorOptions& o,
            int n, PoseFn pose, const test::RayCastScene& scene = test::texturedCorridor(),
            double step_m = 0.0) {
  test::RayCastRenderer renderer(rig.camera, 1);
  KeyImageSelector sel(rig.camera, src, o);
  Drive d;
  for (int k = 0; k < n; ++k) {
    Frame f{k, 0.2 * k, renderer.render(scene, pose(k) * rig.rMc)};
    KeyImageDecision dec =
        step_m > 0 ? sel.process(f, step_m * k) : sel.process(f);
    if (std::getenv("VMNAV_VERBOSE"))
      std::printf("frame %d: verified %d surviving %d ref %d matched %d lost %d%s\n", k,
                  sel.status().verified, sel.status().surviving, sel.status().reference,
                  sel.status().matched, sel.status().lost,
                  dec.store ? " STORE" : "");
    if (dec.store) d.keys.push_back(dec);
    ++d.frames;
  }
  for (auto& last : sel.finish()) d.keys.push_back(last);
  EXPECT_EQ(sel.keyImageCount(), static_cast<int>(d.keys.size()));
  return d;
}

TEST(KeyImageSelector, OptionsValidation) {
  KeyImageSelectorOptions o;
  EXPECT_NO_THROW(o.validate());
  o.min_count = 2;
  o.border_margin = -1;
  o.min_surviving_fraction = 2;
  o.min_spacing = -0.1;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("min_count"), std::string::npos) << m;
    EXPECT_NE(m.find("border_margin"), std::string::npos) << m;
    EXPECT_NE(m.find("min_surviving_fraction"), std::string::npos) << m;
    EXPECT_NE(m.find("min_spacing"), std::string::npos) << m;
  }
  KeyImageSelectorOptions p;
  p.min_poor_count = p.min_count + 1;
  EXPECT_THROW(p.validate(), InputError);
  p.min_poor_count = 3;
  EXPECT_THROW(p.validate(), InputError);
}

// A featureless corridor: every frame fails Hypothesis 2. Key image selection
// must not collapse to one key image per frame: the spacing bound holds, every
// key image after the first is flagged, and the path still ends on its last frame.
TEST(KeyImageSelector, FeaturelessSceneKeepsTheSpacingBound) {
  const CameraRig rig = loadCameraRig("perspective");
  FeatureCorrespondenceSource src(rig.camera);
  KeyImageSelectorOptions o;
  const double step = 0.04;  // m per frame
  const int n = 101;         // 4 m
  const Drive d = teach(rig, src, o, n, [&](int k) { return test::robotPose(step * k, 0.0, 0.0); },
                        dimCorridor(0.0), step);
  std::printf("featureless 4 m corridor: %zu key images at frames", d.keys.size());
  for (const auto& k : d.keys) std::printf(" %d", k.frame_index);
  std::printf("\n");
  ASSERT_GE(d.keys.size(), 2u);
  EXPECT_EQ(d.keys.back().frame_index, n - 1);
  // At most one key image per min_spacing of path, plus the final one.
  EXPECT_LE(d.keys.size(), static_cast<std::size_t>(std::floor(step * (n - 1) / o.min_spacing)) + 2);
  for (std::size_t i = 1; i < d.keys.size(); ++i) {
    EXPECT_FALSE(d.keys[i].hypothesis2) << "key image " << i;
    if (i + 1 < d.keys.size())
      EXPECT_GE(d.keys[i].path_length_m - d.keys[i - 1].path_length_m, o.min_spacing - 1e-9) << "key image " << i;
  }
}

// A dim, low-contrast corridor where no frame has min_count verified
// correspondences with the previous key image, but tracking still holds with
// min_poor_count: key images are spaced as far as tracking allows (not one per
// frame, not one per min_spacing), each verifies against the previous one with
// min_poor_count (independent check), and they are flagged.
TEST(KeyImageSelector, PoorSceneKeyImagesStayApartAndVerify) {
  const CameraRig rig = loadCameraRig("perspective");
  FeatureCorrespondenceSource src(rig.camera);
  KeyImageSelectorOptions o;
  o.min_count = 400;  // more than this scene ever gives: Hypothesis 2 as stated cannot hold
  o.min_poor_count = 30;
  const double step = 0.04;
  const int n = 151;  // 6 m
  const Drive d = teach(rig, src, o, n, [&](int k) { return test::robotPose(step * k, 0.0, 0.0); },
                        dimCorridor(0.25), step);
  std::printf("low-contrast 6 m corridor: %zu key images at frames", d.keys.size());
  for (const auto& k : d.keys) std::printf(" %d (%d)", k.frame_index, k.verified_matches);
  std::printf("\n");
  ASSERT_GE(d.keys.size(), 2u);
  EXPECT_LT(d.keys.size(), static_cast<std::size_t>(step * (n - 1) / o.min_spacing) / 2);
  for (std::size_t i = 1; i + 1 < d.keys.size(); ++i) {
    EXPECT_FALSE(d.keys[i].hypothesis2) << "key image " << i;
    EXPECT_GE(d.keys[i].verified_matches, o.min_poor_count) << "key image " << i;
    EXPECT_GE(verifiedBetween(rig.camera, d.keys[i - 1].features, d.keys[i].features), o.min_poor_count)
        << "key images " << i - 1 << " and " << i;
  }
}

// Straight 10 m corridor drive, perspective camera, 4 cm per frame.
TEST(KeyImageSelector, StraightCorridorPerspective) {
  const CameraRig rig = loadCameraRig("perspective");
  FeatureCorrespondenceSource src(rig.camera);
  KeyImageSelectorOptions o;
  const Drive d = teach(rig, src, o, 251, [](int k) { return test::robotPose(0.04 * k, 0.0, 0.0); });
  ASSERT_GE(d.keys.size(), 2u);
  EXPECT_EQ(d.keys.front().frame_index, 0);
  EXPECT_EQ(d.keys.back().frame_index, 250);
  std::printf("straight 10 m corridor, perspective: %zu key images at frames", d.keys.size());
  for (const auto& k : d.keys) std::printf(" %d", k.frame_index);
  std::printf("\n  verified with previous:");
  for (std::size_t i = 1; i < d.keys.size(); ++i) {
    EXPECT_GT(d.keys[i].frame_index, d.keys[i - 1].frame_index);
    EXPECT_TRUE(d.keys[i].hypothesis2) << "key image " << i;
    EXPECT_GE(d.keys[i].verified_matches, o.min_count) << "key image " << i;
    const int v = verifiedBetween(rig.camera, d.keys[i - 1].features, d.keys[i].features);
    std::printf(" %d", v);
    EXPECT_GE(v, o.min_count) << "key images " << i - 1 << " and " << i;
    EXPECT_TRUE(d.keys[i].features.consistent());
    EXPECT_FALSE(d.keys[i].image.empty());
  }
  std::printf("\n");
  // Plausible spacing for a forward camera in a 2 m wide corridor (the paper
  // stored 15 key images over about 10 m).
  EXPECT_GE(d.keys.size(), 5u);
  EXPECT_LE(d.keys.size(), 60u);
}

// A curved drive with the pattern source: the same guarantees hold.
TEST(KeyImageSelector, CurvedDriveWithPatterns) {
  const CameraRig rig = loadCameraRig("perspective");
  PatternCorrespondenceSource src(rig.camera);
  KeyImageSelectorOptions o;
  o.min_count = 24;  // 6 patterns × 12 points at most
  o.min_surviving_fraction = 0.4;
  const Drive d = teach(rig, src, o, 101, [](int k) {
    const double t = k / 100.0;
    return test::robotPose(3.0 * t, 0.3 * std::sin(M_PI * t), 0.25 * std::cos(M_PI * t) * M_PI * 0.3 / 3.0);
  });
  ASSERT_GE(d.keys.size(), 2u);
  std::printf("curved 3 m drive, patterns: %zu key images at frames", d.keys.size());
  for (const auto& k : d.keys) std::printf(" %d (%d)", k.frame_index, k.verified_matches);
  std::printf("\n");
  for (std::size_t i = 1; i < d.keys.size(); ++i) {
    EXPECT_GE(verifiedBetween(rig.camera, d.keys[i - 1].features, d.keys[i].features), o.min_count)
        << "key images " << i - 1 << " and " << i;
  }
}

}  // namespace
}  // namespace vmnav
