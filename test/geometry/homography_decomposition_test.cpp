#include "vmnav/geometry/homography_decomposition.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "support/synthetic_scene.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/geometry/visp_homography.h"

namespace vmnav {
namespace {

using test::PlanarScene;
using test::RefCamera;
using test::SceneSpec;

constexpr double kDeg = M_PI / 180.0;
/// Exact data: solutions recovered to this (Frobenius / rad).
constexpr double kExactTol = 1e-7;
/// Noisy scenes (0.5 px, 30 % outliers): bounds of the issue.
constexpr double kMaxRotationErrorDeg = 0.2;
constexpr double kMaxTranslationDirErrorDeg = 1.0;

struct Motion {
  Eigen::Matrix3d R;
  Eigen::Vector3d t_over_d;
  Eigen::Vector3d n;
};

Motion randomMotion(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m;
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  m.R = Eigen::AngleAxisd(0.6 * u(rng), axis).toRotationMatrix();
  m.t_over_d = 0.4 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  m.n = Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 1.0).normalized();
  return m;
}

Eigen::Matrix3d homographyOf(const Motion& m) { return m.R + m.t_over_d * m.n.transpose(); }

double solutionDistance(const HomographySolution& s, const Motion& m) {
  return (s.cRk - m.R).norm() + (s.ctk_over_d - m.t_over_d).norm() + (s.nk - m.n).norm();
}

double bestDistance(const std::vector<HomographySolution>& sols, const Motion& m) {
  double best = INFINITY;
  for (const auto& s : sols) best = std::min(best, solutionDistance(s, m));
  return best;
}

TEST(HomographyDecomposition, RecoversRandomMotionsAndEverySolutionReproducesH) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Motion m = randomMotion(rng);
    const Eigen::Matrix3d h = homographyOf(m);
    const std::vector<HomographySolution> sols = decomposeHomography(h);
    ASSERT_EQ(sols.size(), 4u) << "trial " << trial;
    EXPECT_LT(bestDistance(sols, m), kExactTol) << "trial " << trial;
    for (const auto& s : sols) {
      EXPECT_LT((s.cRk.transpose() * s.cRk - Eigen::Matrix3d::Identity()).norm(), kExactTol);
      EXPECT_NEAR(s.cRk.determinant(), 1.0, kExactTol);
      EXPECT_NEAR(s.nk.norm(), 1.0, kExactTol);
      const Eigen::Matrix3d hn = h / std::cbrt(h.determinant());
      const Eigen::Matrix3d rec = s.cRk + s.ctk_over_d * s.nk.transpose();
      EXPECT_LT((rec / std::cbrt(rec.determinant()) - hn).norm(), kExactTol);
    }
    // The closed form gives the same solution set.
    const std::vector<HomographySolution> cf = decomposeHomographyClosedForm(h);
    ASSERT_EQ(cf.size(), 4u);
    for (const auto& s : sols) {
      const Motion ms{s.cRk, s.ctk_over_d, s.nk};
      EXPECT_LT(bestDistance(cf, ms), kExactTol) << "trial " << trial;
    }
  }
}

TEST(HomographyDecomposition, AgreesWithOpenCvDecomposition) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Motion m = randomMotion(rng);
    const Eigen::Matrix3d h = homographyOf(m);
    cv::Mat hcv;
    cv::eigen2cv(h, hcv);
    std::vector<cv::Mat> rs, ts, ns;
    const int count = cv::decomposeHomographyMat(hcv, cv::Mat::eye(3, 3, CV_64F), rs, ts, ns);
    const std::vector<HomographySolution> ours = decomposeHomography(h);
    ASSERT_EQ(count, static_cast<int>(ours.size())) << "trial " << trial;
    for (int i = 0; i < count; ++i) {
      Motion c;
      Eigen::Matrix3d r;
      Eigen::Vector3d t, n;
      cv::cv2eigen(rs[i], r);
      cv::cv2eigen(ts[i], t);
      cv::cv2eigen(ns[i], n);
      c.R = r;
      c.t_over_d = t;
      c.n = n;
      EXPECT_LT(bestDistance(ours, c), 1e-6) << "trial " << trial << " solution " << i;
    }
  }
}

TEST(HomographyDecomposition, ScaleAndSignOfHDoNotMatter) {
  std::mt19937_64 rng(3);
  const Motion m = randomMotion(rng);
  const Eigen::Matrix3d h = homographyOf(m);
  for (double scale : {1e-3, 0.7, -1.0, -42.0}) {
    const auto sols = decomposeHomography(scale * h);
    ASSERT_EQ(sols.size(), 4u) << scale;
    EXPECT_LT(bestDistance(sols, m), kExactTol) << scale;
  }
}

