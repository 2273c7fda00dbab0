#include "vmnav/camera/central_camera.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <tuple>
#include <vector>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {
constexpr double kHalfPi = 1.5707963267948966;

double elevationOf(const Eigen::Vector3d& X) {
  return std::atan2(-X.z(), std::hypot(X.x(), X.y()));
}
}  // namespace

void CentralCameraParameters::validate(const std::string& source) const {
  std::vector<std::string> bad;
  auto add = [&bad](const std::string& field, const std::string& what) {
    bad.push_back("field '" + field + "' " + what);
  };
  if (width <= 0) add("image_width", "must be a positive size, got " + std::to_string(width));
  if (height <= 0) add("image_height", "must be a positive size, got " + std::to_string(height));
  if (!std::isfinite(gx) || gx <= 0) add("gx", "must be a positive finite focal (px), got " + formatValue(gx));
  if (!std::isfinite(gy) || gy <= 0) add("gy", "must be a positive finite focal (px), got " + formatValue(gy));
  if (!std::isfinite(s)) add("s", "must be finite, got " + formatValue(s));
  if (!std::isfinite(xi) || xi < 0) add("xi", "must be finite and >= 0, got " + formatValue(xi));
  if (!std::isfinite(u0) || (width > 0 && (u0 < 0 || u0 > width - 1)))
    add("u0", "principal point must lie inside the image [0, " + std::to_string(width - 1) + "], got " +
                  formatValue(u0));
  if (!std::isfinite(v0) || (height > 0 && (v0 < 0 || v0 > height - 1)))
    add("v0", "principal point must lie inside the image [0, " + std::to_string(height - 1) + "], got " +
                  formatValue(v0));
  const double d[4] = {distortion.k1, distortion.k2, distortion.p1, distortion.p2};
  const char* dn[4] = {"k1", "k2", "p1", "p2"};
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(d[i]) || std::abs(d[i]) > 10.0)
      add(std::string("distortion.") + dn[i], "must be finite with |value| <= 10, got " + formatValue(d[i]));
  if (has_elevation_limits) {
    if (!std::isfinite(min_elevation) || min_elevation < -kHalfPi - 1e-9 || min_elevation > kHalfPi + 1e-9)
      add("min_elevation", "must be within [-90, 90] deg, got " + formatValue(min_elevation * 180 / M_PI) + " deg");
    if (!std::isfinite(max_elevation) || max_elevation < -kHalfPi - 1e-9 || max_elevation > kHalfPi + 1e-9)
      add("max_elevation", "must be within [-90, 90] deg, got " + formatValue(max_elevation * 180 / M_PI) + " deg");
    if (std::isfinite(min_elevation) && std::isfinite(max_elevation) && min_elevation >= max_elevation)
      add("min_elevation", "must be below max_elevation, got " + formatValue(min_elevation * 180 / M_PI) +
                               " >= " + formatValue(max_elevation * 180 / M_PI) + " deg");
  }
  if (bad.empty()) return;
  std::ostringstream os;
  for (std::size_t i = 0; i < bad.size(); ++i) os << (i ? "; " : "") << bad[i];
  throw InputError(source, "", os.str());
}

CentralCamera::CentralCamera(const CentralCameraParameters& p, const std::string& source) : p_(p) {
  p_.validate(source);
}

CentralCamera CentralCamera::pinhole(int width, int height, double f) {
  CentralCameraParameters p;
  p.width = width;
  p.height = height;
  p.gx = p.gy = f;
  p.u0 = (width - 1) / 2.0;
  p.v0 = (height - 1) / 2.0;
  return CentralCamera(p);
}

Eigen::Matrix3d CentralCamera::K() const {
  Eigen::Matrix3d K;
  K << p_.gx, p_.s, p_.u0, 0, p_.gy, p_.v0, 0, 0, 1;
  return K;
}

Eigen::Vector2d CentralCamera::distort(const Eigen::Vector2d& m) const {
  const Distortion& d = p_.distortion;
  if (d.isZero()) return m;
  const double x = m.x(), y = m.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + d.k1 * r2 + d.k2 * r2 * r2;
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}

