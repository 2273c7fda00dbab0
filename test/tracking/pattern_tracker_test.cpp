#include <gtest/gtest.h>

#include <cmath>

#include "tracking_scenes.h"
#include "vmnav/core/error.h"
#include "vmnav/tracking/pattern_correspondence_source.h"
#include "vmnav/tracking/pattern_model.h"
#include "vmnav/tracking/pattern_tracker.h"

namespace vmnav {
namespace {

using test::lookAlong;

using test::PosterSequence;

const PosterSequence& sequence() {
  static const PosterSequence s;
  return s;
}

TEST(PatternModel, BuildsThePaperModel) {
  const auto& s = sequence();
  ASSERT_FALSE(s.images[0].empty());
  PatternModel m = buildPatternModel(s.images[0], s.window);
  ASSERT_TRUE(m.valid) << m.reason;
  EXPECT_EQ(m.points.size(), 64u);
  EXPECT_EQ(m.num_samples, 20);
  EXPECT_EQ(m.profiles.size(), 64u * 20u);
  EXPECT_FALSE(m.polygons.empty());
  for (int j = 0; j < 64; ++j) {
    EXPECT_TRUE(m.window.contains(m.keyPoint(j)));
    EXPECT_GT(m.points[j].slope, 0.f);
    // The line approximates the auto-correlation near 0: C(1 px) ≈ 1 - W.
    const double c1 = patternAutoCorrelation(s.images[0], m, j, 1.0);
    EXPECT_NEAR(patternAutoCorrelation(s.images[0], m, j, 0.0), 1.0, 1e-4);
    EXPECT_LT(c1, 1.0);
  }
  // Well spread: the points cover each quadrant of the window.
  int quad[4] = {0, 0, 0, 0};
  for (const auto& p : m.points) ++quad[(p.offset.x > 0) + 2 * (p.offset.y > 0)];
  for (int q : quad) EXPECT_GE(q, 6);
  // A flat window gives an invalid model with a reason, not an exception.
  cv::Mat flat(200, 200, CV_8U, cv::Scalar(128));
  PatternModel f = buildPatternModel(flat, cv::Rect2f(50, 50, 100, 100));
  EXPECT_FALSE(f.valid);
  EXPECT_FALSE(f.reason.empty());
  PatternModelOptions bad;
  bad.num_samples = 2;
  bad.sample_step = -1;
  try {
    bad.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("num_samples"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sample_step"), std::string::npos);
  }
}

TEST(PatternTracker, FollowsPlanarPatternWithinOnePointFivePixelsRms) {
  const auto& s = sequence();
  PatternModel m = buildPatternModel(s.images[0], s.window);
  ASSERT_TRUE(m.valid);
  PatternTracker tr(m);
  double se = 0.0, max_e = 0.0;
  for (int k = 1; k < 100; ++k) {
    PatternTrackResult r = tr.update(s.images[static_cast<std::size_t>(k)]);
    ASSERT_FALSE(r.lost) << "frame " << k;
    const Eigen::Vector2d t = s.truth(k, m.centre);
    const double e = std::hypot(r.state.x - t.x(), r.state.y - t.y());
    se += e * e;
    max_e = std::max(max_e, e);
  }
  const double rms = std::sqrt(se / 99.0);
  RecordProperty("centre_rms_px", std::to_string(rms));
  std::printf("condensation centre error: RMS %.3f px, max %.3f px\n", rms, max_e);
  EXPECT_LE(rms, 1.5);
}

TEST(PatternTracker, WeightsStayNormalizedAndSeedIsReproducible) {
  const auto& s = sequence();
  PatternModel m = buildPatternModel(s.images[0], s.window);
  PatternTracker a(m), b(m);
  PatternTrackerOptions o;
  o.seed = 99;
  PatternTracker c(m, o);
  bool differs = false;
  for (int k = 1; k < 30; ++k) {
    const auto ra = a.update(s.images[static_cast<std::size_t>(k)]);
    const auto rb = b.update(s.images[static_cast<std::size_t>(k)]);
    const auto rc = c.update(s.images[static_cast<std::size_t>(k)]);
    double sum = 0.0;
    for (double w : a.weights()) {
      EXPECT_GE(w, 0.0);
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_EQ(a.weights().size(), 256u);
    EXPECT_EQ(ra.state.x, rb.state.x);
    EXPECT_EQ(ra.state.y, rb.state.y);
    EXPECT_EQ(ra.state.theta, rb.state.theta);
    EXPECT_EQ(ra.state.s, rb.state.s);
    EXPECT_GT(ra.ess, 0.99);
    EXPECT_LE(ra.ess, 256.0 + 1e-9);
    differs = differs || rc.state.x != ra.state.x;
  }
  EXPECT_TRUE(differs) << "another seed should draw other particles";
}

TEST(PatternTracker, SurvivesThirtyPercentOcclusionForTenFrames) {
  const auto& s = sequence();
  PatternModel m = buildPatternModel(s.images[0], s.window);
  PatternTracker tr(m);
  double max_after = 0.0;
  for (int k = 1; k < 70; ++k) {
    cv::Mat im = s.images[static_cast<std::size_t>(k)].clone();
    const Eigen::Vector2d t = s.truth(k, m.centre);
    if (k >= 30 && k < 40) {
      // A flat occluder over the left 30 % of the pattern's current footprint.
      const cv::Rect occ(static_cast<int>(t.x() - 55), static_cast<int>(t.y() - 60), 33, 120);
      im(occ & cv::Rect(0, 0, im.cols, im.rows)).setTo(cv::Scalar(60));
    }
    PatternTrackResult r = tr.update(im);
    EXPECT_FALSE(r.lost) << "frame " << k;
    const double e = std::hypot(r.state.x - t.x(), r.state.y - t.y());
    if (k >= 30 && k < 40) {
      EXPECT_LT(e, 4.0) << "frame " << k;
      EXPECT_LT(r.match_fraction, 0.9);  // the occluded points do not match
    }
    if (k >= 45) max_after = std::max(max_after, e);
  }
  EXPECT_LT(max_after, 3.0);
}

TEST(PatternTracker, DeclaresLostWithinFiveFramesAfterLeavingTheImage) {
  const auto& s = sequence();
  // A pattern near the left border of the key image.
  PatternModel m = buildPatternModel(s.images[0], cv::Rect2f(40.f, 190.f, 100.f, 100.f));
  ASSERT_TRUE(m.valid) << m.reason;
  PatternTracker tr(m);
  test::RayCastRenderer r(s.cam, 1);
  // Pan right (2.5 px per frame): the pattern slides out on the left.
  // starts_at: the pattern's left edge leaves; left_at: its right edge has left.
  int starts_at = -1, left_at = -1, lost_at = -1;
  for (int k = 1; k < 140; ++k) {
    const double yaw = -0.006 * k;  // rad, turning right
    const Eigen::Vector3d fwd(std::cos(yaw), std::sin(yaw), 0.0);
    const vpHomogeneousMatrix M = lookAlong(Eigen::Vector3d(0, 0, 1), fwd);
    const cv::Mat im = r.render(s.scene, M);
    auto edge = [&](double dx) {
      return test::transfer(s.scene, s.cam, s.poses[0], M,
                            Eigen::Vector2d(m.centre.x + dx, m.centre.y)).has_value();
    };
    if (!edge(-50) && starts_at < 0) starts_at = k;
    if (!edge(50) && left_at < 0) left_at = k;
    PatternTrackResult res = tr.update(im);
    if (res.lost && lost_at < 0) lost_at = k;
    if (lost_at >= 0 && left_at >= 0 && k > left_at + 6) break;
  }
  ASSERT_GT(starts_at, 0);
  ASSERT_GT(left_at, 0);
  ASSERT_GE(lost_at, 0) << "never declared lost";
  std::printf("pattern starts leaving at %d, has left at %d, declared lost at %d\n", starts_at,
              left_at, lost_at);
  EXPECT_LE(lost_at - left_at, 5);
  EXPECT_GE(lost_at, starts_at) << "declared lost while fully inside the image";
}

TEST(PatternScore, FavoursPointsSpreadInPositionAndGradientDirection) {
  PatternModel line, spread;
  for (int i = 0; i < 32; ++i) {
    // Along one vertical edge: one gradient direction, positions on a line.
    line.points.push_back({cv::Point2f(10.f, -40.f + 2.5f * i), 0.f, 0.1f});
    // Around a ring, gradients pointing outwards.
    const float a = static_cast<float>(2 * M_PI * i / 32);
    spread.points.push_back({cv::Point2f(30.f * std::cos(a), 30.f * std::sin(a)), a, 0.1f});
  }
  EXPECT_NEAR(patternScore(line), 0.0, 1e-9);
  EXPECT_GT(patternScore(spread), 100.0);  // 32 points x 1 x 1 x 30 px
  EXPECT_EQ(patternScore(PatternModel{}), 0.0);
}

TEST(PatternCorrespondenceSource, OptionsValidationNamesEveryBadField) {
  EXPECT_NO_THROW(PatternCorrespondenceOptions{}.validate());
  PatternCorrespondenceOptions o;
  o.acquire_search_radius = -1;
  o.acquire_min_scale = 0.0;
  o.acquire_max_scale = std::nan("");
  o.acquire_min_score = 2.0;
  o.refine_iterations = 0;
  o.refine_max_shift = -1.0;
  o.research_interval = -1;
  try {
    o.validate();
    FAIL() << "accepted bad options";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* f : {"acquire_search_radius", "acquire_min_scale", "acquire_max_scale", "acquire_min_score",
                          "refine_iterations", "refine_max_shift", "research_interval"})
      EXPECT_NE(m.find(f), std::string::npos) << f << " not named in: " << m;
  }
}

// A view far from the key image, without the frames in between: the patterns
// moved by far more than the condensation's acquisition spread. The search by
// correlation finds them, and the refined pairs agree with the true transfer.
TEST(PatternCorrespondenceSource, AcquiresPatternsFarFromTheirKeyPosition) {
  const auto& s = sequence();
  const int k = 50;
  double moved = 0.0;
  auto run = [&](const PatternCorrespondenceOptions& o, double& rms, int& good) {
    PatternCorrespondenceSource src(s.cam, o);
    src.setTarget(TrackingTarget{0, s.images[0], {}});
    const CorrespondenceResult r = src.update(s.images[k]);
    double se = 0.0;
    int n = 0;
    good = 0;
    for (std::size_t i = 0; i < r.pairs.size(); ++i) {
      const Eigen::Vector2d t = s.truth(k, r.pairs.key_px[i]);
      const double e = std::hypot(t.x() - r.pairs.cur_px[i].x, t.y() - r.pairs.cur_px[i].y);
      moved = std::max(moved, std::hypot(t.x() - r.pairs.key_px[i].x, t.y() - r.pairs.key_px[i].y));
      se += e * e;
      ++n;
      good += e < 2.0;
    }
    rms = n > 0 ? std::sqrt(se / n) : 1e9;
    return r;
  };
  PatternCorrespondenceOptions searched;
  double rms = 0.0;
  int good = 0;
  const CorrespondenceResult r = run(searched, rms, good);
  std::printf("far view (frame %d, patterns moved up to %.0f px): %zu pairs, RMS %.2f px, %d within 2 px\n", k,
              moved, r.pairs.size(), rms, good);
  ASSERT_FALSE(r.lost) << r.reason;
  EXPECT_GT(moved, 3 * searched.acquire_spread_xy);
  EXPECT_GE(good, 2 * searched.points_per_pattern);
  EXPECT_LE(rms, 1.5);
  // Without the search, the condensation starts at the key positions and misses.
  PatternCorrespondenceOptions blind = searched;
  blind.acquire_search_radius = 0;
  double blind_rms = 0.0;
  int blind_good = 0;
  const CorrespondenceResult b = run(blind, blind_rms, blind_good);
  std::printf("  without the search: %s, %zu pairs, %d within 2 px\n", b.lost ? "lost" : "tracked", b.pairs.size(),
              blind_good);
  EXPECT_TRUE(b.lost || blind_good < good);
}

}  // namespace
}  // namespace vmnav
