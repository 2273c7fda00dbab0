#include "vmnav/geometry/planar_epipolar.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PlanarEpipolarOptions::validate() const {
  internal::OptionErrors e("PlanarEpipolarOptions");
  e.require(std::isfinite(residual_scale) && residual_scale > 0, "residual_scale", residual_scale, "> 0");
  e.require(max_iterations >= 1, "max_iterations", max_iterations, ">= 1");
  e.require(std::isfinite(min_parallax) && min_parallax >= 0 && min_parallax < 1, "min_parallax", min_parallax,
            "in [0, 1) rad");
  e.require(min_inliers >= 3, "min_inliers", min_inliers, ">= 3");
  e.throwIfAny();
}

namespace {

Eigen::Vector3d rotz(double theta, const Eigen::Vector3d& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

/// The coplanarity residual of unit rays `a`, `b` and its gradient in (theta,
/// phi), from the cosines and sines of theta and phi.
double residualAndJacobian(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double ct, double st, double cp,
                           double sp, Eigen::Vector2d& J) {
  const Eigen::Vector3d rb(ct * b.x() - st * b.y(), st * b.x() + ct * b.y(), b.z());
  const Eigen::Vector3d drb(-st * b.x() - ct * b.y(), ct * b.x() - st * b.y(), 0.0);  // d(rb)/dtheta
  const Eigen::Vector3d n = a.cross(rb), dn = a.cross(drb);
  J = Eigen::Vector2d(dn.x() * cp + dn.y() * sp, -n.x() * sp + n.y() * cp);
  return n.x() * cp + n.y() * sp;
}

}  // namespace

double planarEpipolarResidual(const Eigen::Vector3d& key_level, const Eigen::Vector3d& cur_level, double theta,
                              double phi) {
  const Eigen::Vector3d n = key_level.cross(rotz(theta, cur_level));
  return n.x() * std::cos(phi) + n.y() * std::sin(phi);
}

PlanarEpipolarResult refinePlanarEpipolar(const std::vector<Eigen::Vector3d>& key_level,
                                          const std::vector<Eigen::Vector3d>& cur_level, double theta0,
                                          double phi0, const PlanarEpipolarOptions& options) {
  options.validate();
  if (key_level.size() != cur_level.size())
    throw InputError("refinePlanarEpipolar", "cur_level",
                     "size " + std::to_string(cur_level.size()) + " differs from key_level's " +
                         std::to_string(key_level.size()));
  PlanarEpipolarResult out;
  if (!std::isfinite(theta0) || !std::isfinite(phi0)) {
    out.reason = "non-finite initial guess";
    return out;
  }
  // Usable pairs: finite, unit, with parallax at the initial rotation.
  std::vector<std::size_t> use;
  use.reserve(key_level.size());
  for (std::size_t i = 0; i < key_level.size(); ++i) {
    const Eigen::Vector3d& a = key_level[i];
    const Eigen::Vector3d& b = cur_level[i];
    if (!a.allFinite() || !b.allFinite() || a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    if (a.normalized().cross(rotz(theta0, b.normalized())).norm() < options.min_parallax) continue;
    use.push_back(i);
  }
  if (static_cast<int>(use.size()) < options.min_inliers) {
    out.reason = "too few pairs with parallax (" + std::to_string(use.size()) + ")";
    return out;
  }
  const double c2 = options.residual_scale * options.residual_scale;
  double theta = theta0, phi = phi0;
  for (int it = 0; it < options.max_iterations; ++it) {
    Eigen::Matrix2d JtWJ = Eigen::Matrix2d::Zero();
    Eigen::Vector2d JtWe = Eigen::Vector2d::Zero();
    const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
    for (std::size_t i : use) {
      Eigen::Vector2d J;
      const double e = residualAndJacobian(key_level[i].normalized(), cur_level[i].normalized(), ct, st, cp, sp, J);
      const double w = 1.0 / (1.0 + e * e / c2);  // Cauchy (IRLS weight)
      JtWJ += w * J * J.transpose();
      JtWe += w * J * e;
    }
    JtWJ += 1e-9 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d delta = -JtWJ.ldlt().solve(JtWe);
    if (!delta.allFinite()) {
      out.reason = "singular normal equations";
      return out;
    }
    theta += delta.x();
    phi += delta.y();
    if (delta.norm() < 1e-9) break;
  }
  double sse = 0.0;
  int inliers = 0;
  Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();  // the inliers' normal equations
  {
    const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
    for (std::size_t i : use) {
      Eigen::Vector2d J;
      const double e = residualAndJacobian(key_level[i].normalized(), cur_level[i].normalized(), ct, st, cp, sp, J);
      if (std::abs(e) < 3.0 * options.residual_scale) {
        ++inliers;
        sse += e * e;
        JtJ += J * J.transpose();
      }
    }
  }
  {
    // Covariance residual_scale^2 (J^T J)^-1; a singular system: infinite.
    const double det = JtJ.determinant();
    const double inf = std::numeric_limits<double>::infinity();
    out.theta_sigma = det > 0 ? options.residual_scale * std::sqrt(JtJ(1, 1) / det) : inf;
    out.phi_sigma = det > 0 ? options.residual_scale * std::sqrt(JtJ(0, 0) / det) : inf;
  }
  out.theta = std::atan2(std::sin(theta), std::cos(theta));
  out.phi = std::atan2(std::sin(phi), std::cos(phi));
  out.inliers = inliers;
  out.rms = inliers > 0 ? std::sqrt(sse / inliers) : 0.0;
  if (inliers < options.min_inliers) {
    out.reason = "too few inliers (" + std::to_string(inliers) + ")";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace vmnav
