#include "vmnav/camera/central_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/ccalib/omnidir.hpp>
#include <random>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

/// Round trips pixel -> ray -> pixel (px) and ray -> pixel -> ray (rad).
constexpr double kPixelRoundTripTol = 1e-6;
constexpr double kRayRoundTripTol = 1e-9;
/// Agreement with cv::omnidir and ViSP projections (px).
constexpr double kReferenceTol = 1e-6;
/// Random points per configuration (at least).
constexpr int kMinPoints = 1000;

Distortion someDistortion() { return Distortion{-0.12, 0.02, 4e-4, -3e-4}; }

/// A camera of the unified model for a given xi, sized so that the image covers
/// a typical field of view of that sensor type.
CentralCamera makeCamera(double xi, bool distorted, double skew = 0.0) {
  CentralCameraParameters p;
  p.xi = xi;
  if (xi == 0.0) {
    p.width = 640;
    p.height = 480;
    p.gx = 420.0;
    p.gy = 415.0;
  } else {
    p.width = 800;
    p.height = 700;
    p.gx = 150.0 + 60.0 * xi;
    p.gy = p.gx * 1.01;
  }
  p.s = skew;
  p.u0 = 0.5 * (p.width - 1) + 3.25;
  p.v0 = 0.5 * (p.height - 1) - 2.5;
  if (distorted) p.distortion = someDistortion();
  return CentralCamera(p, "test camera");
}

struct Config {
  double xi;
  bool distorted;
};

std::vector<Config> configs() {
  std::vector<Config> c;
  for (double xi : {0.0, 0.3, 0.8, 1.0})
    for (bool d : {false, true}) c.push_back({xi, d});
  return c;
}

std::string label(const Config& c) {
  return "xi " + std::to_string(c.xi) + (c.distorted ? " distorted" : " undistorted");
}

/// Random rays whose projection is inside the image.
std::vector<Eigen::Vector3d> randomVisibleRays(const CentralCamera& cam, std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 200 * n && static_cast<int>(out.size()) < n; ++i) {
    Eigen::Vector3d r(g(rng), g(rng), g(rng));
    if (cam.isPerspective()) r.z() = std::abs(r.z()) + 0.3;
    r.normalize();
    if (r.z() + cam.xi() < 0.05) continue;
    if (!cam.project(r)) continue;
    out.push_back(r);
  }
  return out;
}

