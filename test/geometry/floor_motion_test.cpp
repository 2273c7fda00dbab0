// Planar motion from floor correspondences: exact recovery, robustness to
// outliers and noise, agreement with the floor homography, and bad input.

#include "vmnav/geometry/floor_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {

/// The perspective preset's hand-eye: camera 0.1 m ahead, 0.3 m up, looking along x_r.
vpHomogeneousMatrix presetRMc() {
  vpHomogeneousMatrix m;
  const double R[3][3] = {{0, 0, 1}, {-1, 0, 0}, {0, -1, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = R[i][j];
  m[0][3] = 0.1;
  m[1][3] = 0.0;
  m[2][3] = 0.3;
  return m;
}

Eigen::Vector3d rayTo(const Eigen::Vector3d& p_r, const vpHomogeneousMatrix& rMc) {
  Eigen::Matrix3d rRc;
  Eigen::Vector3d rtc;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rRc(i, j) = rMc[i][j];
    rtc(i) = rMc[i][3];
  }
  return (rRc.transpose() * (p_r - rtc)).normalized();
}

/// A point of the key robot frame seen from the robot at `x` = (s, y, theta).
Eigen::Vector3d inCurrent(const Eigen::Vector3d& p_k, const Eigen::Vector3d& x) {
  const double c = std::cos(x.z()), s = std::sin(x.z());
  const Eigen::Vector2d d = p_k.head<2>() - x.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), p_k.z()};
}

struct Scene {
  std::vector<Eigen::Vector3d> key, cur;
};

/// `n` floor points 0.6-3 m ahead of the key robot, seen from both poses.
Scene floorScene(int n, const Eigen::Vector3d& x, std::mt19937_64& rng, const vpHomogeneousMatrix& rMc) {
  std::uniform_real_distribution<double> ahead(0.6, 3.0), side(-1.0, 1.0);
  Scene sc;
  while (static_cast<int>(sc.key.size()) < n) {
    const Eigen::Vector3d p(ahead(rng), side(rng) * 0.6, 0.0);
    const Eigen::Vector3d pc = inCurrent(p, x);
    if (pc.x() < 0.5) continue;  // behind the current camera
    sc.key.push_back(rayTo(p, rMc));
    sc.cur.push_back(rayTo(pc, rMc));
  }
  return sc;
}

TEST(FloorMotion, RecoversRandomMotionsExactly) {
  const vpHomogeneousMatrix rMc = presetRMc();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> sd(-0.6, 0.0), yd(-0.2, 0.2), td(-0.4, 0.4);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x(sd(rng), yd(rng), td(rng));
    const Scene sc = floorScene(30, x, rng, rMc);
    const FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, rMc);
    ASSERT_TRUE(r.ok) << r.reason;
    // Points that come within 5 deg of the current horizon are not floor pairs.
    EXPECT_GE(r.num_floor_pairs, 20);
    EXPECT_EQ(r.num_inliers, r.num_floor_pairs);
    EXPECT_NEAR(r.state.s, x.x(), 1e-6) << trial;
    EXPECT_NEAR(r.state.y, x.y(), 1e-6) << trial;
    EXPECT_NEAR(r.state.theta, x.z(), 1e-6) << trial;
  }
}

TEST(FloorMotion, TwoRigsRecoverRandomMotionsExactly) {
  // Mixed cameras (docs/design.md §2.11): the key rays of a camera 0.15 m higher
  // and 0.1 m behind the current one, with its orientation.
  const vpHomogeneousMatrix rMc = presetRMc();
  vpHomogeneousMatrix key_rMc = rMc;
  key_rMc[0][3] -= 0.1;
  key_rMc[2][3] += 0.15;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> sd(-0.6, 0.0), yd(-0.2, 0.2), td(-0.4, 0.4);
  std::uniform_real_distribution<double> ahead(0.6, 3.0), side(-0.6, 0.6);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x(sd(rng), yd(rng), td(rng));
    Scene sc;
    while (sc.key.size() < 30) {
      const Eigen::Vector3d p(ahead(rng), side(rng), 0.0);
      const Eigen::Vector3d pc = inCurrent(p, x);
      if (pc.x() < 0.5) continue;
      sc.key.push_back(rayTo(p, key_rMc));
      sc.cur.push_back(rayTo(pc, rMc));
    }
    const FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, key_rMc, rMc, FloorMotionOptions{});
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_NEAR(r.state.s, x.x(), 1e-6) << trial;
    EXPECT_NEAR(r.state.y, x.y(), 1e-6) << trial;
    EXPECT_NEAR(r.state.theta, x.z(), 1e-6) << trial;
    // One rig assumed for both: off.
    const FloorMotionResult one = estimateFloorMotion(sc.key, sc.cur, rMc);
    if (one.ok) EXPECT_GT(std::hypot(one.state.s - x.x(), one.state.y - x.y()), 0.05) << trial;
  }
}

