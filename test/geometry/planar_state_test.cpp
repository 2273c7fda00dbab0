#include "vmnav/geometry/planar_state.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

#include "support/synthetic_scene.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/ray_homography.h"

namespace vmnav {
namespace {

using test::PlanarScene;
using test::Pose;
using test::RefCamera;
using test::SceneSpec;

constexpr double kDeg = M_PI / 180.0;
/// Issue bounds at 0.5 px noise.
constexpr double kMaxPositionError = 0.01;      // m
constexpr double kMaxHeadingError = 0.2 * kDeg;  // rad
/// Exact data.
constexpr double kExactTol = 1e-7;

vpHomogeneousMatrix toVisp(const Pose& p) {
  vpHomogeneousMatrix m;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) m[i][j] = p.R(i, j);
    m[i][3] = p.t(i);
  }
  return m;
}

/// A wall seen by a robot-mounted camera: plane `n_r · r_X = d_r` in the key
/// robot frame, expressed in the key camera frame.
struct Rig {
  RefCamera camera;
  Pose rMc;
  Eigen::Vector3d n_r;  ///< plane normal in the key robot frame
  double d_r;           ///< plane distance to the key robot origin (m)
  const char* label;
};

Rig perspectiveRig() { return {RefCamera::perspective(), test::perspectiveHandEye(), Eigen::Vector3d::UnitX(), 4.0, "perspective"}; }
Rig catadioptricRig() {
  return {RefCamera::catadioptric(), test::catadioptricHandEye(), Eigen::Vector3d::UnitX(), 3.0, "catadioptric"};
}

struct Case {
  double s, y, theta_deg;
};

SceneSpec sceneFor(const Rig& rig, const Case& c, std::uint64_t seed) {
  SceneSpec spec;
  spec.camera = rig.camera;
  const Pose rkMrc = test::planarPose(c.s, c.y, c.theta_deg * kDeg);
  spec.cMk = (rig.rMc.inverse() * rkMrc * rig.rMc).inverse();
  // Plane in the key camera frame: k_X = cMr r_X.
  const Pose cMr = rig.rMc.inverse();
  spec.nk = cMr.R * rig.n_r;
  spec.dk = rig.d_r - rig.n_r.dot(rig.rMc.t);
  spec.num_points = 200;
  spec.noise_px = 0.5;
  spec.outlier_ratio = 0.3;
  spec.seed = seed;
  return spec;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {-1.0, 0.5, 0.0},  {-1.0, -0.5, 0.0}, {-1.0, 0.0, 30.0}, {-1.0, 0.0, -30.0}, {-1.5, 0.5, -20.0},
      {-0.8, -0.5, 25.0}, {0.4, 0.3, 10.0},  {0.6, -0.4, -15.0}, {-0.3, 0.0, 0.0},
  };
  return c;
}

TEST(PlanarState, HomographyFromMotionMatchesTheSceneAndRoundTrips) {
  for (const Rig& rig : {perspectiveRig(), catadioptricRig()}) {
    for (const Case& c : cases()) {
      SceneSpec spec = sceneFor(rig, c, 1);
      spec.noise_px = 0.0;
      spec.outlier_ratio = 0.0;
      const PlanarScene sc = test::makePlanarScene(spec);
      const vpHomogeneousMatrix rkMrc = toVisp(test::planarPose(c.s, c.y, c.theta_deg * kDeg));
      const Eigen::Matrix3d h = homographyFromMotion(rkMrc, toVisp(rig.rMc), spec.nk, spec.dk);
      // Maps every key ray onto its current ray with a positive scale.
      for (std::size_t i = 0; i < sc.key_rays.size(); ++i) {
        EXPECT_LT(rayHomographyResidual(h, sc.cur_rays[i], sc.key_rays[i]), 1e-9) << rig.label;
      }
      PlanarStateOptions o;
      o.rMc = toVisp(rig.rMc);
      o.dk = spec.dk;
      o.previous_normal_k = spec.nk;
      const PlanarStateEstimate e = estimatePlanarState(h, sc.key_rays, sc.cur_rays, o);
      ASSERT_TRUE(e.ok) << rig.label << ": " << e.reason;
      EXPECT_NEAR(e.state.s, c.s, kExactTol) << rig.label;
      EXPECT_NEAR(e.state.y, c.y, kExactTol) << rig.label;
      EXPECT_NEAR(e.state.theta, c.theta_deg * kDeg, kExactTol) << rig.label;
      EXPECT_LT(e.planar_error, kExactTol);
      EXPECT_LT((e.solution.nk - spec.nk).norm(), kExactTol);
      // The full pose: z, roll and pitch are zero for planar motion.
      EXPECT_NEAR(e.rkMrc[2][3], 0.0, kExactTol);
      EXPECT_NEAR(e.rkMrc[2][2], 1.0, kExactTol);
    }
  }
}