TEST(CentralCamera, EqualityCoversEveryField) {
  CentralCameraParameters base;
  base.width = base.height = 640;
  base.xi = 1.0;
  base.gx = base.gy = 173.2;
  base.u0 = base.v0 = 319.5;
  base.has_elevation_limits = true;
  base.min_elevation = -0.9;
  base.max_elevation = 0.5;
  EXPECT_TRUE(CentralCamera(base) == CentralCamera(base));
  EXPECT_FALSE(CentralCamera(base) != CentralCamera(base));
  const std::vector<std::function<void(CentralCameraParameters&)>> changes = {
      [](CentralCameraParameters& p) { p.width += 1; },
      [](CentralCameraParameters& p) { p.height += 1; },
      [](CentralCameraParameters& p) { p.xi = 0.9; },
      [](CentralCameraParameters& p) { p.gx += 1; },
      [](CentralCameraParameters& p) { p.gy += 1; },
      [](CentralCameraParameters& p) { p.s = 0.1; },
      [](CentralCameraParameters& p) { p.u0 += 1; },
      [](CentralCameraParameters& p) { p.v0 += 1; },
      [](CentralCameraParameters& p) { p.distortion.k1 = 0.01; },
      [](CentralCameraParameters& p) { p.distortion.k2 = 0.01; },
      [](CentralCameraParameters& p) { p.distortion.p1 = 0.001; },
      [](CentralCameraParameters& p) { p.distortion.p2 = 0.001; },
      [](CentralCameraParameters& p) { p.has_elevation_limits = false; },
      [](CentralCameraParameters& p) { p.min_elevation = -1.0; },
      [](CentralCameraParameters& p) { p.max_elevation = 0.6; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    CentralCameraParameters p = base;
    changes[i](p);
    EXPECT_FALSE(p == base) << "change " << i;
    EXPECT_TRUE(CentralCamera(p) != CentralCamera(base)) << "change " << i;
  }
  EXPECT_TRUE(Distortion{} == Distortion{});
  EXPECT_TRUE((Distortion{0, 0, 0, 1e-9}) != Distortion{});
}

TEST(CentralCamera, LiftingInvertsProjection) {
  std::mt19937_64 rng(17);
  for (const Config& cfg : configs()) {
    const CentralCamera cam = makeCamera(cfg.xi, cfg.distorted, 0.8);
    // ray -> pixel -> ray, with random depths (projection is scale invariant).
    std::uniform_real_distribution<double> depth(0.1, 50.0);
    const auto rays = randomVisibleRays(cam, rng, 2 * kMinPoints);
    ASSERT_GE(static_cast<int>(rays.size()), kMinPoints) << label(cfg);
    double max_ray_err = 0.0;
    for (const auto& r : rays) {
      const auto px = cam.project(depth(rng) * r);
      ASSERT_TRUE(px.has_value());
      const auto back = cam.lift(*px);
      ASSERT_TRUE(back.has_value()) << label(cfg);
      EXPECT_NEAR(back->norm(), 1.0, 1e-12);
      max_ray_err = std::max(max_ray_err, std::atan2(back->cross(r).norm(), back->dot(r)));
    }
    EXPECT_LT(max_ray_err, kRayRoundTripTol) << label(cfg);
    // pixel -> ray -> pixel over random pixels of the image.
    std::uniform_real_distribution<double> uu(0.0, cam.width() - 1.0), uv(0.0, cam.height() - 1.0);
    int tested = 0;
    double max_px_err = 0.0;
    for (int i = 0; i < 20 * kMinPoints && tested < 2 * kMinPoints; ++i) {
      const Eigen::Vector2d px(uu(rng), uv(rng));
      const auto ray = cam.lift(px);
      if (!ray) continue;  // outside the lifting domain
      const auto again = cam.projectUnbounded(*ray);
      ASSERT_TRUE(again.has_value()) << label(cfg);
      max_px_err = std::max(max_px_err, (*again - px).norm());
      ++tested;
    }
    EXPECT_GE(tested, kMinPoints) << label(cfg);
    EXPECT_LT(max_px_err, kPixelRoundTripTol) << label(cfg);
  }
}

TEST(CentralCamera, ProjectionMatchesOpenCvOmnidir) {
  // cv::omnidir's K is [fx s cx; 0 fy cy; 0 0 1] and u = fx xd + s yd + cx: the
  // same K as ours. A non-zero skew checks that convention.
  std::mt19937_64 rng(23);
  for (const Config& cfg : configs()) {
    const CentralCamera cam = makeCamera(cfg.xi, cfg.distorted, 1.7);
    const auto rays = randomVisibleRays(cam, rng, kMinPoints);
    ASSERT_GE(static_cast<int>(rays.size()), kMinPoints) << label(cfg);
    std::vector<cv::Vec3d> object;
    for (const auto& r : rays) object.emplace_back(2.0 * r.x(), 2.0 * r.y(), 2.0 * r.z());
    const CentralCameraParameters& p = cam.parameters();
    const cv::Matx33d k(p.gx, p.s, p.u0, 0, p.gy, p.v0, 0, 0, 1);
    const cv::Vec4d d(p.distortion.k1, p.distortion.k2, p.distortion.p1, p.distortion.p2);
    std::vector<cv::Vec2d> image;
    cv::omnidir::projectPoints(object, image, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, p.xi, d);
    ASSERT_EQ(image.size(), object.size());
    double max_err = 0.0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const auto px = cam.project(2.0 * rays[i]);
      ASSERT_TRUE(px.has_value());
      max_err = std::max(max_err, std::hypot(px->x() - image[i][0], px->y() - image[i][1]));
    }
    EXPECT_LT(max_err, kReferenceTol) << label(cfg);
  }
}

TEST(CentralCamera, PerspectiveMatchesVisp) {
  std::mt19937_64 rng(29);
  for (bool distorted : {false, true}) {
    CentralCameraParameters p = makeCamera(0.0, false).parameters();
    const double kud = -0.18;
    if (distorted) p.distortion.k1 = kud;  // ViSP's model has this single radial term
    const CentralCamera cam(p);
    const vpCameraParameters vcam = distorted ? vpCameraParameters(p.gx, p.gy, p.u0, p.v0, kud, -kud)
                                              : vpCameraParameters(p.gx, p.gy, p.u0, p.v0);
    const auto rays = randomVisibleRays(cam, rng, kMinPoints);
    ASSERT_GE(static_cast<int>(rays.size()), kMinPoints);
    double max_proj = 0.0, max_norm = 0.0;
    for (const auto& r : rays) {
      const double x = r.x() / r.z(), y = r.y() / r.z();
      double u = 0.0, v = 0.0;
      vpMeterPixelConversion::convertPoint(vcam, x, y, u, v);
      const auto px = cam.project(r);
      ASSERT_TRUE(px.has_value());
      max_proj = std::max(max_proj, std::hypot(px->x() - u, px->y() - v));
      if (!distorted) {
        // ViSP's pixel -> meter is exact without distortion (an approximation with it).
        double xm = 0.0, ym = 0.0;
        vpPixelMeterConversion::convertPoint(vcam, u, v, xm, ym);
        max_norm = std::max(max_norm, (cam.normalize(*px) - Eigen::Vector2d(xm, ym)).norm());
      }
    }
    EXPECT_LT(max_proj, kReferenceTol) << (distorted ? "with kud" : "without distortion");
    EXPECT_LT(max_norm, 1e-12);
    // Conversions both ways.
    const vpCameraParameters back = cam.toVisp();
    EXPECT_DOUBLE_EQ(back.get_px(), p.gx);
    EXPECT_DOUBLE_EQ(back.get_v0(), p.v0);
    if (distorted) {
      EXPECT_DOUBLE_EQ(back.get_kud(), kud);
    }
    const CentralCamera from = CentralCamera::fromVisp(vcam, p.width, p.height);
    EXPECT_DOUBLE_EQ(from.parameters().distortion.k1, distorted ? kud : 0.0);
    EXPECT_DOUBLE_EQ(from.parameters().gy, p.gy);
  }
  EXPECT_THROW(makeCamera(0.8, false).toVisp(), InputError);
}