TEST(HomographyDecomposition, TranslationAlongTheNormal) {
  // Driving straight at a wall: two equal singular values, a case ViSP's
  // decomposition does not cover; the fallback must still find the motion.
  Motion m;
  m.R = Eigen::Matrix3d::Identity();
  m.n = Eigen::Vector3d::UnitZ();
  m.t_over_d = Eigen::Vector3d(0, 0, -0.2);
  auto sols = decomposeHomography(homographyOf(m));
  ASSERT_FALSE(sols.empty());
  EXPECT_LT(bestDistance(sols, m), kExactTol);
  // With a rotation about the normal too.
  m.R = Eigen::AngleAxisd(0.2, m.n).toRotationMatrix();
  sols = decomposeHomography(homographyOf(m));
  ASSERT_FALSE(sols.empty());
  EXPECT_LT(bestDistance(sols, m), kExactTol);
}

TEST(HomographyDecomposition, PureRotationAndBadInput) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0).normalized()).toRotationMatrix();
  const auto sols = decomposeHomography(2.0 * r);
  ASSERT_EQ(sols.size(), 1u);
  EXPECT_LT((sols[0].cRk - r).norm(), kExactTol);
  EXPECT_EQ(sols[0].ctk_over_d, Eigen::Vector3d::Zero());
  Eigen::Matrix3d bad = r;
  bad(1, 1) = NAN;
  EXPECT_TRUE(decomposeHomography(bad).empty());
  EXPECT_TRUE(decomposeHomography(Eigen::Matrix3d::Zero()).empty());
  Eigen::Matrix3d rank2 = r;
  rank2.col(2) = rank2.col(0);
  EXPECT_TRUE(decomposeHomography(rank2).empty());
}

// ---- Selection ----------------------------------------------------------

SceneSpec perspectiveWall() {
  SceneSpec s;
  s.camera = RefCamera::perspective();
  s.cMk.R = Eigen::AngleAxisd(12 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() *
            Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(-0.6, 0.02, -0.4);
  s.nk = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();
  s.dk = 3.0;
  return s;
}

SceneSpec catadioptricWall() {
  SceneSpec s;
  s.camera = RefCamera::catadioptric();
  s.cMk.R = Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(-0.6, -0.2, 0.0);
  s.nk = Eigen::Vector3d(0.0, -1.0, 0.0);
  s.dk = 2.0;
  return s;
}

Motion truthOf(const SceneSpec& s) { return Motion{s.cMk.R, s.cMk.t / s.dk, s.nk}; }

TEST(SolutionSelection, VisibilityRemovesTheMirroredPairs) {
  for (const SceneSpec& spec0 : {perspectiveWall(), catadioptricWall()}) {
    SceneSpec spec = spec0;
    spec.noise_px = 0.0;
    spec.outlier_ratio = 0.0;
    const PlanarScene sc = test::makePlanarScene(spec);
    const auto sols = decomposeHomography(sc.cHk);
    ASSERT_EQ(sols.size(), 4u);
    int visible = 0;
    for (const auto& s : sols) visible += behindFraction(s, sc.key_rays, sc.cur_rays) == 0.0;
    EXPECT_GE(visible, 1);
    EXPECT_LE(visible, 2);  // at least the (R, -t, -n) twin of the truth is rejected
    // The truth is visible.
    for (const auto& s : sols) {
      if (solutionDistance(s, truthOf(spec)) < kExactTol) {
        EXPECT_EQ(behindFraction(s, sc.key_rays, sc.cur_rays), 0.0);
      }
    }
    SolutionSelectionOptions o;
    o.previous_normal_k = (spec.nk + Eigen::Vector3d(0.1, 0.1, 0.1)).normalized();
    const auto chosen = selectHomographySolution(sols, sc.key_rays, sc.cur_rays, o);
    ASSERT_TRUE(chosen.has_value());
    EXPECT_LT(solutionDistance(*chosen, truthOf(spec)), kExactTol);
    // No cue but the rays: the plane facing the key camera is still the truth here.
    const auto chosen2 = selectHomographySolution(sols, sc.key_rays, sc.cur_rays);
    ASSERT_TRUE(chosen2.has_value());
    EXPECT_LT(solutionDistance(*chosen2, truthOf(spec)), kExactTol);
  }
}

TEST(SolutionSelection, NothingVisibleGivesNullopt) {
  SceneSpec spec = perspectiveWall();
  spec.outlier_ratio = 0.0;
  const PlanarScene sc = test::makePlanarScene(spec);
  const auto sols = decomposeHomography(sc.cHk);
  std::vector<Eigen::Vector3d> flipped_key, flipped_cur;
  // Rays pointing to both sides of every plane: no solution has them all in front.
  for (std::size_t i = 0; i < sc.key_rays.size(); ++i) {
    flipped_key.push_back(i % 2 ? sc.key_rays[i] : Eigen::Vector3d(-sc.key_rays[i]));
    flipped_cur.push_back(i % 2 ? sc.cur_rays[i] : Eigen::Vector3d(-sc.cur_rays[i]));
  }
  EXPECT_FALSE(selectHomographySolution(sols, flipped_key, flipped_cur).has_value());
  EXPECT_FALSE(selectHomographySolution({}, sc.key_rays, sc.cur_rays).has_value());
}

TEST(SolutionSelection, PlanarMotionPicksTheFloor) {
  // A floor seen by a camera looking down: the second solution is not planar.
  const Eigen::Vector3d axis_c(0, 0, -1);  // robot z in a camera whose axis points down
  Motion m;
  m.R = Eigen::AngleAxisd(0.3, axis_c).toRotationMatrix();
  m.t_over_d = Eigen::Vector3d(0.2, -0.1, 0.0);
  m.n = Eigen::Vector3d::UnitZ();
  const auto sols = decomposeHomography(homographyOf(m));
  ASSERT_EQ(sols.size(), 4u);
  SolutionSelectionOptions o;
  o.planar_axis_c = axis_c;
  o.max_behind_fraction = 0.0;
  // Rays to the floor from both views.
  std::vector<Eigen::Vector3d> key, cur;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d kX(u(rng), u(rng), 1.0);
    key.push_back(kX.normalized());
    cur.push_back((m.R * kX + m.t_over_d).normalized());
  }
  const auto chosen = selectHomographySolution(sols, key, cur, o);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_LT(solutionDistance(*chosen, m), kExactTol);
  EXPECT_LT(planarMotionError(*chosen, axis_c), kExactTol);
  // The other visible solution is not a planar motion (the mirrored twin of the
  // truth, (R, -t, -n), is planar too but fails visibility).
  for (const auto& s : sols) {
    if (solutionDistance(s, m) < 1e-3) continue;
    if (behindFraction(s, key, cur) > 0.0) continue;
    EXPECT_GT(planarMotionError(s, axis_c), 1e-3);
  }
}