/// The homography of a noisy scene, as checkNoisy and the two-rig test fit it:
/// RANSAC at 5 times the noise, and its inlier rays.
RayHomographyResult fitNoisy(const SceneSpec& spec, const PlanarScene& sc, std::vector<Eigen::Vector3d>& key,
                             std::vector<Eigen::Vector3d>& cur) {
  RayHomographyOptions ro;
  ro.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
  const RayHomographyResult r = estimateRayHomography(sc.cur_rays, sc.key_rays, ro);
  key.clear();
  cur.clear();
  for (std::size_t i = 0; i < r.inliers.size(); ++i) {
    if (!r.inliers[i]) continue;
    key.push_back(sc.key_rays[i]);
    cur.push_back(sc.cur_rays[i]);
  }
  return r;
}

/// Two rigs with one orientation and different centres (mixed cameras: a
/// virtual key view from the key camera's centre, docs/design.md §2.11): the key
/// camera 0.15 m higher and 0.10 m behind the current one. Exact data, known and
/// free normal, with and without noise: the state is the robot's; with one rig
/// assumed it is off by about the centres' offset.
TEST(PlanarState, TwoRigsWithDifferentCentres) {
  for (const Rig& rig : {perspectiveRig(), catadioptricRig()}) {
    Pose key_rMc = rig.rMc;
    key_rMc.t += Eigen::Vector3d(-0.10, 0.0, 0.15);
    for (std::size_t ci = 0; ci < cases().size(); ++ci) {
      const Case& c = cases()[ci];
      const Pose rkMrc_p = test::planarPose(c.s, c.y, c.theta_deg * kDeg);
      for (const bool noisy : {false, true}) {
        SceneSpec spec;
        spec.camera = rig.camera;
        spec.cMk = (key_rMc.inverse() * rkMrc_p * rig.rMc).inverse();
        spec.nk = key_rMc.inverse().R * rig.n_r;
        spec.dk = rig.d_r - rig.n_r.dot(key_rMc.t);
        spec.num_points = 200;
        spec.noise_px = noisy ? 0.5 : 0.0;
        spec.outlier_ratio = noisy ? 0.3 : 0.0;
        spec.seed = 100 + ci;  // the noise of the one-rig cases (checkNoisy)
        const PlanarScene sc = test::makePlanarScene(spec);
        const vpHomogeneousMatrix rkMrc = toVisp(rkMrc_p);
        const Eigen::Matrix3d h_true = homographyFromMotion(rkMrc, toVisp(rig.rMc), spec.nk, spec.dk, toVisp(key_rMc));
        if (!noisy) {
          for (std::size_t i = 0; i < sc.key_rays.size(); ++i)
            EXPECT_LT(rayHomographyResidual(h_true, sc.cur_rays[i], sc.key_rays[i]), 1e-9) << rig.label;
        }
        Eigen::Matrix3d h = h_true;
        std::vector<Eigen::Vector3d> key = sc.key_rays, cur = sc.cur_rays;
        if (noisy) {  // as checkNoisy does
          const RayHomographyResult r = fitNoisy(spec, sc, key, cur);
          ASSERT_TRUE(r.ok) << rig.label;
          h = r.cHk;
        }
        PlanarStateOptions o;
        o.rMc = toVisp(rig.rMc);
        o.key_rMc = toVisp(key_rMc);
        o.dk = spec.dk;
        o.previous_normal_k = spec.nk;
        o.fix_normal = true;
        const PlanarStateEstimate e = estimatePlanarState(h, key, cur, o);
        ASSERT_TRUE(e.ok) << rig.label << ": " << e.reason;
        const double tol = noisy ? kMaxPositionError : kExactTol;
        EXPECT_NEAR(e.state.s, c.s, tol) << rig.label << " case " << ci;
        EXPECT_NEAR(e.state.y, c.y, tol) << rig.label << " case " << ci << (noisy ? " noisy" : "");
        if (noisy)
          std::printf("[%s, two rigs] case %zu: error s %+.4f m, y %+.4f m, theta %+.4f deg\n", rig.label, ci,
                      e.state.s - c.s, e.state.y - c.y, (e.state.theta - c.theta_deg * kDeg) / kDeg);
        EXPECT_NEAR(e.state.theta, c.theta_deg * kDeg, noisy ? kMaxHeadingError : kExactTol) << rig.label;
        if (noisy) continue;
        EXPECT_NEAR(e.rkMrc[2][3], 0.0, kExactTol) << rig.label;
        o.fix_normal = false;  // free normal, exact data: the same
        const PlanarStateEstimate f = estimatePlanarState(h, sc.key_rays, sc.cur_rays, o);
        ASSERT_TRUE(f.ok) << f.reason;
        EXPECT_NEAR(f.state.s, c.s, 1e-6) << rig.label << " case " << ci;
        EXPECT_NEAR(f.state.y, c.y, 1e-6) << rig.label << " case " << ci;
        // One rig assumed: the state is off by the centres' offset or more.
        o.key_rMc.reset();
        o.fix_normal = true;
        const PlanarStateEstimate one = estimatePlanarState(h, sc.key_rays, sc.cur_rays, o);
        if (one.ok) EXPECT_GT(std::hypot(one.state.s - c.s, one.state.y - c.y), 0.05) << rig.label << " case " << ci;
      }
    }
  }
}

