#pragma once
/// @file
/// Synthetic planar scenes for the geometry tests and benchmarks: a reference
/// unified camera model (no distortion, independent of vmnav::camera), random
/// points on a plane seen from a key and a current camera, pixel noise and outliers.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace vmnav {
namespace test {

/// A distortion-free unified-model camera (xi = 0: pinhole), the reference of
/// the geometry tests. Pixel (0, 0) is the centre of the top-left pixel.
struct RefCamera {
  int width = 640;      ///< (px)
  int height = 480;     ///< (px)
  double xi = 0.0;      ///< mirror parameter
  double g = 420.0;     ///< generalized focal (px), same on both axes
  double u0 = 319.5;    ///< principal point (px)
  double v0 = 239.5;    ///< principal point (px)
  double min_elevation = -10.0;  ///< (rad) rays below are masked (catadioptric only)

  /// Pinhole 640x480 camera, f = 420 px.
  static RefCamera perspective() { return RefCamera{}; }
  /// Catadioptric 800x800 camera (xi = 0.8, g = 200 px) with its axis pointing
  /// down; sees from 60 deg below the horizon up to 20-30 deg above it (z < 0 rays).
  static RefCamera catadioptric() {
    RefCamera c;
    c.width = 800;
    c.height = 800;
    c.u0 = 399.5;
    c.v0 = 399.5;
    c.xi = 0.8;
    c.g = 200.0;
    c.min_elevation = -60.0 * M_PI / 180.0;
    return c;
  }

  bool isCatadioptric() const { return xi > 0.0; }

  /// Projects a point of the camera frame, nullopt when not visible.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& x) const {
    const double n = x.norm();
    if (!(n > 0.0)) return std::nullopt;
    const Eigen::Vector3d s = x / n;
    const double den = s.z() + xi;
    if (!(den > 1e-9)) return std::nullopt;
    if (isCatadioptric()) {
      const double elevation = std::atan2(-s.z(), std::hypot(s.x(), s.y()));
      if (elevation < min_elevation) return std::nullopt;
    }
    const Eigen::Vector2d p(g * s.x() / den + u0, g * s.y() / den + v0);
    if (p.x() < 0.0 || p.y() < 0.0 || p.x() > width - 1.0 || p.y() > height - 1.0) return std::nullopt;
    return p;
  }

  /// Lifts a pixel to its unit ray.
  Eigen::Vector3d lift(const Eigen::Vector2d& p) const {
    const double x = (p.x() - u0) / g, y = (p.y() - v0) / g;
    const double r2 = x * x + y * y;
    const double lambda = (xi + std::sqrt(1.0 + (1.0 - xi * xi) * r2)) / (r2 + 1.0);
    return Eigen::Vector3d(lambda * x, lambda * y, lambda - xi).normalized();
  }

  /// Angle (rad) seen by one pixel (radially) where the scene is: near the
  /// principal point for a pinhole, at the horizon for a catadioptric camera.
  double anglePerPixel() const {
    const double r = isCatadioptric() ? g / xi : 60.0;
    const Eigen::Vector3d a = lift(Eigen::Vector2d(u0 + r, v0));
    const Eigen::Vector3d b = lift(Eigen::Vector2d(u0 + r + 1.0, v0));
    return std::acos(std::min(1.0, a.dot(b)));
  }

  /// Largest angle (rad) seen by one pixel in the visible region: at the
  /// principal point for a pinhole, at the inner mask edge for a catadioptric camera.
  double maxAnglePerPixel() const {
    double r = 0.0;
    if (isCatadioptric()) r = g * std::cos(min_elevation) / (xi - std::sin(min_elevation));
    const Eigen::Vector3d a = lift(Eigen::Vector2d(u0 + r, v0));
    const Eigen::Vector3d b = lift(Eigen::Vector2d(u0 + r + 1.0, v0));
    return std::acos(std::min(1.0, a.dot(b)));
  }
};

/// Rigid transform `aMb` as rotation + translation (a_X = aRb b_X + atb).
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + t; }
  Pose inverse() const { return Pose{R.transpose(), -R.transpose() * t}; }
  Pose operator*(const Pose& o) const { return Pose{R * o.R, R * o.t + t}; }
};

/// A robot pose on the ground (x forward, y left, yaw about z up) as `aMr`.
inline Pose planarPose(double x, double y, double yaw) {
  Pose p;
  p.R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.t = Eigen::Vector3d(x, y, 0.0);
  return p;
}

/// Hand-eye of a perspective camera 0.30 m above the axle, 0.10 m forward, looking
/// forward (z_c = x_r, x_c = -y_r, y_c = -z_r).
inline Pose perspectiveHandEye() {
  Pose p;
  p.R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  p.t = Eigen::Vector3d(0.10, 0.0, 0.30);
  return p;
}

/// Hand-eye of a catadioptric sensor 0.45 m above the axle, axis down
/// (z_c = -z_r, x_c = -y_r, y_c = -x_r).
inline Pose catadioptricHandEye() {
  Pose p;
  p.R << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  p.t = Eigen::Vector3d(0.0, 0.0, 0.45);
  return p;
}