TEST(CentralCamera, ProjectionDomainAndMask) {
  const CentralCamera persp = makeCamera(0.0, false);
  EXPECT_FALSE(persp.project(Eigen::Vector3d(0, 0, -1)).has_value());  // behind
  EXPECT_FALSE(persp.project(Eigen::Vector3d::Zero()).has_value());
  EXPECT_FALSE(persp.project(Eigen::Vector3d(10, 0, 1)).has_value());  // outside the image
  EXPECT_TRUE(persp.projectUnbounded(Eigen::Vector3d(10, 0, 1)).has_value());
  const CentralCamera cata = makeCamera(0.8, false);
  // Rays with z < 0 project while z + xi > 0.
  EXPECT_TRUE(cata.projectUnbounded(Eigen::Vector3d(1, 0, -0.5)).has_value());
  EXPECT_FALSE(cata.projectUnbounded(Eigen::Vector3d(0.3, 0, -1)).has_value());
  // Elevation limits.
  CentralCameraParameters p = cata.parameters();
  p.has_elevation_limits = true;
  p.min_elevation = -50.0 * M_PI / 180;
  p.max_elevation = 20.0 * M_PI / 180;
  const CentralCamera masked(p);
  const auto atElevation = [](double deg) {
    const double e = deg * M_PI / 180;
    return Eigen::Vector3d(std::cos(e), 0.0, -std::sin(e));
  };
  EXPECT_TRUE(masked.rayInFieldOfView(atElevation(0)));
  EXPECT_FALSE(masked.rayInFieldOfView(atElevation(-60)));
  EXPECT_FALSE(masked.rayInFieldOfView(atElevation(25)));
  EXPECT_FALSE(masked.project(atElevation(-60)).has_value());
  const cv::Mat mask = masked.fieldOfViewMask();
  ASSERT_EQ(mask.rows, p.height);
  ASSERT_EQ(mask.cols, p.width);
  EXPECT_EQ(mask.at<std::uint8_t>(static_cast<int>(p.v0), static_cast<int>(p.u0)), 0);  // the centre is masked
  const auto horizon = masked.project(atElevation(0));
  ASSERT_TRUE(horizon.has_value());
  EXPECT_EQ(mask.at<std::uint8_t>(static_cast<int>(std::lround(horizon->y())), static_cast<int>(std::lround(horizon->x()))),
            255);
}

TEST(CentralCamera, PinholeAndPerturbed) {
  const CentralCamera c = CentralCamera::pinhole(640, 480, 400.0);
  EXPECT_DOUBLE_EQ(c.parameters().u0, 319.5);
  EXPECT_DOUBLE_EQ(c.parameters().v0, 239.5);
  const auto centre = c.project(Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(centre.has_value());
  EXPECT_DOUBLE_EQ(centre->x(), 319.5);
  const CentralCamera q = c.perturbed(1.05, 0.95, 2.0, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(q.parameters().gx, 420.0);
  EXPECT_DOUBLE_EQ(q.parameters().gy, 380.0);
  EXPECT_DOUBLE_EQ(q.parameters().u0, 321.5);
  EXPECT_DOUBLE_EQ(q.parameters().v0, 238.5);
  Eigen::Matrix3d k;
  k << 400, 0, 319.5, 0, 400, 239.5, 0, 0, 1;
  EXPECT_EQ(c.K(), k);
}

TEST(CentralCamera, DefaultHandEyeMatchesItsDocumentation) {
  // Perspective: 0.30 m up, 0.10 m forward, z_c = x_r.
  const vpHomogeneousMatrix p = defaultHandEye(false);
  EXPECT_DOUBLE_EQ(p[0][3], 0.10);
  EXPECT_DOUBLE_EQ(p[2][3], 0.30);
  EXPECT_DOUBLE_EQ(p[0][2], 1.0);   // z_c along x_r
  EXPECT_DOUBLE_EQ(p[1][0], -1.0);  // x_c along -y_r
  // Catadioptric: 0.45 m up, z_c = -z_r, x_c = -y_r.
  const vpHomogeneousMatrix c = defaultHandEye(true);
  EXPECT_DOUBLE_EQ(c[2][3], 0.45);
  EXPECT_DOUBLE_EQ(c[2][2], -1.0);
  EXPECT_DOUBLE_EQ(c[1][0], -1.0);
  EXPECT_TRUE(c.isAnHomogeneousMatrix());
}

}  // namespace
}  // namespace vmnav
