#include "vmnav/geometry/visp_homography.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/vision/vpHomography.h>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"

namespace vmnav {
namespace {

/// Transfer error on the normalized plane of `cur ≈ H key`.
double transferError(const Eigen::Matrix3d& h, const Eigen::Vector2d& cur, const Eigen::Vector2d& key) {
  const Eigen::Vector3d y = h * key.homogeneous();
  if (!(std::abs(y.z()) > 1e-300)) return INFINITY;
  return (y.hnormalized() - cur).norm();
}

}  // namespace

void VispHomographyOptions::validate() const {
  internal::OptionErrors e("VispHomographyOptions");
  e.require(std::isfinite(threshold) && threshold > 0.0, "threshold", threshold, "finite and > 0");
  e.require(consensus >= 0, "consensus", consensus, ">= 0");
  e.throwIfAny();
}

VispHomographyResult estimateHomographyVisp(const std::vector<Eigen::Vector2d>& cur_m,
                                            const std::vector<Eigen::Vector2d>& key_m,
                                            const VispHomographyOptions& options) {
  options.validate();
  if (cur_m.size() != key_m.size())
    throw InputError("", "cur_m/key_m", "point vectors differ in size: " + std::to_string(cur_m.size()) + " vs " +
                                            std::to_string(key_m.size()));
  VispHomographyResult res;
  const std::size_t n = cur_m.size();
  res.inliers.assign(n, 0);
  std::vector<double> xa, ya, xb, yb;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    if (!cur_m[i].allFinite() || !key_m[i].allFinite()) continue;
    xa.push_back(cur_m[i].x());
    ya.push_back(cur_m[i].y());
    xb.push_back(key_m[i].x());
    yb.push_back(key_m[i].y());
    index.push_back(i);
  }
  if (index.size() < 4) {
    res.reason = "too few valid pairs: " + std::to_string(index.size()) + " < 4";
    return res;
  }
  vpHomography aHb;
  try {
    switch (options.method) {
      case VispHomographyMethod::kDlt:
        vpHomography::DLT(xb, yb, xa, ya, aHb, true);
        break;
      case VispHomographyMethod::kRansac: {
        std::vector<bool> inl;
        double residual = 0.0;
        const unsigned consensus = options.consensus > 0
                                       ? static_cast<unsigned>(options.consensus)
                                       : static_cast<unsigned>(std::ceil(0.6 * static_cast<double>(index.size())));
        if (!vpHomography::ransac(xb, yb, xa, ya, aHb, inl, residual, consensus, options.threshold, true)) {
          res.reason = "ViSP RANSAC found no consensus";
          return res;
        }
        break;
      }
      case VispHomographyMethod::kRobust: {
        std::vector<bool> inl;
        double residual = 0.0;
        vpHomography::robust(xb, yb, xa, ya, aHb, inl, residual, 0.4, 4, true);
        break;
      }
    }
  } catch (const vpException& e) {
    res.reason = std::string("ViSP: ") + e.getMessage();
    return res;
  }
  Eigen::Matrix3d h = toEigen(aHb);
  const double det = h.determinant();
  if (!h.allFinite() || !(std::abs(det) > 1e-300)) {
    res.reason = "singular homography";
    return res;
  }
  h /= std::cbrt(det);
  res.cHk = h;
  // Inliers recomputed from the final estimate (ViSP reports those of its last sample).
  double sum2 = 0.0;
  for (std::size_t i : index) {
    const double e = transferError(h, cur_m[i], key_m[i]);
    if (options.method == VispHomographyMethod::kDlt || e <= options.threshold) {
      res.inliers[i] = 1;
      ++res.num_inliers;
      if (std::isfinite(e)) sum2 += e * e;
    }
  }
  res.residual = res.num_inliers ? std::sqrt(sum2 / res.num_inliers) : 0.0;
  res.ok = res.num_inliers >= 4;
  if (!res.ok) res.reason = "too few inliers";
  return res;
}

VispHomographyResult estimateHomographyVispFromRays(const std::vector<Eigen::Vector3d>& cur_rays,
                                                    const std::vector<Eigen::Vector3d>& key_rays,
                                                    const VispHomographyOptions& options) {
  if (cur_rays.size() != key_rays.size())
    throw InputError("", "cur_rays/key_rays", "ray vectors differ in size: " + std::to_string(cur_rays.size()) +
                                                  " vs " + std::to_string(key_rays.size()));
  const double nan = std::nan("");
  std::vector<Eigen::Vector2d> cur(cur_rays.size()), key(key_rays.size());
  for (std::size_t i = 0; i < cur_rays.size(); ++i) {
    const bool usable = cur_rays[i].allFinite() && key_rays[i].allFinite() && cur_rays[i].z() > 0.0 &&
                        key_rays[i].z() > 0.0;
    cur[i] = usable ? Eigen::Vector2d(cur_rays[i].hnormalized()) : Eigen::Vector2d(nan, nan);
    key[i] = usable ? Eigen::Vector2d(key_rays[i].hnormalized()) : Eigen::Vector2d(nan, nan);
  }
  return estimateHomographyVisp(cur, key, options);
}

}  // namespace vmnav
