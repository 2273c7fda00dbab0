#include "vmnav/camera/virtual_view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"

namespace vmnav {

namespace {

}  // namespace

VirtualView::VirtualView(const CentralCamera& source, const CentralCamera& target, const Eigen::Matrix3d& tRs)
    : source_(source), target_(target), tRs_(tRs) {
  if (source.width() <= 0 || source.height() <= 0)
    throw InputError("", "source camera", "is empty: no virtual view from it");
  if (target.width() <= 0 || target.height() <= 0)
    throw InputError("", "target camera", "is empty: no virtual view into it");
  if (!tRs.allFinite() || (tRs * tRs.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      tRs.determinant() < 0.0)
    throw InputError("", "tRs", "is not a rotation matrix");
  const int W = target.width(), H = target.height();
  map_x_ = cv::Mat(H, W, CV_32F, cv::Scalar(-1.0f));
  map_y_ = cv::Mat(H, W, CV_32F, cv::Scalar(-1.0f));
  valid_ = cv::Mat::zeros(H, W, CV_8UC1);
  const Eigen::Matrix3d sRt = tRs.transpose();
  int seen = 0, valid = 0;
  std::vector<double> scales;
  scales.reserve(static_cast<std::size_t>(W) * H / 16 + 1);
  for (int v = 0; v < H; ++v) {
    float* mx = map_x_.ptr<float>(v);
    float* my = map_y_.ptr<float>(v);
    unsigned char* ok = valid_.ptr<unsigned char>(v);
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector2d pt(u, v);
      if (!target.isVisible(pt)) continue;
      const auto ray_t = target.lift(pt);
      if (!ray_t) continue;
      ++seen;
      const auto ps = source.project(sRt * *ray_t);
      if (!ps) continue;
      mx[u] = static_cast<float>(ps->x());
      my[u] = static_cast<float>(ps->y());
      ok[u] = 255;
      ++valid;
      // The footprint ratio on a sparse grid: the source distance between the
      // images of two neighbouring target pixels.
      if (u % 4 == 0 && v % 4 == 0 && u + 1 < W && v + 1 < H) {
        const auto rx = target.lift(Eigen::Vector2d(u + 1, v)), ry = target.lift(Eigen::Vector2d(u, v + 1));
        if (rx && ry) {
          const auto sx = source.projectUnbounded(sRt * *rx), sy = source.projectUnbounded(sRt * *ry);
          if (sx && sy) scales.push_back(std::sqrt((*sx - *ps).norm() * (*sy - *ps).norm()));
        }
      }
    }
  }
  invalid_ = valid_ == 0;
  overlap_ = seen > 0 ? static_cast<double>(valid) / seen : 0.0;
  if (!scales.empty()) {
    std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
    scale_ = scales[scales.size() / 2];
  }
}

VirtualView VirtualView::betweenRigs(const CameraRig& source, const CameraRig& target) {
  // tRs = tRr rRs = (rRt)^T rRs.
  const Eigen::Matrix3d rRs = rotationOf(source.rMc), rRt = rotationOf(target.rMc);
  VirtualView view(source.camera, target.camera, rRt.transpose() * rRs);
  view.centre_offset_ = (translationOf(source.rMc) - translationOf(target.rMc)).norm();
  return view;
}

cv::Mat VirtualView::warp(const cv::Mat& image) const {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3) || image.cols != source_.width() ||
      image.rows != source_.height())
    throw InputError("", "image",
                     "expected an 8-bit image of the source camera's " + std::to_string(source_.width()) + "x" +
                         std::to_string(source_.height()) + " px, got " + std::to_string(image.cols) + "x" +
                         std::to_string(image.rows) + " of type " + std::to_string(image.type()));
  cv::Mat src = image;
  if (scale_ > 1.5) {
    // Low-pass to the target's sampling: a Gaussian of sigma 0.5 sqrt(s^2 - 1)
    // source pixels takes a source pixel's footprint to the target's.
    cv::GaussianBlur(image, src, cv::Size(0, 0), 0.5 * std::sqrt(scale_ * scale_ - 1.0));
  }
  cv::Mat out;
  cv::remap(src, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  out.setTo(cv::Scalar::all(0), invalid_);
  return out;
}

std::optional<Eigen::Vector2d> VirtualView::toSource(const Eigen::Vector2d& px_t) const {
  if (!target_.isVisible(px_t)) return std::nullopt;
  const auto ray = target_.lift(px_t);
  if (!ray) return std::nullopt;
  return source_.project(tRs_.transpose() * *ray);
}

std::optional<Eigen::Vector2d> VirtualView::toTarget(const Eigen::Vector2d& px_s) const {
  if (!source_.isVisible(px_s)) return std::nullopt;
  const auto ray = source_.lift(px_s);
  if (!ray) return std::nullopt;
  return target_.project(tRs_ * *ray);
}

}  // namespace vmnav
