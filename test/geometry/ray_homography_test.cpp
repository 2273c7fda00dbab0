#include "vmnav/geometry/ray_homography.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "support/synthetic_scene.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

using test::PlanarScene;
using test::RefCamera;
using test::SceneSpec;

constexpr double kDeg = M_PI / 180.0;
/// Noise-free data: H recovered to numerical precision (rad of ray angle).
constexpr double kExactAngleTol = 1e-9;
/// With 0.5 px noise: RMS truth error of H below this many pixels' worth of angle.
constexpr double kNoisyTruthErrorPx = 0.25;
/// Fraction of the true inliers the estimator must keep with 0.5 px noise.
constexpr double kMinInlierRecall = 0.95;
/// Fraction of the outliers it may accept (outliers land >= 20 px away).
constexpr double kMaxOutlierAcceptance = 0.01;

/// Compares homographies up to a positive scale (Frobenius, after scaling to det 1).
double homographyDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d an = a / std::cbrt(a.determinant());
  const Eigen::Matrix3d bn = b / std::cbrt(b.determinant());
  return (an - bn).norm();
}

SceneSpec perspectiveSpec() {
  SceneSpec s;
  s.camera = RefCamera::perspective();
  // Key camera rotated by 12 deg about its y axis and shifted 0.6 m sideways, 0.4 m forward.
  s.cMk.R = Eigen::AngleAxisd(12 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() *
            Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(-0.6, 0.02, -0.4);
  s.nk = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();
  s.dk = 3.0;
  return s;
}

SceneSpec catadioptricSpec() {
  SceneSpec s;
  s.camera = RefCamera::catadioptric();
  // Axis down; the plane is a vertical wall: normal orthogonal to the axis.
  s.cMk.R = Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(0.4, -0.5, 0.0);
  s.nk = Eigen::Vector3d(0.0, -1.0, 0.0);
  s.dk = 2.0;
  return s;
}

struct Classification {
  double recall = 0.0;      ///< true inliers kept
  double acceptance = 0.0;  ///< outliers accepted
};

Classification classify(const RayHomographyResult& r, const PlanarScene& s) {
  int in = 0, in_kept = 0, out = 0, out_kept = 0;
  for (std::size_t i = 0; i < s.outlier.size(); ++i) {
    if (s.outlier[i]) {
      ++out;
      out_kept += r.inliers[i];
    } else {
      ++in;
      in_kept += r.inliers[i];
    }
  }
  return {in ? double(in_kept) / in : 1.0, out ? double(out_kept) / out : 0.0};
}

TEST(RayHomography, NoiseFreePerspectiveIsExact) {
  SceneSpec spec = perspectiveSpec();
  spec.noise_px = 0.0;
  spec.outlier_ratio = 0.0;
  const PlanarScene s = test::makePlanarScene(spec);
  ASSERT_EQ(s.key_rays.size(), 200u);
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.num_inliers, 200);
  EXPECT_TRUE(r.well_conditioned);
  EXPECT_NEAR(r.cHk.determinant(), 1.0, 1e-9);
  EXPECT_LT(homographyDistance(r.cHk, s.cHk), 1e-8);
  EXPECT_LT(r.rms_angle, kExactAngleTol);
  EXPECT_TRUE(r.reason.empty());
}

TEST(RayHomography, NoiseFreeCatadioptricWithRaysBehindTheImagePlane) {
  SceneSpec spec = catadioptricSpec();
  spec.noise_px = 0.0;
  spec.outlier_ratio = 0.0;
  const PlanarScene s = test::makePlanarScene(spec);
  int behind_key = 0, behind_cur = 0;
  for (std::size_t i = 0; i < s.key_rays.size(); ++i) {
    behind_key += s.key_rays[i].z() < 0.0;
    behind_cur += s.cur_rays[i].z() < 0.0;
  }
  // The scene must exercise rays with z < 0 in both views.
  ASSERT_GT(behind_key, 20);
  ASSERT_GT(behind_cur, 20);
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.num_inliers, static_cast<int>(s.key_rays.size()));
  EXPECT_LT(homographyDistance(r.cHk, s.cHk), 1e-8);
  EXPECT_LT(r.rms_angle, kExactAngleTol);
  // Orientation: every inlier maps with a positive dot product (not to its antipode).
  for (std::size_t i = 0; i < s.key_rays.size(); ++i) EXPECT_GT(s.cur_rays[i].dot(r.cHk * s.key_rays[i]), 0.0);
}

