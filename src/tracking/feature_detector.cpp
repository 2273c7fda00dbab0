#include "vmnav/tracking/feature_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"

namespace vmnav {

void FeatureDetectorOptions::validate() const {
  internal::OptionErrors e("FeatureDetectorOptions");
  e.require(max_features > 0, "max_features", max_features, "must be > 0");
  e.require(grid_cols >= 1, "grid_cols", grid_cols, "must be >= 1");
  e.require(grid_rows >= 1, "grid_rows", grid_rows, "must be >= 1");
  e.require(fast_threshold >= 1 && fast_threshold <= 254, "fast_threshold", fast_threshold,
            "must be in [1, 254]");
  e.require(pyramid_levels >= 1 && pyramid_levels <= 12, "pyramid_levels", pyramid_levels,
            "must be in [1, 12]");
  e.require(scale_factor > 1.0 && scale_factor <= 2.0, "scale_factor", scale_factor,
            "must be in (1, 2]");
  e.require(patch_size >= 7 && patch_size % 2 == 1, "patch_size", patch_size,
            "must be odd and >= 7");
  e.require(oversampling >= 1.0 && std::isfinite(oversampling), "oversampling", oversampling,
            "must be >= 1");
  e.throwIfAny();
}

KeyFeatures detectFeatures(const cv::Mat& gray, const cv::Mat& mask,
                           const FeatureDetectorOptions& options) {
  options.validate();
  if (gray.empty() || gray.type() != CV_8UC1)
    throw InputError("", "image", "detectFeatures needs a non-empty 8-bit gray image");
  if (!mask.empty() && (mask.size() != gray.size() || mask.type() != CV_8UC1))
    throw InputError("", "mask", "detectFeatures: mask must be 8-bit and of the image's size");

  // Erode the field-of-view mask so that descriptor patches stay inside it.
  cv::Mat eroded;
  const int radius = options.patch_size / 2 + 1;
  if (!mask.empty()) {
    cv::erode(mask, eroded, cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                                      cv::Size(2 * radius + 1, 2 * radius + 1)));
  }

  const int raw = static_cast<int>(std::ceil(options.max_features * options.oversampling));
  cv::Ptr<cv::ORB> orb =
      cv::ORB::create(raw, static_cast<float>(options.scale_factor), options.pyramid_levels,
                      options.patch_size, 0, 2, cv::ORB::HARRIS_SCORE, options.patch_size,
                      options.fast_threshold);
  std::vector<cv::KeyPoint> kps;
  orb->detect(gray, kps, eroded);

  // Grid bucketing, round robin: the i-th strongest corner of every cell comes
  // before the (i+1)-th of any cell, so texture-poor cells keep their share.
  const double cw = static_cast<double>(gray.cols) / options.grid_cols;
  const double ch = static_cast<double>(gray.rows) / options.grid_rows;
  std::vector<int> order(kps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return kps[a].response > kps[b].response;
  });
  std::vector<int> cell_count(options.grid_cols * options.grid_rows, 0);
  std::vector<int> rank(kps.size(), 0);
  for (int idx : order) {
    const int cx = std::min(options.grid_cols - 1, static_cast<int>(kps[idx].pt.x / cw));
    const int cy = std::min(options.grid_rows - 1, static_cast<int>(kps[idx].pt.y / ch));
    rank[idx] = cell_count[cy * options.grid_cols + cx]++;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank[a] < rank[b]; });
  if (static_cast<int>(order.size()) > options.max_features) order.resize(options.max_features);
  std::vector<cv::KeyPoint> kept;
  kept.reserve(order.size());
  for (int idx : order) kept.push_back(kps[idx]);

  KeyFeatures out;
  if (kept.empty()) {
    out.descriptors = cv::Mat(0, 32, CV_8U);
    return out;
  }
  orb->compute(gray, kept, out.descriptors);
  out.keypoints = std::move(kept);
  if (out.descriptors.empty()) out.descriptors = cv::Mat(0, 32, CV_8U);
  return out;
}

}  // namespace vmnav