std::optional<Eigen::Vector2d> CentralCamera::undistort(const Eigen::Vector2d& md) const {
  const Distortion& d = p_.distortion;
  if (d.isZero()) return md;
  // Newton iterations with the analytic Jacobian and step halving: converges
  // wherever the distortion is locally invertible (a plain fixed-point iteration
  // diverges near the border of wide-angle images).
  auto jacobian = [&d](const Eigen::Vector2d& m) {
    const double x = m.x(), y = m.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + d.k1 * r2 + d.k2 * r2 * r2;
    const double dr = 2.0 * d.k1 + 4.0 * d.k2 * r2;  // d(radial)/d(r2) * 2
    Eigen::Matrix2d j;
    j(0, 0) = radial + x * dr * x + 2 * d.p1 * y + 6 * d.p2 * x;
    j(0, 1) = x * dr * y + 2 * d.p1 * x + 2 * d.p2 * y;
    j(1, 0) = y * dr * x + 2 * d.p1 * x + 2 * d.p2 * y;
    j(1, 1) = radial + y * dr * y + 6 * d.p1 * y + 2 * d.p2 * x;
    return j;
  };
  Eigen::Vector2d m = md;
  double err = (distort(m) - md).norm();
  for (int it = 0; it < 50 && err > 1e-15 * (1.0 + md.norm()); ++it) {
    const Eigen::Matrix2d j = jacobian(m);
    if (!(std::abs(j.determinant()) > 1e-12)) return std::nullopt;
    const Eigen::Vector2d step = j.inverse() * (distort(m) - md);
    double t = 1.0;
    Eigen::Vector2d next = m - step;
    double next_err = (distort(next) - md).norm();
    while (!(next_err < err) && t > 1e-6) {
      t *= 0.5;
      next = m - t * step;
      next_err = (distort(next) - md).norm();
    }
    if (!(next_err < err)) break;
    m = next;
    err = next_err;
  }
  if (!m.allFinite() || err > 1e-9 * (1.0 + md.norm())) return std::nullopt;
  return m;
}

Eigen::Vector2d CentralCamera::normalize(const Eigen::Vector2d& px) const {
  const double y = (px.y() - p_.v0) / p_.gy;
  const double x = (px.x() - p_.u0 - p_.s * y) / p_.gx;
  auto m = undistort({x, y});
  return m ? *m : Eigen::Vector2d(x, y);
}

Eigen::Vector2d CentralCamera::denormalize(const Eigen::Vector2d& m) const {
  const Eigen::Vector2d md = distort(m);
  return {p_.gx * md.x() + p_.s * md.y() + p_.u0, p_.gy * md.y() + p_.v0};
}

std::optional<Eigen::Vector2d> CentralCamera::projectToNormalized(const Eigen::Vector3d& cX) const {
  const double n = cX.norm();
  if (!(n > 0) || !std::isfinite(n)) return std::nullopt;
  const Eigen::Vector3d Xs = cX / n;
  const double denom = Xs.z() + p_.xi;
  if (denom <= 1e-12) return std::nullopt;
  return Eigen::Vector2d(Xs.x() / denom, Xs.y() / denom);
}

std::optional<Eigen::Vector2d> CentralCamera::projectUnbounded(const Eigen::Vector3d& cX) const {
  auto m = projectToNormalized(cX);
  if (!m) return std::nullopt;
  return denormalize(*m);
}

std::optional<Eigen::Vector2d> CentralCamera::project(const Eigen::Vector3d& cX) const {
  auto px = projectUnbounded(cX);
  if (!px) return std::nullopt;
  if (px->x() < -0.5 || px->y() < -0.5 || px->x() > p_.width - 0.5 || px->y() > p_.height - 0.5)
    return std::nullopt;
  if (!rayInFieldOfView(cX)) return std::nullopt;
  return px;
}

std::optional<Eigen::Vector3d> CentralCamera::liftNormalized(const Eigen::Vector2d& m) const {
  const double r2 = m.squaredNorm();
  const double arg = 1.0 + (1.0 - p_.xi * p_.xi) * r2;
  if (!(arg >= 0.0) || !std::isfinite(r2)) return std::nullopt;
  const double lambda = (p_.xi + std::sqrt(arg)) / (r2 + 1.0);
  Eigen::Vector3d Xs(lambda * m.x(), lambda * m.y(), lambda - p_.xi);
  const double n = Xs.norm();
  if (!(n > 0)) return std::nullopt;
  return Xs / n;
}