void checkNoisyScene(const SceneSpec& spec, const char* label) {
  const PlanarScene s = test::makePlanarScene(spec);
  RayHomographyOptions o;
  o.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, o);
  ASSERT_TRUE(r.ok) << label << ": " << r.reason;
  EXPECT_TRUE(r.well_conditioned) << label;
  const Classification c = classify(r, s);
  EXPECT_GE(c.recall, kMinInlierRecall) << label;
  EXPECT_LE(c.acceptance, kMaxOutlierAcceptance) << label;
  const double err = test::homographyTruthError(r.cHk, s);
  const double err_px = err / spec.camera.maxAnglePerPixel();
  std::printf("[%s] ray homography: %d inliers, %d samples, truth error %.4f px, rms residual %.4f px\n", label,
              r.num_inliers, r.iterations, err_px, r.rms_angle / spec.camera.maxAnglePerPixel());
  EXPECT_LT(err_px, kNoisyTruthErrorPx) << label;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(std::isfinite(r.cHk(i, j)));
}

TEST(RayHomography, PerspectiveNoiseAndOutliers) { checkNoisyScene(perspectiveSpec(), "perspective"); }

TEST(RayHomography, CatadioptricNoiseAndOutliers) { checkNoisyScene(catadioptricSpec(), "catadioptric"); }

TEST(RayHomography, ManySeedsAndScenes) {
  // Property: over random scenes the estimator always finds the plane.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SceneSpec spec = (seed % 2) ? perspectiveSpec() : catadioptricSpec();
    spec.seed = seed * 31;
    const PlanarScene s = test::makePlanarScene(spec);
    RayHomographyOptions o;
    o.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
    o.seed = seed;
    const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, o);
    ASSERT_TRUE(r.ok) << "seed " << seed << ": " << r.reason;
    EXPECT_GE(classify(r, s).recall, kMinInlierRecall) << "seed " << seed;
    EXPECT_LT(test::homographyTruthError(r.cHk, s) / spec.camera.maxAnglePerPixel(), kNoisyTruthErrorPx)
        << "seed " << seed;
  }
}

TEST(RayHomography, SameSeedSameResult) {
  const PlanarScene s = test::makePlanarScene(perspectiveSpec());
  RayHomographyOptions o;
  o.seed = 42;
  const RayHomographyResult a = estimateRayHomography(s.cur_rays, s.key_rays, o);
  const RayHomographyResult b = estimateRayHomography(s.cur_rays, s.key_rays, o);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.cHk, b.cHk);  // bitwise
  o.seed = 43;
  const RayHomographyResult c = estimateRayHomography(s.cur_rays, s.key_rays, o);
  ASSERT_TRUE(c.ok);
  EXPECT_LT(homographyDistance(a.cHk, c.cHk), 1e-2);
}

TEST(RayHomography, PureRotation) {
  SceneSpec spec = perspectiveSpec();
  spec.cMk.t.setZero();
  spec.noise_px = 0.0;
  const PlanarScene s = test::makePlanarScene(spec);
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT((r.cHk - spec.cMk.R).norm(), 1e-8);
}

TEST(RayHomography, ResidualCountsTheAntipodeAsWrong) {
  const Eigen::Matrix3d h = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d k = Eigen::Vector3d(0.2, -0.4, -0.9).normalized();
  const Eigen::Vector3d c = (h * k).normalized();
  EXPECT_NEAR(rayHomographyResidual(h, c, k), 0.0, 1e-12);
  EXPECT_NEAR(rayHomographyResidual(h, -c, k), M_PI, 1e-9);
  EXPECT_NEAR(rayHomographyResidual(-h, c, k), M_PI, 1e-9);
  EXPECT_NEAR(rayHomographyResidual(2.5 * h, c, k), 0.0, 1e-12);  // positive scale is free
  const Eigen::Vector3d c_off = Eigen::AngleAxisd(0.01, c.unitOrthogonal()) * c;
  EXPECT_NEAR(rayHomographyResidual(h, c_off, k), 0.01, 1e-12);
  EXPECT_EQ(rayHomographyResidual(h, Eigen::Vector3d::Zero(), k), M_PI);
  EXPECT_EQ(rayHomographyResidual(h, Eigen::Vector3d(NAN, 0, 1), k), M_PI);
}

