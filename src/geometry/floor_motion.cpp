#include "vmnav/geometry/floor_motion.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <Eigen/Dense>

#include "core/option_errors_internal.h"
#include "geometry/uniform_index_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/core/visp_eigen.h"

namespace vmnav {
namespace {

struct Frames {
  Eigen::Matrix3d rRc;
  Eigen::Vector3d rtc;
};

Frames framesOf(const vpHomogeneousMatrix& rMc) {
  return {rotationOf(rMc), translationOf(rMc)};
}

Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

/// Unit ray (camera frame) from the current camera to the key floor point `pk`
/// for the current robot pose `x` = (s, y, theta) in the key robot frame.
Eigen::Vector3d predictedRay(const Eigen::Vector2d& pk, const Eigen::Vector3d& x, const Frames& f) {
  const Eigen::Vector2d q = rot2(x.z()).transpose() * (pk - x.head<2>());
  const Eigen::Vector3d dir_r = Eigen::Vector3d(q.x(), q.y(), 0.0) - f.rtc;
  return (f.rRc.transpose() * dir_r).normalized();
}

/// floorPoint() with the hand-eye frames already extracted.
bool floorPointIn(const Eigen::Vector3d& ray_c, const Frames& f, double min_depression, Eigen::Vector2d& point_r) {
  if (!ray_c.allFinite() || ray_c.norm() <= 0) return false;
  if (!(f.rtc.z() > 1e-3)) return false;
  const Eigen::Vector3d d = f.rRc * ray_c.normalized();
  if (!(-d.z() > std::sin(min_depression))) return false;
  const double lambda = -f.rtc.z() / d.z();
  point_r = (f.rtc + lambda * d).head<2>();
  return true;
}

double rayAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

void FloorMotionOptions::validate() const {
  internal::OptionErrors e("FloorMotionOptions");
  e.require(std::isfinite(min_depression) && min_depression >= 0 && min_depression < 1.5, "min_depression",
            min_depression, "in [0, 1.5) rad");
  e.require(iterations >= 1, "iterations", iterations, ">= 1");
  e.require(std::isfinite(inlier_angle) && inlier_angle > 0 && inlier_angle < 0.5, "inlier_angle", inlier_angle,
            "in (0, 0.5) rad");
  e.require(min_inliers >= 2, "min_inliers", min_inliers, ">= 2");
  e.require(std::isfinite(min_inlier_ratio) && min_inlier_ratio >= 0 && min_inlier_ratio <= 1, "min_inlier_ratio",
            min_inlier_ratio, "in [0, 1]");
  e.require(refine_iterations >= 0, "refine_iterations", refine_iterations, ">= 0");
  e.throwIfAny();
}

bool floorPoint(const Eigen::Vector3d& ray_c, const vpHomogeneousMatrix& rMc, double min_depression,
                Eigen::Vector2d& point_r) {
  return floorPointIn(ray_c, framesOf(rMc), min_depression, point_r);
}

FloorMotionResult estimateFloorMotion(const std::vector<Eigen::Vector3d>& key_rays,
                                      const std::vector<Eigen::Vector3d>& cur_rays, const vpHomogeneousMatrix& rMc,
                                      const FloorMotionOptions& options) {
  return estimateFloorMotion(key_rays, cur_rays, rMc, rMc, options);
}

FloorMotionResult estimateFloorMotion(const std::vector<Eigen::Vector3d>& key_rays,
                                      const std::vector<Eigen::Vector3d>& cur_rays, const vpHomogeneousMatrix& key_rMc,
                                      const vpHomogeneousMatrix& rMc, const FloorMotionOptions& options) {
  options.validate();
  if (key_rays.size() != cur_rays.size())
    throw InputError("estimateFloorMotion", "rays",
                     "key and current ray lists differ in size: " + std::to_string(key_rays.size()) + " vs " +
                         std::to_string(cur_rays.size()));
  FloorMotionResult out;
  out.inliers.assign(key_rays.size(), false);
  const Frames f = framesOf(rMc), fk = framesOf(key_rMc);
  std::vector<std::size_t> idx;
  std::vector<Eigen::Vector2d> pk(key_rays.size()), pc(key_rays.size());
  std::vector<Eigen::Vector3d> cur_unit(key_rays.size());
  for (std::size_t i = 0; i < key_rays.size(); ++i) {
    if (!floorPointIn(key_rays[i], fk, options.min_depression, pk[i]) ||
        !floorPointIn(cur_rays[i], f, options.min_depression, pc[i]))
      continue;
    cur_unit[i] = cur_rays[i].normalized();
    idx.push_back(i);
  }
  out.num_floor_pairs = static_cast<int>(idx.size());
  const int needed = std::max(options.min_inliers,
                              static_cast<int>(std::ceil(options.min_inlier_ratio * static_cast<double>(idx.size()))));
  if (static_cast<int>(idx.size()) < options.min_inliers) {
    out.reason = "only " + std::to_string(idx.size()) + " pairs on the floor (need " +
                 std::to_string(options.min_inliers) + ")";
    return out;
  }
  auto countInliers = [&](const Eigen::Vector3d& x, std::vector<bool>* mask, double* sum) {
    int n = 0;
    double s = 0;
    for (std::size_t i : idx) {
      const double a = rayAngle(predictedRay(pk[i], x, f), cur_unit[i]);
      const bool in = a < options.inlier_angle;
      if (mask) (*mask)[i] = in;
      if (in) {
        ++n;
        s += a * a;
      }
    }
    if (sum) *sum = s;
    return n;
  };

  // RANSAC on two-pair samples: the 2D rigid transform mapping pc onto pk.
  std::mt19937_64 rng(options.seed);
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  int best_n = -1;
  double best_sum = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options.iterations; ++it) {
    const std::size_t a = idx[detail::uniformIndex(rng, idx.size())], b = idx[detail::uniformIndex(rng, idx.size())];
    const Eigen::Vector2d dk = pk[b] - pk[a], dc = pc[b] - pc[a];
    if (a == b || dk.norm() < 0.05 || dc.norm() < 0.05) continue;
    const double theta = std::atan2(dk.y(), dk.x()) - std::atan2(dc.y(), dc.x());
    const Eigen::Vector2d t = 0.5 * (pk[a] + pk[b]) - rot2(theta) * (0.5 * (pc[a] + pc[b]));
    const Eigen::Vector3d x(t.x(), t.y(), wrapAngle(theta));
    double sum = 0;
    const int n = countInliers(x, nullptr, &sum);
    if (n > best_n || (n == best_n && sum < best_sum)) {
      best_n = n;
      best_sum = sum;
      best = x;
    }
  }
  if (best_n < 2) {
    out.reason = "no two floor pairs far enough apart";
    return out;
  }

