#include "vmnav/memory/global_descriptor.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Zero mean, unit norm (in place). A constant grid becomes all zeros.
void normalizeInPlace(cv::Mat& m) {
  const cv::Scalar mean = cv::mean(m);
  m -= mean[0];
  const double n = cv::norm(m, cv::NORM_L2);
  if (n > 1e-9) {
    m /= n;
  } else {
    m.setTo(0.0f);
  }
}

void blurGrid(cv::Mat& grid, double sigma, bool circular_columns) {
  if (sigma <= 0.0) return;
  if (!circular_columns) {
    cv::GaussianBlur(grid, grid, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
    return;
  }
  // Wrap the columns so the blur is circular in azimuth.
  const int pad = std::min(grid.cols, static_cast<int>(std::ceil(3.0 * sigma)) + 1);
  cv::Mat padded;
  cv::copyMakeBorder(grid, padded, 0, 0, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, padded, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  padded(cv::Rect(pad, 0, grid.cols, grid.rows)).copyTo(grid);
}

// Elevation band used for the panorama (rad).
void elevationBand(const CentralCamera& camera, const GlobalDescriptorOptions& o, double& lo, double& hi) {
  if (o.min_elevation < o.max_elevation) {
    lo = o.min_elevation;
    hi = o.max_elevation;
    return;
  }
  const auto& p = camera.parameters();
  if (p.has_elevation_limits) {
    lo = p.min_elevation + o.elevation_margin;
    hi = p.max_elevation - o.elevation_margin;
    if (lo >= hi) {  // very thin band: use its middle
      lo = hi = 0.5 * (p.min_elevation + p.max_elevation);
    }
  } else {
    lo = -0.6;
    hi = 0.6;
  }
}

cv::Mat panorama(const cv::Mat& image, const CentralCamera& camera, const GlobalDescriptorOptions& o) {
  double lo = 0, hi = 0;
  elevationBand(camera, o, lo, hi);
  const int S = o.samples_per_cell;
  const int R = o.panorama_rows, C = o.panorama_cols;
  cv::Mat mapx(R * S, C * S, CV_32F), mapy(R * S, C * S, CV_32F);
  double spacing_sum = 0.0;
  int spacing_n = 0;
  for (int i = 0; i < R * S; ++i) {
    const double el = hi - (i + 0.5) * (hi - lo) / (R * S);
    float* mx = mapx.ptr<float>(i);
    float* my = mapy.ptr<float>(i);
    for (int j = 0; j < C * S; ++j) {
      const double az = (j + 0.5) * 2.0 * kPi / (C * S);
      const Eigen::Vector3d ray(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
      const auto px = camera.projectUnbounded(ray);
      if (px) {
        mx[j] = static_cast<float>((*px)[0]);
        my[j] = static_cast<float>((*px)[1]);
      } else {
        mx[j] = my[j] = -1e6f;  // outside: border value
      }
      if (j > 0 && px && mx[j - 1] > -1e5f) {
        spacing_sum += std::hypot(mx[j] - mx[j - 1], my[j] - my[j - 1]);
        ++spacing_n;
      }
    }
  }
  // Anti-alias: blur the source to about half the mean sample spacing.
  const double spacing = spacing_n > 0 ? spacing_sum / spacing_n : 1.0;
  const double sigma = std::clamp(0.5 * spacing, 0.0, 4.0);
  cv::Mat src;  // never blur in place: `image` belongs to the caller
  if (sigma > 0.6) {
    cv::GaussianBlur(image, src, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  } else {
    src = image;
  }
  cv::Mat sampled;
  cv::remap(src, sampled, mapx, mapy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat sampled_f;
  sampled.convertTo(sampled_f, CV_32F);
  cv::Mat grid;
  cv::resize(sampled_f, grid, cv::Size(C, R), 0, 0, cv::INTER_AREA);
  return grid;
}

}  // namespace

void GlobalDescriptorOptions::validate() const {
  internal::OptionErrors e("GlobalDescriptorOptions");
  e.require(image_width >= 4, "image_width", image_width, ">= 4");
  e.require(image_height >= 4, "image_height", image_height, ">= 4");
  e.require(panorama_cols >= 8, "panorama_cols", panorama_cols, ">= 8");
  e.require(panorama_rows >= 2, "panorama_rows", panorama_rows, ">= 2");
  e.require(std::isfinite(min_elevation) && std::abs(min_elevation) <= kPi / 2, "min_elevation", min_elevation,
            "finite, within [-pi/2, pi/2]");
  e.require(std::isfinite(max_elevation) && std::abs(max_elevation) <= kPi / 2, "max_elevation", max_elevation,
            "finite, within [-pi/2, pi/2]");
  e.require(std::isfinite(elevation_margin) && elevation_margin >= 0, "elevation_margin", elevation_margin,
            "finite and >= 0");
  e.require(samples_per_cell >= 1 && samples_per_cell <= 16, "samples_per_cell", samples_per_cell, "in [1, 16]");
  e.require(std::isfinite(blur_sigma) && blur_sigma >= 0 && blur_sigma <= 10, "blur_sigma", blur_sigma,
            "finite, in [0, 10]");
  e.throwIfAny();
}

bool globalDescriptorIsPanoramic(const CentralCamera& camera) { return !camera.isPerspective(); }

cv::Size globalDescriptorGrid(const CentralCamera& camera, const GlobalDescriptorOptions& o) {
  return globalDescriptorIsPanoramic(camera) ? cv::Size(o.panorama_cols, o.panorama_rows)
                                             : cv::Size(o.image_width, o.image_height);
}

cv::Mat computeGlobalDescriptor(const cv::Mat& image, const CentralCamera& camera, const GlobalDescriptorOptions& o) {
  o.validate();
  if (camera.width() <= 0 || camera.height() <= 0)
    throw InputError("", "camera", "the camera is not initialized (size 0)");
  if (image.empty()) throw InputError("", "image", "is empty");
  if (image.type() != CV_8UC1)
    throw InputError("", "image", "must be 8-bit gray (CV_8UC1), got type " + std::to_string(image.type()));
  if (image.cols != camera.width() || image.rows != camera.height())
    throw InputError("", "image",
                     "size " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                         " differs from the camera's " + std::to_string(camera.width()) + "x" +
                         std::to_string(camera.height()));
  cv::Mat grid;
  const bool pano = globalDescriptorIsPanoramic(camera);
  if (pano) {
    grid = panorama(image, camera, o);
  } else {
    cv::Mat f;
    image.convertTo(f, CV_32F);
    cv::resize(f, grid, cv::Size(o.image_width, o.image_height), 0, 0, cv::INTER_AREA);
  }
  blurGrid(grid, o.blur_sigma, pano);
  normalizeInPlace(grid);
  return grid.reshape(1, 1).clone();
}

DescriptorSimilarity compareGlobalDescriptors(const cv::Mat& query, const cv::Mat& key, cv::Size grid, bool panoramic,
                                              int max_shift_cells) {
  const int W = grid.width, H = grid.height;
  DescriptorSimilarity best;
  if (query.type() != CV_32FC1 || key.type() != CV_32FC1 || static_cast<int>(query.total()) != W * H ||
      static_cast<int>(key.total()) != W * H || !query.isContinuous() || !key.isContinuous()) {
    throw InputError("", "global_descriptor",
                     "descriptors must be continuous CV_32F of " + std::to_string(W * H) + " values");
  }
  const float* q = query.ptr<float>();
  const float* k = key.ptr<float>();
  if (panoramic) {
    std::vector<double> score(W, 0.0);
    for (int s = 0; s < W; ++s) {
      double acc = 0.0;
      for (int r = 0; r < H; ++r) {
        const float* qr = q + r * W;
        const float* kr = k + r * W;
        float a = 0.0f;
        for (int c = 0; c < W - s; ++c) a += qr[c] * kr[c + s];
        for (int c = W - s; c < W; ++c) a += qr[c] * kr[c + s - W];
        acc += a;
      }
      score[s] = acc;
    }
    const int sb = static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
    // Parabolic sub-cell refinement of the shift.
    const double l = score[(sb + W - 1) % W], c = score[sb], r = score[(sb + 1) % W];
    const double den = l - 2 * c + r;
    const double frac = std::abs(den) > 1e-12 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
    double shift = (sb + frac) * 2.0 * kPi / W;
    if (shift > kPi) shift -= 2.0 * kPi;
    best.score = std::clamp(c, -1.0, 1.0);
    best.shift = shift;
    return best;
  }
  const int S = std::clamp(max_shift_cells, 0, W - 2);
  best.score = -2.0;
  for (int dx = -S; dx <= S; ++dx) {
    const int c0 = std::max(0, -dx), c1 = std::min(W, W - dx);
    double sq = 0, sk = 0, sqq = 0, skk = 0, sqk = 0;
    for (int r = 0; r < H; ++r) {
      const float* qr = q + r * W;
      const float* kr = k + r * W + dx;
      for (int c = c0; c < c1; ++c) {
        const double a = qr[c], b = kr[c];
        sq += a;
        sk += b;
        sqq += a * a;
        skk += b * b;
        sqk += a * b;
      }
    }
    const double n = static_cast<double>(H) * (c1 - c0);
    const double vq = sqq - sq * sq / n, vk = skk - sk * sk / n;
    const double ncc = (vq > 1e-12 && vk > 1e-12) ? (sqk - sq * sk / n) / std::sqrt(vq * vk) : 0.0;
    if (ncc > best.score) {
      best.score = ncc;
      best.shift = dx;
    }
  }
  best.score = std::clamp(best.score, -1.0, 1.0);
  return best;
}

}  // namespace vmnav
