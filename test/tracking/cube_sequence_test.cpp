// The real 80-frame `cube` sequence of visp-images-data: a hand-held camera
// moving over a planar poster (with a cube standing on it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/pattern_correspondence_source.h"

namespace vmnav {
namespace {

std::vector<cv::Mat> loadCube() {
  std::vector<cv::Mat> v;
  for (int i = 0; i < 80; ++i) {
    char name[128];
    std::snprintf(name, sizeof name, "/usr/share/visp-images-data/ViSP-images/cube/image.%04d.pgm", i);
    cv::Mat im = cv::imread(name, cv::IMREAD_GRAYSCALE);
    if (im.empty()) return {};
    v.push_back(im);
  }
  return v;
}

const std::vector<cv::Mat>& cube() {
  static const std::vector<cv::Mat> v = loadCube();
  return v;
}

// Nominal pinhole camera for the 384×288 sequence: ray homographies conjugate to
// pixel homographies by K, so the comparison below does not depend on it.
CentralCamera cubeCamera() { return CentralCamera::pinhole(384, 288, 500.0); }

// Pixel transfer through a ray homography.
cv::Point2f transferPx(const CentralCamera& cam, const Eigen::Matrix3d& cHk, cv::Point2f p) {
  auto r = cam.lift(Eigen::Vector2d(p.x, p.y));
  auto q = cam.projectUnbounded(cHk * *r);
  return cv::Point2f(static_cast<float>(q->x()), static_cast<float>(q->y()));
}

struct Agreement {
  double rms = 0.0, max = 0.0;
};
// Compares two homographies on the given key pixels.
Agreement compare(const CentralCamera& cam, const Eigen::Matrix3d& a, const Eigen::Matrix3d& b,
                  const std::vector<cv::Point2f>& pts) {
  Agreement g;
  for (const auto& p : pts) {
    const double d = cv::norm(transferPx(cam, a, p) - transferPx(cam, b, p));
    g.rms += d * d;
    g.max = std::max(g.max, d);
  }
  g.rms = std::sqrt(g.rms / std::max<std::size_t>(1, pts.size()));
  return g;
}

// Direct first-to-last homography: features of frame 0 matched in frame 79.
struct Direct {
  Eigen::Matrix3d H;
  std::vector<cv::Point2f> key_pts;  // its inliers in frame 0 (on the poster)
};
Direct direct() {
  const auto& v = cube();
  FeatureCorrespondenceSource src(cubeCamera());
  src.setTarget(TrackingTarget{0, v[0], {}});
  CorrespondenceResult r = src.update(v[79]);
  EXPECT_TRUE(r.verified) << r.reason;
  return {src.stats().homography.cHk, r.pairs.key_px};
}

TEST(CubeSequence, FeaturesTrackWholeSequenceAndChainAgrees) {
  const auto& v = cube();
  ASSERT_EQ(v.size(), 80u) << "visp-images-data missing";
  const CentralCamera cam = cubeCamera();
  const Direct d = direct();
  ASSERT_GE(d.key_pts.size(), 40u);

  // Tracked through the sequence against frame 0.
  FeatureCorrespondenceSource tracked(cam);
  tracked.setTarget(TrackingTarget{0, v[0], {}});
  int rematches = 0;
  for (int k = 1; k < 80; ++k) {
    CorrespondenceResult r = tracked.update(v[static_cast<std::size_t>(k)]);
    ASSERT_FALSE(r.lost) << "frame " << k << ": " << r.reason;
    ASSERT_GE(r.pairs.size(), 30u) << "frame " << k;
    rematches += r.reinitialized;
  }
  const Eigen::Matrix3d H_tracked = tracked.stats().homography.cHk;

  // Chained frame to frame: H_{0→79} = H_{78→79} … H_{0→1}.
  Eigen::Matrix3d H_chain = Eigen::Matrix3d::Identity();
  FeatureCorrespondenceSource link(cam);
  for (int k = 0; k < 79; ++k) {
    link.setTarget(TrackingTarget{k, v[static_cast<std::size_t>(k)], {}});
    CorrespondenceResult r = link.update(v[static_cast<std::size_t>(k + 1)]);
    ASSERT_TRUE(r.verified) << "link " << k << ": " << r.reason;
    H_chain = link.stats().homography.cHk * H_chain;
  }
  const Agreement chain = compare(cam, H_chain, d.H, d.key_pts);
  const Agreement trk = compare(cam, H_tracked, d.H, d.key_pts);
  std::printf("features: chained vs direct RMS %.2f max %.2f px; tracked vs direct RMS %.2f max %.2f px; %d re-matches\n",
              chain.rms, chain.max, trk.rms, trk.max, rematches);
  // Tolerance, 8 px RMS / 12 px max (2-3 % of the 384 px width) over the poster
  // points of frame 0 still seen in frame 79: every link's error is carried into
  // all later ones. Per link, ~0.2 px of random transfer error grows like
  // sqrt(79) ≈ 9 times; and between consecutive frames the points on the cube
  // (off the poster's plane) have less parallax than the RANSAC threshold
  // (0.006 rad ≈ 3 px here), so they bias each link the same way and that part
  // grows linearly. Measured: ~5.5 px RMS.
  EXPECT_LE(chain.rms, 8.0);
  EXPECT_LE(chain.max, 12.0);
  // Tracking against frame 0 has no chaining: it must agree more tightly.
  EXPECT_LE(trk.rms, 1.5);
}

TEST(CubeSequence, PatternsTrackWholeSequenceAndChainAgrees) {
  const auto& v = cube();
  ASSERT_EQ(v.size(), 80u) << "visp-images-data missing";
  const CentralCamera cam = cubeCamera();
  const Direct d = direct();
  PatternCorrespondenceOptions o;
  o.window_size = 72;
  PatternCorrespondenceSource tracked(cam, o);
  tracked.setTarget(TrackingTarget{0, v[0], {}});
  ASSERT_GE(tracked.trackers().size(), 3u);
  for (int k = 1; k < 80; ++k) {
    CorrespondenceResult r = tracked.update(v[static_cast<std::size_t>(k)]);
    ASSERT_FALSE(r.lost) << "frame " << k << ": " << r.reason;
  }
  const Eigen::Matrix3d H_tracked = tracked.homography().cHk;
  // Chains of pattern homographies: frame to frame, and over key-image-like
  // segments of 10 frames (the models are regenerated at each segment start).
  auto chainOver = [&](int seg) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    PatternCorrespondenceSource link(cam, o);
    for (int k = 0; k < 79; k += seg) {
      link.setTarget(TrackingTarget{k, v[static_cast<std::size_t>(k)], {}});
      for (int f = k + 1; f <= std::min(79, k + seg); ++f) {
        CorrespondenceResult r = link.update(v[static_cast<std::size_t>(f)]);
        EXPECT_FALSE(r.lost) << "segment from " << k << ", frame " << f << ": " << r.reason;
      }
      H = link.homography().cHk * H;
    }
    return H;
  };
  const Agreement chain1 = compare(cam, chainOver(1), d.H, d.key_pts);
  const Agreement chain10 = compare(cam, chainOver(10), d.H, d.key_pts);
  const Agreement trk = compare(cam, H_tracked, d.H, d.key_pts);
  std::printf("patterns: frame-to-frame chain vs direct RMS %.2f max %.2f px; 10-frame chain RMS %.2f max %.2f px; "
              "tracked 0->79 vs direct RMS %.2f max %.2f px\n",
              chain1.rms, chain1.max, chain10.rms, chain10.max, trk.rms, trk.max);
  // Tolerances: a pattern's pose is a similarity fitted by 256 particles (~0.3 px
  // and a few mrad of noise per frame, see the rendered tests), refined into a
  // homography of its window (ECC), so each link's homography is less precise
  // than the features' and the 79-link chain drifts more: 9 px RMS (measured
  // 6.3; 10 with the similarities alone). Over 10-frame segments there are 8
  // links: 2 px RMS (measured 1.2; 3 with the similarities alone). Tracked from
  // frame 0 to 79 without regenerating the models, the condensation's similarity
  // drifts from the poster's projective deformation (foreshortening of the 72 px
  // windows) beyond what the refinement accepts to correct (refine_max_shift):
  // only "not lost" is required, and the figure is reported.
  EXPECT_LE(chain1.rms, 9.0);
  EXPECT_LE(chain10.rms, 2.0);
}

}  // namespace
}  // namespace vmnav