TEST(PlanarState, AKeyRigTurnedFromTheCurrentIsRefused) {
  PlanarStateOptions o;
  o.rMc = toVisp(test::perspectiveHandEye());
  vpHomogeneousMatrix turned = o.rMc * vpHomogeneousMatrix(0, 0, 0, 0, 0, 0.1);
  o.key_rMc = turned;
  try {
    o.validate();
    ADD_FAILURE() << "a turned key rig accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key_rMc"), std::string::npos) << e.what();
  }
  o.key_rMc = o.rMc;
  (*o.key_rMc)[2][3] += 0.2;  // another height only: accepted
  EXPECT_NO_THROW(o.validate());
}

/// Free normal: translation along the wall normal makes the yaw and the normal's
/// azimuth indistinguishable to first order; the error is then bounded only
/// loosely (this characterizes the degeneracy that a known normal removes).
constexpr double kFreeNormalMaxPositionError = 0.15;  // m
constexpr double kFreeNormalMaxHeadingError = 2.0 * kDeg;

void checkNoisy(const Rig& rig, bool known_normal) {
  const double max_pos_err = known_normal ? kMaxPositionError : kFreeNormalMaxPositionError;
  const double max_head_err = known_normal ? kMaxHeadingError : kFreeNormalMaxHeadingError;
  double max_pos = 0.0, max_head = 0.0;
  for (std::size_t ci = 0; ci < cases().size(); ++ci) {
    const Case& c = cases()[ci];
    const SceneSpec spec = sceneFor(rig, c, 100 + ci);
    const PlanarScene sc = test::makePlanarScene(spec);
    ASSERT_EQ(sc.key_rays.size(), 200u) << rig.label << " case " << ci;
    std::vector<Eigen::Vector3d> key, cur;
    const RayHomographyResult r = fitNoisy(spec, sc, key, cur);
    ASSERT_TRUE(r.ok) << r.reason;
    PlanarStateOptions o;
    o.rMc = toVisp(rig.rMc);
    o.dk = spec.dk;
    o.previous_normal_k = spec.nk;
    o.fix_normal = known_normal;
    const PlanarStateEstimate e = estimatePlanarState(r.cHk, key, cur, o);
    ASSERT_TRUE(e.ok) << rig.label << " case " << ci << ": " << e.reason;
    const double ds = e.state.s - c.s, dy = e.state.y - c.y, dth = e.state.theta - c.theta_deg * kDeg;
    std::printf("[%s] case (s %.1f, y %.1f, theta %.0f deg): error s %+.4f m, y %+.4f m, theta %+.4f deg\n",
                rig.label, c.s, c.y, c.theta_deg, ds, dy, dth / kDeg);
    EXPECT_LE(std::abs(ds), max_pos_err) << rig.label << " case " << ci;
    EXPECT_LE(std::abs(dy), max_pos_err) << rig.label << " case " << ci;
    EXPECT_LE(std::abs(dth), max_head_err) << rig.label << " case " << ci;
    max_pos = std::max({max_pos, std::abs(ds), std::abs(dy)});
    max_head = std::max(max_head, std::abs(dth));
  }
  std::printf("[%s] max position error %.4f m, max heading error %.4f deg\n", rig.label, max_pos, max_head / kDeg);
}

