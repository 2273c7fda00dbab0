#pragma once
// Bilinear sampling of 8-bit images along lines (pattern profiles).

#include <cmath>

#include <opencv2/core.hpp>

namespace vmnav::internal {

/// Bilinear gray level of `im` (CV_8UC1) at (x, y); the caller guarantees
/// 0 <= x < cols - 1 and 0 <= y < rows - 1.
inline float bilinear(const cv::Mat& im, float x, float y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float ax = x - x0, ay = y - y0;
  const uchar* r0 = im.ptr<uchar>(y0) + x0;
  const uchar* r1 = r0 + im.step[0];
  const float top = r0[0] + ax * (r0[1] - r0[0]);
  const float bot = r1[0] + ax * (r1[1] - r1[0]);
  return top + ay * (bot - top);
}

/// True when the segment of `n` samples from (x, y) with step (dx, dy) stays in
/// the area where bilinear() is defined.
inline bool segmentInside(const cv::Mat& im, float x, float y, float dx, float dy, int n) {
  const float xe = x + dx * (n - 1), ye = y + dy * (n - 1);
  const float lim_x = static_cast<float>(im.cols - 1) - 1e-3f;
  const float lim_y = static_cast<float>(im.rows - 1) - 1e-3f;
  return x >= 0.f && y >= 0.f && xe >= 0.f && ye >= 0.f && x < lim_x && xe < lim_x &&
         y < lim_y && ye < lim_y;
}

/// Samples `n` gray levels centred on (x, y) along (gx, gy) (unit) with step `step`
/// into `out`. Returns false (and leaves `out` unspecified) when a sample falls
/// outside the image.
inline bool sampleProfile(const cv::Mat& im, float x, float y, float gx, float gy, float step,
                          int n, float* out) {
  const float half = 0.5f * static_cast<float>(n - 1);
  const float dx = gx * step, dy = gy * step;
  const float x0 = x - half * dx, y0 = y - half * dy;
  if (!segmentInside(im, x0, y0, dx, dy, n)) return false;
  for (int l = 0; l < n; ++l) out[l] = bilinear(im, x0 + l * dx, y0 + l * dy);
  return true;
}

/// Centred normalized correlation between a zero-mean unit-norm `model` profile
/// and an observed one (any offset and gain). 0 for a flat observation.
inline float centredCorrelation(const float* model, const float* obs, int n) {
  float sv = 0.f, svv = 0.f, svm = 0.f;
  for (int l = 0; l < n; ++l) {
    sv += obs[l];
    svv += obs[l] * obs[l];
    svm += obs[l] * model[l];
  }
  const float var = svv - sv * sv / static_cast<float>(n);
  if (var <= 1e-6f) return 0.f;
  return svm / std::sqrt(var);
}

}  // namespace vmnav::internal