TEST(FloorMotion, AgreesWithTheFloorHomography) {
  // The floor's Euclidean homography for the same motion maps each key ray onto
  // the current ray: both models describe the same geometry.
  const vpHomogeneousMatrix rMc = presetRMc();
  std::mt19937_64 rng(3);
  const Eigen::Vector3d x(-0.35, 0.08, 0.12);
  const Scene sc = floorScene(20, x, rng, rMc);
  vpHomogeneousMatrix rkMrc;
  rkMrc.buildFrom(vpTranslationVector(x.x(), x.y(), 0.0), vpRotationMatrix(vpRxyzVector(0, 0, x.z())));
  Eigen::Matrix3d rRc;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rRc(i, j) = rMc[i][j];
  const Eigen::Vector3d n_k = rRc.transpose() * Eigen::Vector3d(0, 0, -1);  // towards the floor
  const Eigen::Matrix3d H = homographyFromMotion(rkMrc, rMc, n_k, rMc[2][3]);
  for (std::size_t i = 0; i < sc.key.size(); ++i) {
    const Eigen::Vector3d h = (H * sc.key[i]).normalized();
    EXPECT_LT(h.cross(sc.cur[i]).norm(), 1e-9) << i;
  }
  const FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, rMc);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.state.y, x.y(), 1e-6);
}

TEST(FloorMotion, RobustToOutliersAndNoise) {
  const vpHomogeneousMatrix rMc = presetRMc();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.0015);  // rad, about 0.6 px at f = 420
  std::uniform_real_distribution<double> u(-0.3, 0.3), down(0.1, 0.5);
  double worst_y = 0, worst_theta = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d x(-0.3 + u(rng), u(rng) * 0.5, u(rng));
    Scene sc = floorScene(40, x, rng, rMc);
    for (auto& r : sc.cur) r = (r + Eigen::Vector3d(noise(rng), noise(rng), 0)).normalized();
    // 30 % wrong matches, still below the horizon (they would meet the floor).
    for (int k = 0; k < 17; ++k) {
      sc.key.push_back(Eigen::Vector3d(u(rng), down(rng), 1).normalized());
      sc.cur.push_back(Eigen::Vector3d(u(rng), down(rng), 1).normalized());
    }
    const FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, rMc);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_GE(r.num_inliers, 34);
    worst_y = std::max(worst_y, std::abs(r.state.y - x.y()));
    worst_theta = std::max(worst_theta, std::abs(r.state.theta - x.z()));
    EXPECT_NEAR(r.state.s, x.x(), 0.02) << trial;
    EXPECT_NEAR(r.state.y, x.y(), 0.01) << trial;
    EXPECT_NEAR(r.state.theta, x.z(), 0.004) << trial;
  }
  std::printf("[figures] floor motion, 0.6 px noise, 30 %% outliers: worst |dy| %.4f m, |dtheta| %.5f rad\n",
              worst_y, worst_theta);
}

TEST(FloorMotion, IdenticalViewsGiveZeroMotionWhateverTheCalibration) {
  // The same pixels lifted with a wrong focal length: still no motion.
  const vpHomogeneousMatrix rMc = presetRMc();
  std::mt19937_64 rng(9);
  Scene sc = floorScene(25, Eigen::Vector3d::Zero(), rng, rMc);
  for (auto& r : sc.key) r = Eigen::Vector3d(r.x() / r.z() * 1.05, r.y() / r.z() * 1.05, 1.0).normalized();
  sc.cur = sc.key;
  const FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, rMc);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.state.s, 0.0, 1e-9);
  EXPECT_NEAR(r.state.y, 0.0, 1e-9);
  EXPECT_NEAR(r.state.theta, 0.0, 1e-9);
}

TEST(FloorMotion, TooFewFloorPairsAndBadInput) {
  const vpHomogeneousMatrix rMc = presetRMc();
  std::mt19937_64 rng(1);
  Scene sc = floorScene(5, Eigen::Vector3d(-0.2, 0, 0), rng, rMc);
  // Rays above the horizon never count as floor pairs.
  for (int k = 0; k < 20; ++k) {
    sc.key.push_back(Eigen::Vector3d(0.1, -0.3, 1).normalized());
    sc.cur.push_back(Eigen::Vector3d(0.1, -0.3, 1).normalized());
  }
  FloorMotionResult r = estimateFloorMotion(sc.key, sc.cur, rMc);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.num_floor_pairs, 5);
  EXPECT_NE(r.reason.find("only 5 pairs on the floor"), std::string::npos) << r.reason;
  sc.cur.pop_back();
  EXPECT_THROW(estimateFloorMotion(sc.key, sc.cur, rMc), InputError);
  FloorMotionOptions o;
  o.min_inliers = 1;
  o.inlier_angle = std::nan("");
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("min_inliers"), std::string::npos) << m;
    EXPECT_NE(m.find("inlier_angle"), std::string::npos) << m;
  }
  // A camera on the floor sees no floor point.
  vpHomogeneousMatrix low = rMc;
  low[2][3] = 0.0;
  Eigen::Vector2d p;
  EXPECT_FALSE(floorPoint(Eigen::Vector3d(0, 0.5, 1), low, 0.09, p));
  EXPECT_TRUE(floorPoint(Eigen::Vector3d(0, 0.5, 1), rMc, 0.09, p));
  EXPECT_NEAR(p.x(), 0.1 + 0.3 / 0.5, 1e-12);  // 0.6 m ahead of the camera
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace vmnav