TEST(PlanarState, PerspectiveOffsetsAtHalfPixelNoise) { checkNoisy(perspectiveRig(), true); }

TEST(PlanarState, CatadioptricOffsetsAtHalfPixelNoise) { checkNoisy(catadioptricRig(), true); }

TEST(PlanarState, PerspectiveOffsetsFreeNormal) { checkNoisy(perspectiveRig(), false); }

TEST(PlanarState, CatadioptricOffsetsFreeNormal) { checkNoisy(catadioptricRig(), false); }

TEST(PlanarState, PlaneFromKnownMotion) {
  // Teach time: the odometric motion between two key images fixes nk and dk
  // (metric scale) from their homography, even when driving along the normal.
  for (const Rig& rig : {perspectiveRig(), catadioptricRig()}) {
    for (const Case& c : cases()) {
      const SceneSpec spec = sceneFor(rig, c, 11);
      const vpHomogeneousMatrix rkMrc = toVisp(test::planarPose(c.s, c.y, c.theta_deg * kDeg));
      // Arbitrary scale and sign of H must not matter.
      const Eigen::Matrix3d h = -3.0 * homographyFromMotion(rkMrc, toVisp(rig.rMc), spec.nk, spec.dk);
      const PlaneFromMotion p = estimatePlaneFromMotion(h, rkMrc, toVisp(rig.rMc));
      ASSERT_TRUE(p.ok) << p.reason;
      EXPECT_NEAR(p.dk, spec.dk, 1e-9) << rig.label;
      EXPECT_LT((p.nk - spec.nk).norm(), 1e-9) << rig.label;
      EXPECT_LT(p.residual, 1e-9);
      // With noise: through the estimator, the normal within 1 deg and dk within 2 %.
      const PlanarScene sc = test::makePlanarScene(spec);
      RayHomographyOptions ro;
      ro.inlier_angle = 5.0 * spec.noise_px * spec.camera.maxAnglePerPixel();
      const RayHomographyResult r = estimateRayHomography(sc.cur_rays, sc.key_rays, ro);
      ASSERT_TRUE(r.ok);
      const PlaneFromMotion pn = estimatePlaneFromMotion(r.cHk, rkMrc, toVisp(rig.rMc));
      ASSERT_TRUE(pn.ok);
      EXPECT_LT(test::vectorAngle(pn.nk, spec.nk), 1.0 * kDeg) << rig.label;
      EXPECT_NEAR(pn.dk, spec.dk, 0.02 * spec.dk) << rig.label;
    }
  }
  const PlaneFromMotion none = estimatePlaneFromMotion(Eigen::Matrix3d::Identity(), vpHomogeneousMatrix(),
                                                       toVisp(test::perspectiveHandEye()));
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("translation"), std::string::npos);
}