std::optional<Eigen::Vector3d> CentralCamera::lift(const Eigen::Vector2d& px) const {
  if (!px.allFinite()) return std::nullopt;
  const double y = (px.y() - p_.v0) / p_.gy;
  const double x = (px.x() - p_.u0 - p_.s * y) / p_.gx;
  auto m = undistort({x, y});
  if (!m) return std::nullopt;
  return liftNormalized(*m);
}

bool CentralCamera::rayInFieldOfView(const Eigen::Vector3d& cX) const {
  if (!p_.has_elevation_limits) return true;
  const double e = elevationOf(cX);
  return e >= p_.min_elevation && e <= p_.max_elevation;
}

bool CentralCamera::isVisible(const Eigen::Vector2d& px) const {
  if (!(px.x() >= -0.5 && px.y() >= -0.5 && px.x() <= p_.width - 0.5 && px.y() <= p_.height - 0.5))
    return false;
  auto ray = lift(px);
  return ray && rayInFieldOfView(*ray);
}

cv::Mat CentralCamera::fieldOfViewMask() const {
  cv::Mat mask(p_.height, p_.width, CV_8UC1, cv::Scalar(255));
  if (!p_.has_elevation_limits && p_.distortion.isZero() && p_.xi <= 1.0) return mask;
  for (int v = 0; v < p_.height; ++v) {
    auto* row = mask.ptr<unsigned char>(v);
    for (int u = 0; u < p_.width; ++u) {
      auto ray = lift(Eigen::Vector2d(u, v));
      row[u] = (ray && rayInFieldOfView(*ray)) ? 255 : 0;
    }
  }
  return mask;
}

CentralCamera CentralCamera::perturbed(double focal_scale_x, double focal_scale_y, double du, double dv,
                                       double xi_scale) const {
  CentralCameraParameters p = p_;
  p.gx *= focal_scale_x;
  p.gy *= focal_scale_y;
  p.u0 += du;
  p.v0 += dv;
  p.xi *= xi_scale;
  return CentralCamera(p, "perturbed camera");
}

vpCameraParameters CentralCamera::toVisp() const {
  if (!isPerspective())
    throw InputError("", "xi", "ViSP's camera model is perspective only, got xi = " + formatValue(p_.xi));
  if (p_.distortion.k1 == 0.0)
    return vpCameraParameters(p_.gx, p_.gy, p_.u0, p_.v0);
  return vpCameraParameters(p_.gx, p_.gy, p_.u0, p_.v0, p_.distortion.k1, -p_.distortion.k1);
}

CentralCamera CentralCamera::fromVisp(const vpCameraParameters& cam, int width, int height,
                                      const std::string& source) {
  CentralCameraParameters p;
  p.width = width;
  p.height = height;
  p.gx = cam.get_px();
  p.gy = cam.get_py();
  p.u0 = cam.get_u0();
  p.v0 = cam.get_v0();
  switch (cam.get_projModel()) {
    case vpCameraParameters::perspectiveProjWithoutDistortion:
      break;
    case vpCameraParameters::perspectiveProjWithDistortion:
      p.distortion.k1 = cam.get_kud();
      break;
    default:
      throw InputError(source, "model", "unsupported ViSP projection model (only perspective with or "
                                        "without distortion)");
  }
  return CentralCamera(p, source);
}

// Each fields() names every data member through a structured binding, so a
// member added without being compared here fails to compile.
namespace {

auto fields(const Distortion& d) {
  const auto& [k1, k2, p1, p2] = d;
  return std::tie(k1, k2, p1, p2);
}

auto fields(const CentralCameraParameters& p) {
  const auto& [width, height, xi, gx, gy, s, u0, v0, distortion, has_elevation_limits, min_elevation,
               max_elevation] = p;
  return std::tie(width, height, xi, gx, gy, s, u0, v0, distortion, has_elevation_limits, min_elevation,
                  max_elevation);
}

}  // namespace

bool operator==(const Distortion& a, const Distortion& b) { return fields(a) == fields(b); }
bool operator==(const CentralCameraParameters& a, const CentralCameraParameters& b) {
  return fields(a) == fields(b);
}
// A CentralCamera is its parameters: a member added beside them must be compared too.
static_assert(sizeof(CentralCamera) == sizeof(CentralCameraParameters), "compare the new CentralCamera member");
bool operator==(const CentralCamera& a, const CentralCamera& b) { return a.parameters() == b.parameters(); }

}  // namespace vmnav