TEST(RayHomography, AntipodalOutliersAreRejected) {
  // Outliers that are the exact antipodes of the correct current ray would fit an
  // unoriented homography perfectly: they must not be counted as inliers.
  SceneSpec spec = catadioptricSpec();
  spec.outlier_ratio = 0.0;
  PlanarScene s = test::makePlanarScene(spec);
  for (std::size_t i = 0; i < s.cur_rays.size(); i += 4) s.cur_rays[i] = -s.cur_rays[i];
  RayHomographyOptions o;
  o.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, o);
  ASSERT_TRUE(r.ok) << r.reason;
  for (std::size_t i = 0; i < s.cur_rays.size(); i += 4) EXPECT_EQ(r.inliers[i], 0) << i;
  EXPECT_LT(test::homographyTruthError(r.cHk, s) / spec.camera.maxAnglePerPixel(), kNoisyTruthErrorPx);
}

TEST(RayHomography, CollinearPointsAreNotWellConditioned) {
  // Key points on one image line (rays on a great circle): the homography is not
  // determined. The result must be finite and flagged.
  const RefCamera cam = RefCamera::perspective();
  const Eigen::Matrix3d h = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  std::vector<Eigen::Vector3d> key, cur;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d k = cam.lift(Eigen::Vector2d(20.0 + 10.0 * i, 100.0 + 5.0 * i));
    key.push_back(k);
    cur.push_back((h * k).normalized());
  }
  const RayHomographyResult r = estimateRayHomography(cur, key);
  EXPECT_FALSE(r.ok && r.well_conditioned);
  EXPECT_TRUE(r.cHk.allFinite());
  EXPECT_TRUE(std::isfinite(r.rms_angle));
}

TEST(RayHomography, IdenticalPointsFail) {
  std::vector<Eigen::Vector3d> key(30, Eigen::Vector3d(0.1, 0.2, 1.0).normalized());
  std::vector<Eigen::Vector3d> cur(30, Eigen::Vector3d(0.0, 0.1, 1.0).normalized());
  const RayHomographyResult r = estimateRayHomography(cur, key);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_TRUE(r.cHk.allFinite());
}

TEST(RayHomography, TooFewAndInvalidRays) {
  const PlanarScene s = test::makePlanarScene(perspectiveSpec());
  std::vector<Eigen::Vector3d> cur(s.cur_rays.begin(), s.cur_rays.begin() + 3);
  std::vector<Eigen::Vector3d> key(s.key_rays.begin(), s.key_rays.begin() + 3);
  RayHomographyResult r = estimateRayHomography(cur, key);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("too few"), std::string::npos) << r.reason;
  EXPECT_EQ(r.inliers.size(), 3u);

  // Non-finite and zero rays are ignored, never inliers, and do not poison the estimate.
  std::vector<Eigen::Vector3d> cur2 = s.cur_rays, key2 = s.key_rays;
  cur2[0] = Eigen::Vector3d(NAN, 0, 1);
  key2[1] = Eigen::Vector3d(0, INFINITY, 1);
  cur2[2].setZero();
  RayHomographyOptions o;
  o.inlier_angle = 5.0 * 0.5 * RefCamera::perspective().maxAnglePerPixel();
  r = estimateRayHomography(cur2, key2, o);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.inliers[0], 0);
  EXPECT_EQ(r.inliers[1], 0);
  EXPECT_EQ(r.inliers[2], 0);
  EXPECT_TRUE(r.cHk.allFinite());
}

TEST(RayHomography, SizeMismatchThrows) {
  std::vector<Eigen::Vector3d> a(5, Eigen::Vector3d::UnitZ()), b(4, Eigen::Vector3d::UnitZ());
  EXPECT_THROW(estimateRayHomography(a, b), InputError);
}

TEST(RayHomography, OptionsValidationNamesEveryBadField) {
  RayHomographyOptions o;
  EXPECT_NO_THROW(o.validate());
  o.inlier_angle = -1.0;
  o.confidence = 1.5;
  o.max_iterations = 0;
  o.min_inliers = 2;
  o.min_spread = NAN;
  try {
    o.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inlier_angle"), std::string::npos) << m;
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
    EXPECT_NE(m.find("confidence"), std::string::npos) << m;
    EXPECT_NE(m.find("1.5"), std::string::npos) << m;
    EXPECT_NE(m.find("max_iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("min_inliers"), std::string::npos) << m;
    EXPECT_NE(m.find("min_spread"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
  }
  RayHomographyOptions nan_angle;
  nan_angle.inlier_angle = NAN;
  EXPECT_THROW(nan_angle.validate(), InputError);
  std::vector<Eigen::Vector3d> a(5, Eigen::Vector3d::UnitZ());
  EXPECT_THROW(estimateRayHomography(a, a, nan_angle), InputError);
}

}  // namespace
}  // namespace vmnav