TEST(SolutionSelection, OptionsValidation) {
  SolutionSelectionOptions o;
  EXPECT_NO_THROW(o.validate());
  o.max_behind_fraction = 0.7;
  o.planar_axis_c = Eigen::Vector3d(NAN, 0, 0);
  o.planar_tolerance = -1;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("max_behind_fraction"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("planar_axis_c"), std::string::npos) << msg;
    EXPECT_NE(msg.find("nan"), std::string::npos) << msg;
    EXPECT_NE(msg.find("planar_tolerance"), std::string::npos) << msg;
  }
}

// ---- Noisy end-to-end: estimation + decomposition -------------------------

struct Errors {
  double rot_deg = INFINITY;
  double tdir_deg = INFINITY;
};

Errors motionErrors(const Eigen::Matrix3d& h, const PlanarScene& sc, const std::vector<std::uint8_t>& inliers,
                    const SceneSpec& spec) {
  Errors e;
  const auto sols = decomposeHomography(h);
  std::vector<Eigen::Vector3d> key, cur;
  for (std::size_t i = 0; i < inliers.size(); ++i)
    if (inliers[i]) {
      key.push_back(sc.key_rays[i]);
      cur.push_back(sc.cur_rays[i]);
    }
  SolutionSelectionOptions o;
  o.previous_normal_k = spec.nk;
  const auto chosen = selectHomographySolution(sols, key, cur, o);
  if (!chosen) return e;
  e.rot_deg = test::rotationAngle(chosen->cRk, spec.cMk.R) / kDeg;
  e.tdir_deg = test::vectorAngle(chosen->ctk_over_d, spec.cMk.t) / kDeg;
  return e;
}

/// RMS over seeded scenes of the rotation and translation-direction errors.
struct RmsErrors {
  double rot_sum2 = 0.0, tdir_sum2 = 0.0;
  int n = 0;
  void add(const Errors& e) {
    rot_sum2 += e.rot_deg * e.rot_deg;
    tdir_sum2 += e.tdir_deg * e.tdir_deg;
    ++n;
  }
  double rot() const { return std::sqrt(rot_sum2 / n); }
  double tdir() const { return std::sqrt(tdir_sum2 / n); }
};

constexpr int kMotionSeeds = 10;