  // Gauss-Newton on the inliers: residual pred × meas (|.| = sin of the ray angle).
  // Residual pred x meas of pair i at x, and its forward-difference Jacobian.
  const auto residual = [&](std::size_t i, const Eigen::Vector3d& x, Eigen::Matrix3d* J) {
    const Eigen::Vector3d r0 = predictedRay(pk[i], x, f).cross(cur_unit[i]);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xe = x;
      xe(k) += 1e-6;
      J->col(k) = (predictedRay(pk[i], xe, f).cross(cur_unit[i]) - r0) / 1e-6;
    }
    return r0;
  };
  std::vector<bool> mask(key_rays.size(), false);
  countInliers(best, &mask, nullptr);
  for (int it = 0; it < options.refine_iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (std::size_t i : idx) {
      if (!mask[i]) continue;
      Eigen::Matrix3d J;
      const Eigen::Vector3d r0 = residual(i, best, &J);
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r0;
    }
    const Eigen::Vector3d dx = JtJ.ldlt().solve(-Jtr);
    if (!dx.allFinite()) break;
    best += dx;
    best.z() = wrapAngle(best.z());
    countInliers(best, &mask, nullptr);
    if (dx.norm() < 1e-9) break;
  }
  double sum = 0;
  out.num_inliers = countInliers(best, &out.inliers, &sum);
  out.rms_angle = out.num_inliers > 0 ? std::sqrt(sum / out.num_inliers) : 0.0;
  out.state = {best.x(), best.y(), best.z()};
  // The covariance of the fit: (J^T J)^-1 scaled by the residual variance per
  // component (each residual, pred x meas, has two degrees of freedom).
  if (out.num_inliers >= 4) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    double rr = 0;
    for (std::size_t i : idx) {
      if (!out.inliers[i]) continue;
      Eigen::Matrix3d J;
      const Eigen::Vector3d r0 = residual(i, best, &J);
      JtJ += J.transpose() * J;
      rr += r0.squaredNorm();
    }
    const double variance = rr / (2.0 * out.num_inliers - 3.0);
    Eigen::FullPivLU<Eigen::Matrix3d> lu(JtJ);
    if (lu.isInvertible()) {
      const Eigen::Matrix3d cov = variance * lu.inverse();
      if (cov.allFinite() && cov.diagonal().minCoeff() >= 0) {
        out.std_s = std::sqrt(cov(0, 0));
        out.std_y = std::sqrt(cov(1, 1));
        out.std_theta = std::sqrt(cov(2, 2));
      }
    }
  }
  if (out.num_inliers < needed) {
    out.reason = std::to_string(out.num_inliers) + " floor inliers of " + std::to_string(idx.size()) +
                 " (need " + std::to_string(needed) + ")";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace vmnav
