// Planar-motion epipolar refinement: recovers the heading change and the
// direction of travel from points at many depths, where a single distant plane's
// homography cannot tell a lateral shift from a rotation; robust to outliers.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/geometry/planar_epipolar.h"

namespace vmnav {
namespace {

struct Scene {
  std::vector<Eigen::Vector3d> key, cur;
};

/// Points in front of the key camera (level axes: x forward, z up), seen again
/// from a camera at p = (px, py, 0) turned by theta about z.
Scene makeScene(std::mt19937_64& rng, double theta, const Eigen::Vector2d& p, int n, double outlier_fraction,
                double noise) {
  std::uniform_real_distribution<double> depth(1.0, 8.0), lat(-3.0, 3.0), up(-0.3, 1.5), u(0, 1);
  std::normal_distribution<double> g(0.0, noise);
  Scene s;
  const double c = std::cos(theta), sn = std::sin(theta);
  while (static_cast<int>(s.key.size()) < n) {
    const Eigen::Vector3d X(depth(rng), lat(rng), up(rng));
    const Eigen::Vector3d d = X - Eigen::Vector3d(p.x(), p.y(), 0.0);
    // Current level axes: rotate the key-axes vector by -theta.
    const Eigen::Vector3d Xc(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y(), d.z());
    if (Xc.x() < 0.3) continue;
    Eigen::Vector3d a = X.normalized(), b = Xc.normalized();
    a += Eigen::Vector3d(g(rng), g(rng), g(rng));
    b += Eigen::Vector3d(g(rng), g(rng), g(rng));
    if (u(rng) < outlier_fraction) b = Eigen::Vector3d(1.0, lat(rng) / 4, up(rng) / 4);
    s.key.push_back(a.normalized());
    s.cur.push_back(b.normalized());
  }
  return s;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

TEST(PlanarEpipolar, ResidualIsZeroOnExactPairs) {
  std::mt19937_64 rng(3);
  const Scene s = makeScene(rng, 0.3, {0.8, -0.2}, 100, 0.0, 0.0);
  const double phi = std::atan2(-0.2, 0.8);
  for (std::size_t i = 0; i < s.key.size(); ++i)
    EXPECT_NEAR(planarEpipolarResidual(s.key[i], s.cur[i], 0.3, phi), 0.0, 1e-12);
  // A wrong heading or direction does not fit.
  double wrong = 0.0;
  for (std::size_t i = 0; i < s.key.size(); ++i) wrong += std::abs(planarEpipolarResidual(s.key[i], s.cur[i], 0.35, phi));
  EXPECT_GT(wrong / s.key.size(), 1e-3);
}

TEST(PlanarEpipolar, RecoversHeadingAndDirectionOverSeededScenes) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> th(-0.6, 0.6), fwd(0.3, 2.0), side(-0.4, 0.4), pert(-0.05, 0.05);
  double se_theta = 0, se_phi = 0;
  const int scenes = 200;
  for (int k = 0; k < scenes; ++k) {
    const double theta = th(rng);
    const Eigen::Vector2d p(fwd(rng), side(rng));
    const double phi = std::atan2(p.y(), p.x());
    const Scene s = makeScene(rng, theta, p, 150, 0.2, 0.0005);
    // Initial guess off by up to 0.05 rad on each.
    const PlanarEpipolarResult r = refinePlanarEpipolar(s.key, s.cur, theta + pert(rng), phi + 4 * pert(rng));
    ASSERT_TRUE(r.ok) << r.reason;
    se_theta += std::pow(wrap(r.theta - theta), 2);
    se_phi += std::pow(wrap(r.phi - phi), 2);
    EXPECT_GT(r.inliers, 90);
  }
  const double rms_theta = std::sqrt(se_theta / scenes), rms_phi = std::sqrt(se_phi / scenes);
  std::printf("planar epipolar, 200 scenes, 20 %% outliers, 0.0005 rad noise: theta %.5f rad RMS, phi %.5f rad RMS\n",
              rms_theta, rms_phi);
  EXPECT_LT(rms_theta, 1e-3);
  EXPECT_LT(rms_phi, 5e-3);
}

// The reported standard deviations take each residual's as residual_scale
// (0.002): with ray noise below it they bound the true error, and they grow
// when the pairs constrain the motion less (fewer, or bunched in one direction).
TEST(PlanarEpipolar, SigmasBoundTheErrorAndGrowWhenThePairsBunch) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> th(-0.4, 0.4), fwd(0.3, 1.5), side(-0.3, 0.3);
  int within = 0, bunched_larger = 0;
  std::vector<double> ratios;
  const int scenes = 100;
  for (int k = 0; k < scenes; ++k) {
    const double theta = th(rng);
    const Eigen::Vector2d p(fwd(rng), side(rng));
    const double phi = std::atan2(p.y(), p.x());
    const Scene s = makeScene(rng, theta, p, 120, 0.1, 0.0005);
    const PlanarEpipolarResult r = refinePlanarEpipolar(s.key, s.cur, theta, phi);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_TRUE(std::isfinite(r.phi_sigma) && r.phi_sigma > 0);
    ASSERT_TRUE(std::isfinite(r.theta_sigma) && r.theta_sigma > 0);
    if (std::abs(wrap(r.phi - phi)) <= 3 * r.phi_sigma && std::abs(wrap(r.theta - theta)) <= 3 * r.theta_sigma)
      ++within;
    // The pairs within 8 deg of the key view's axis only: fewer and bunched.
    Scene narrow;
    for (std::size_t i = 0; i < s.key.size(); ++i)
      if (std::abs(std::atan2(s.key[i].y(), s.key[i].x())) < 8 * M_PI / 180) {
        narrow.key.push_back(s.key[i]);
        narrow.cur.push_back(s.cur[i]);
      }
    PlanarEpipolarOptions o;
    o.min_inliers = 3;
    const PlanarEpipolarResult rn = refinePlanarEpipolar(narrow.key, narrow.cur, theta, phi, o);
    if (!rn.ok || rn.phi_sigma > r.phi_sigma) ++bunched_larger;
    ratios.push_back(rn.ok ? rn.phi_sigma / r.phi_sigma : std::numeric_limits<double>::infinity());
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  std::printf("[figures] %d of %d scenes within 3 sigma; the bunched pairs' direction sigma larger in %d, "
              "%.1f times (median)\n",
              within, scenes, bunched_larger, ratios[ratios.size() / 2]);
  EXPECT_GE(within, 97);
  EXPECT_GE(bunched_larger, 90);
  EXPECT_GE(ratios[ratios.size() / 2], 2.0);
}

TEST(PlanarEpipolar, BadInputs) {
  std::vector<Eigen::Vector3d> a(5, Eigen::Vector3d::UnitX()), b(4, Eigen::Vector3d::UnitX());
  EXPECT_THROW(refinePlanarEpipolar(a, b, 0, 0), InputError);
  PlanarEpipolarOptions o;
  o.residual_scale = std::nan("");
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.min_inliers = 2;
  EXPECT_THROW(o.validate(), InputError);
  // Too few pairs with parallax: not ok, with a reason.
  b.push_back(Eigen::Vector3d::UnitX());
  const PlanarEpipolarResult r = refinePlanarEpipolar(a, b, 0, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_FALSE(refinePlanarEpipolar(a, b, std::nan(""), 0).ok);
}

}  // namespace
}  // namespace vmnav