void checkMotion(const SceneSpec& spec0, const char* label) {
  RmsErrors ours, ocv, vis;
  for (int seed = 1; seed <= kMotionSeeds; ++seed) {
    SceneSpec spec = spec0;
    spec.seed = static_cast<std::uint64_t>(seed);
    const PlanarScene sc = test::makePlanarScene(spec);
    RayHomographyOptions o;
    o.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
    o.seed = static_cast<std::uint64_t>(seed);
    const RayHomographyResult r = estimateRayHomography(sc.cur_rays, sc.key_rays, o);
    ASSERT_TRUE(r.ok) << r.reason;
    const Errors e = motionErrors(r.cHk, sc, r.inliers, spec);
    ASSERT_TRUE(std::isfinite(e.rot_deg)) << label << " seed " << seed << ": no solution selected";
    ours.add(e);

    if (spec.camera.isCatadioptric()) continue;  // the image-plane estimators need z > 0
    // Same data through OpenCV (pixels) and ViSP (normalized coordinates), for comparison.
    std::vector<cv::Point2f> kp, cp;
    for (std::size_t i = 0; i < sc.key_px.size(); ++i) {
      kp.emplace_back(static_cast<float>(sc.key_px[i].x()), static_cast<float>(sc.key_px[i].y()));
      cp.emplace_back(static_cast<float>(sc.cur_px[i].x()), static_cast<float>(sc.cur_px[i].y()));
    }
    cv::Mat mask;
    const double thr_px = 5.0 * spec.noise_px;
    const cv::Mat hp = cv::findHomography(kp, cp, cv::RANSAC, thr_px, mask, 2000, 0.999);
    ASSERT_FALSE(hp.empty());
    Eigen::Matrix3d hpx;
    cv::cv2eigen(hp, hpx);
    Eigen::Matrix3d k;
    k << spec.camera.g, 0, spec.camera.u0, 0, spec.camera.g, spec.camera.v0, 0, 0, 1;
    std::vector<std::uint8_t> cv_inl(sc.key_px.size());
    for (std::size_t i = 0; i < cv_inl.size(); ++i) cv_inl[i] = mask.at<std::uint8_t>(static_cast<int>(i));
    ocv.add(motionErrors(k.inverse() * hpx * k, sc, cv_inl, spec));

    VispHomographyOptions vo;
    vo.threshold = thr_px / spec.camera.g;
    const VispHomographyResult vr = estimateHomographyVispFromRays(sc.cur_rays, sc.key_rays, vo);
    ASSERT_TRUE(vr.ok) << vr.reason;
    vis.add(motionErrors(vr.cHk, sc, vr.inliers, spec));
  }
  std::printf("[%s] RMS over %d scenes: ours rotation %.4f deg, translation direction %.4f deg\n", label,
              kMotionSeeds, ours.rot(), ours.tdir());
  EXPECT_LE(ours.rot(), kMaxRotationErrorDeg) << label;
  EXPECT_LE(ours.tdir(), kMaxTranslationDirErrorDeg) << label;
  if (ocv.n > 0) {
    std::printf("[%s] RMS: cv::findHomography(RANSAC) rotation %.4f deg, translation direction %.4f deg\n", label,
                ocv.rot(), ocv.tdir());
    std::printf("[%s] RMS: vpHomography::ransac rotation %.4f deg, translation direction %.4f deg\n", label,
                vis.rot(), vis.tdir());
    // The angular refinement must not be worse than the image-plane estimators.
    EXPECT_LE(ours.rot(), 1.05 * ocv.rot()) << label;
    EXPECT_LE(ours.rot(), 1.05 * vis.rot()) << label;
  }
}

TEST(HomographyMotion, PerspectiveNoiseAndOutliers) { checkMotion(perspectiveWall(), "perspective"); }

TEST(HomographyMotion, CatadioptricNoiseAndOutliers) { checkMotion(catadioptricWall(), "catadioptric"); }

TEST(HomographyMotion, ViSPPathOnExactData) {
  SceneSpec spec = perspectiveWall();
  spec.noise_px = 0.0;
  spec.outlier_ratio = 0.0;
  const PlanarScene sc = test::makePlanarScene(spec);
  for (VispHomographyMethod m : {VispHomographyMethod::kDlt, VispHomographyMethod::kRansac,
                                 VispHomographyMethod::kRobust}) {
    VispHomographyOptions o;
    o.method = m;
    const VispHomographyResult r = estimateHomographyVispFromRays(sc.cur_rays, sc.key_rays, o);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(r.num_inliers, static_cast<int>(sc.key_rays.size()));
    EXPECT_LT((r.cHk - sc.cHk).norm(), 1e-6);
  }
  VispHomographyOptions bad;
  bad.threshold = -1;
  EXPECT_THROW(estimateHomographyVispFromRays(sc.cur_rays, sc.key_rays, bad), InputError);
  const std::vector<Eigen::Vector3d> three(sc.cur_rays.begin(), sc.cur_rays.begin() + 3);
  EXPECT_FALSE(estimateHomographyVispFromRays(three, three).ok);
}

}  // namespace
}  // namespace vmnav