TEST(PlanarState, ScaleFollowsDk) {
  const Rig rig = perspectiveRig();
  const Case c{-1.0, 0.4, 10.0};
  SceneSpec spec = sceneFor(rig, c, 3);
  spec.noise_px = 0.0;
  spec.outlier_ratio = 0.0;
  const PlanarScene sc = test::makePlanarScene(spec);
  PlanarStateOptions o;
  o.rMc = toVisp(rig.rMc);
  o.previous_normal_k = spec.nk;
  o.dk = 0.5 * spec.dk;  // wrong scale: translation halves, heading unchanged
  const PlanarStateEstimate half = estimatePlanarState(sc.cHk, sc.key_rays, sc.cur_rays, o);
  ASSERT_TRUE(half.ok);
  o.dk = spec.dk;
  const PlanarStateEstimate exact = estimatePlanarState(sc.cHk, sc.key_rays, sc.cur_rays, o);
  ASSERT_TRUE(exact.ok);
  EXPECT_NEAR(half.state.theta, exact.state.theta, kExactTol);
  EXPECT_NEAR(exact.state.y, c.y, kExactTol);
  // The camera's displacement scales with dk; the robot's differs from it by the
  // hand-eye lever arm (I - Rz(theta)) rtc, which does not scale.
  const Eigen::Vector3d lever =
      (Eigen::Matrix3d::Identity() - Eigen::AngleAxisd(c.theta_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix()) *
      rig.rMc.t;
  EXPECT_NEAR(half.state.s, 0.5 * (c.s - lever.x()) + lever.x(), kExactTol);
  EXPECT_NEAR(half.state.y, 0.5 * (c.y - lever.y()) + lever.y(), kExactTol);
}

TEST(PlanarState, FailuresComeBackInTheResult) {
  const Rig rig = perspectiveRig();
  const SceneSpec spec = sceneFor(rig, {-1.0, 0.0, 0.0}, 4);
  const PlanarScene sc = test::makePlanarScene(spec);
  PlanarStateOptions o;
  o.rMc = toVisp(rig.rMc);
  o.dk = spec.dk;
  Eigen::Matrix3d bad = sc.cHk;
  bad(0, 0) = NAN;
  PlanarStateEstimate e = estimatePlanarState(bad, sc.key_rays, sc.cur_rays, o);
  EXPECT_FALSE(e.ok);
  EXPECT_FALSE(e.reason.empty());
  EXPECT_TRUE(std::isfinite(e.state.s) && std::isfinite(e.state.y) && std::isfinite(e.state.theta));
  e = estimatePlanarState(Eigen::Matrix3d::Zero(), sc.key_rays, sc.cur_rays, o);
  EXPECT_FALSE(e.ok);
  // Rays on both sides of every candidate plane: no physical solution.
  std::vector<Eigen::Vector3d> key = sc.key_rays, cur = sc.cur_rays;
  for (std::size_t i = 0; i < key.size(); i += 2) {
    key[i] = -key[i];
    cur[i] = -cur[i];
  }
  e = estimatePlanarState(sc.cHk, key, cur, o);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("front"), std::string::npos) << e.reason;
}

TEST(PlanarState, OptionsValidation) {
  PlanarStateOptions o;
  EXPECT_NO_THROW(o.validate());
  for (double dk : std::vector<double>{0.0, -1.0, std::nan(""), HUGE_VAL}) {
    PlanarStateOptions b;
    b.dk = dk;
    try {
      b.validate();
      FAIL() << dk;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("dk"), std::string::npos) << m;
      EXPECT_NE(m.find(formatValue(dk)), std::string::npos) << m;
    }
  }
  PlanarStateOptions b;
  b.rMc[0][0] = 2.0;  // not a rotation
  b.previous_normal_k = Eigen::Vector3d(INFINITY, 0, 0);
  b.selection.max_behind_fraction = 0.9;
  try {
    b.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rMc"), std::string::npos) << m;
    EXPECT_NE(m.find("previous_normal_k"), std::string::npos) << m;
    EXPECT_NE(m.find("max_behind_fraction"), std::string::npos) << m;
  }
  EXPECT_THROW(homographyFromMotion(vpHomogeneousMatrix(), vpHomogeneousMatrix(), Eigen::Vector3d::UnitZ(), 0.0),
               InputError);
}

TEST(PlanarState, TestRigsAreTheDefaultHandEye) {
  // The scenes above use the hand-eye transforms documented for defaultHandEye().
  for (bool cata : {false, true}) {
    const vpHomogeneousMatrix expected = defaultHandEye(cata);
    const vpHomogeneousMatrix ours = toVisp(cata ? test::catadioptricHandEye() : test::perspectiveHandEye());
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(ours[i][j], expected[i][j]) << cata << " " << i << j;
  }
}

TEST(PlanarState, StateFromPose) {
  const vpHomogeneousMatrix m = toVisp(test::planarPose(-0.7, 0.2, 170 * kDeg));
  const PlanarState s = planarStateFromPose(m);
  EXPECT_NEAR(s.s, -0.7, 1e-12);
  EXPECT_NEAR(s.y, 0.2, 1e-12);
  EXPECT_NEAR(s.theta, 170 * kDeg, 1e-12);
  const PlanarState s2 = planarStateFromPose(toVisp(test::planarPose(0, 0, -179 * kDeg)));
  EXPECT_NEAR(s2.theta, -179 * kDeg, 1e-12);
}

}  // namespace
}  // namespace vmnav