/// Correspondences of a synthetic planar scene.
struct PlanarScene {
  std::vector<Eigen::Vector3d> key_rays, cur_rays;  ///< noisy unit rays
  std::vector<Eigen::Vector2d> key_px, cur_px;      ///< noisy pixels
  std::vector<Eigen::Vector3d> key_rays_true, cur_rays_true;  ///< noise-free rays of the inliers
  std::vector<bool> outlier;                        ///< true for replaced correspondences
  Eigen::Matrix3d cHk = Eigen::Matrix3d::Identity();  ///< true homography, det 1
};

/// Scene parameters.
struct SceneSpec {
  RefCamera camera;
  Pose cMk;                                         ///< key camera in the current camera
  Eigen::Vector3d nk = Eigen::Vector3d::UnitZ();    ///< plane normal in the key camera frame
  double dk = 3.0;                                  ///< plane distance to the key camera (m)
  int num_points = 200;
  double noise_px = 0.5;                            ///< Gaussian pixel noise (px, per axis)
  double outlier_ratio = 0.3;
  std::uint64_t seed = 7;
};

/// Draws points uniformly in the key image, keeps those on the plane in front of
/// the key camera and visible in the current one, adds noise and outliers.
inline PlanarScene makePlanarScene(const SceneSpec& spec) {
  PlanarScene s;
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> uu(0.0, spec.camera.width - 1.0), uv(0.0, spec.camera.height - 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, spec.noise_px);
  const RefCamera& cam = spec.camera;
  s.cHk = spec.cMk.R + spec.cMk.t * spec.nk.transpose() / spec.dk;
  s.cHk /= std::cbrt(s.cHk.determinant());
  const int num_outliers = static_cast<int>(std::lround(spec.outlier_ratio * spec.num_points));
  int attempts = 0;
  while (static_cast<int>(s.key_rays.size()) < spec.num_points && attempts < 1000000) {
    ++attempts;
    const Eigen::Vector2d pk(uu(rng), uv(rng));
    if (!cam.project(cam.lift(pk) * 5.0)) continue;  // masked in the key image
    const Eigen::Vector3d rk = cam.lift(pk);
    const double dn = spec.nk.dot(rk);
    if (!(dn > 1e-3)) continue;
    const Eigen::Vector3d kX = rk * (spec.dk / dn);
    if (kX.norm() > 40.0) continue;
    const Eigen::Vector3d cX = spec.cMk.apply(kX);
    const auto pc = cam.project(cX);
    if (!pc) continue;
    Eigen::Vector2d pk_n = pk + Eigen::Vector2d(noise(rng), noise(rng));
    Eigen::Vector2d pc_n = *pc + Eigen::Vector2d(noise(rng), noise(rng));
    const bool is_outlier = static_cast<int>(s.key_rays.size()) < num_outliers;
    if (is_outlier) {
      // A random visible pixel of the current image, far from the true match.
      for (int k = 0; k < 1000; ++k) {
        const Eigen::Vector2d q(uu(rng), uv(rng));
        if (!cam.project(cam.lift(q) * 5.0)) continue;
        if ((q - *pc).norm() < 20.0) continue;
        pc_n = q;
        break;
      }
    }
    s.key_px.push_back(pk_n);
    s.cur_px.push_back(pc_n);
    s.key_rays.push_back(cam.lift(pk_n));
    s.cur_rays.push_back(cam.lift(pc_n));
    s.key_rays_true.push_back(rk);
    s.cur_rays_true.push_back(cX.normalized());
    s.outlier.push_back(is_outlier);
  }
  // Shuffle so that outliers are not grouped.
  std::vector<std::size_t> order(s.key_rays.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  PlanarScene out;
  out.cHk = s.cHk;
  for (std::size_t i : order) {
    out.key_rays.push_back(s.key_rays[i]);
    out.cur_rays.push_back(s.cur_rays[i]);
    out.key_px.push_back(s.key_px[i]);
    out.cur_px.push_back(s.cur_px[i]);
    out.key_rays_true.push_back(s.key_rays_true[i]);
    out.cur_rays_true.push_back(s.cur_rays_true[i]);
    out.outlier.push_back(s.outlier[i]);
  }
  return out;
}

/// Angle (rad) of the rotation R_a^T R_b.
inline double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = 0.5 * ((a.transpose() * b).trace() - 1.0);
  return std::acos(std::max(-1.0, std::min(1.0, c)));
}

/// Angle (rad) between two vectors.
inline double vectorAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// RMS angle (rad) between `H key_true` and `cur_true` over the inliers of a scene:
/// the accuracy of an estimated homography against the truth.
inline double homographyTruthError(const Eigen::Matrix3d& cHk, const PlanarScene& s) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.key_rays.size(); ++i) {
    if (s.outlier[i]) continue;
    const Eigen::Vector3d y = cHk * s.key_rays_true[i];
    const double a = std::atan2(s.cur_rays_true[i].cross(y).norm(), s.cur_rays_true[i].dot(y));
    sum += a * a;
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0.0;
}

}  // namespace test
}  // namespace vmnav
