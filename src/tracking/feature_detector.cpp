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
  e.require(max_features >= 8, "max_features", max_features, "must be >= 8");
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
  if (edge_threshold)
    e.require(*edge_threshold >= 0, "edge_threshold", *edge_threshold, "must be >= 0");
  e.require(min_fast_threshold >= 1 && min_fast_threshold <= fast_threshold, "min_fast_threshold",
            min_fast_threshold, "must be in [1, fast_threshold]");
  e.require(min_cell_share >= 0.0 && min_cell_share <= 1.0, "min_cell_share", min_cell_share,
            "must be in [0, 1]");
  e.require(oversampling >= 1.0 && std::isfinite(oversampling), "oversampling", oversampling,
            "must be >= 1");
  e.throwIfAny();
}

namespace {

// Erosion by the descriptor patch radius, into a new buffer.
cv::Mat erodeByPatchRadius(const cv::Mat& mask, int patch_size) {
  const int r = patch_size / 2 + 1;
  cv::Mat eroded;
  cv::erode(mask, eroded, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  return eroded;
}

// Grid bucketing, round robin: the i-th strongest corner of every cell comes
// before the (i+1)-th of any cell, so texture-poor cells keep their share.
std::vector<cv::KeyPoint> bucket(const std::vector<cv::KeyPoint>& kps, cv::Size image,
                                 const FeatureDetectorOptions& options) {
  const double cw = static_cast<double>(image.width) / options.grid_cols;
  const double ch = static_cast<double>(image.height) / options.grid_rows;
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
  return kept;
}

// Grid cell of a keypoint.
int cellOf(const cv::KeyPoint& k, cv::Size image, const FeatureDetectorOptions& options) {
  const int cx = std::min(options.grid_cols - 1, static_cast<int>(k.pt.x * options.grid_cols / image.width));
  const int cy = std::min(options.grid_rows - 1, static_cast<int>(k.pt.y * options.grid_rows / image.height));
  return cy * options.grid_cols + std::max(0, cx);
}

// The contrast fallback (FeatureDetectorOptions::min_fast_threshold): in the
// cells where the first pass (`strong`, at fast_threshold, `requested` corners at
// most) found fewer than min_cell_share of their even share, the corners of a
// second pass at min_fast_threshold, strongest first and spread round robin over
// those cells, at most `room` of them, never one the first pass already has.
// Weak corners only fill the room strong ones leave: they never displace one.
std::vector<cv::KeyPoint> weakCorners(const cv::Mat& gray, const cv::Mat& mask, const std::vector<cv::KeyPoint>& strong,
                                      int requested, int room, int edge, const FeatureDetectorOptions& options) {
  if (room <= 0 || options.min_fast_threshold >= options.fast_threshold || options.min_cell_share <= 0.0) return {};
  const int cells = options.grid_cols * options.grid_rows;
  const double share = static_cast<double>(requested) / cells;
  std::vector<std::vector<const cv::KeyPoint*>> in_cell(static_cast<std::size_t>(cells));
  for (const auto& k : strong) in_cell[static_cast<std::size_t>(cellOf(k, gray.size(), options))].push_back(&k);
  cv::Mat poor_mask(gray.size(), CV_8U, cv::Scalar(0));
  int poor_cells = 0;
  for (int c = 0; c < cells; ++c) {
    if (in_cell[static_cast<std::size_t>(c)].size() >= options.min_cell_share * share) continue;
    const int cx = c % options.grid_cols, cy = c / options.grid_cols;
    const int x0 = cx * gray.cols / options.grid_cols, x1 = (cx + 1) * gray.cols / options.grid_cols;
    const int y0 = cy * gray.rows / options.grid_rows, y1 = (cy + 1) * gray.rows / options.grid_rows;
    poor_mask(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(255);
    ++poor_cells;
  }
  if (poor_cells == 0) return {};
  if (!mask.empty()) cv::bitwise_and(poor_mask, mask, poor_mask);
  std::vector<cv::KeyPoint> found;
  cv::ORB::create(static_cast<int>(std::ceil(share * poor_cells)), static_cast<float>(options.scale_factor),
                  options.pyramid_levels, edge, 0, 2, cv::ORB::HARRIS_SCORE, options.patch_size,
                  options.min_fast_threshold)
      ->detect(gray, found, poor_mask);
  std::vector<cv::KeyPoint> weak;
  for (const auto& k : found) {
    bool known = false;
    for (const cv::KeyPoint* q : in_cell[static_cast<std::size_t>(cellOf(k, gray.size(), options))])
      known = known || (q->octave == k.octave && cv::norm(q->pt - k.pt) < 1.5);
    if (!known) weak.push_back(k);
  }
  FeatureDetectorOptions spread = options;
  spread.max_features = room;
  return bucket(weak, gray.size(), spread);
}

// Appends `weak` and their descriptors to `out` (descriptors computed by `orb`;
// keypoints it cannot describe are dropped).
void appendWeak(const cv::Mat& gray, cv::ORB& orb, std::vector<cv::KeyPoint> weak, KeyFeatures* out) {
  if (weak.empty()) return;
  cv::Mat descriptors;
  orb.compute(gray, weak, descriptors);
  if (weak.empty() || descriptors.empty()) return;
  out->keypoints.insert(out->keypoints.end(), weak.begin(), weak.end());
  if (out->descriptors.empty()) out->descriptors = descriptors;
  else cv::vconcat(out->descriptors, descriptors, out->descriptors);
}

}  // namespace

cv::Mat featureDetectionMask(const cv::Mat& fov_mask, const FeatureDetectorOptions& options) {
  if (fov_mask.empty() || static_cast<std::size_t>(cv::countNonZero(fov_mask)) == fov_mask.total())
    return fov_mask;
  return erodeByPatchRadius(fov_mask, options.patch_size);  // the caller's mask is left as it is
}

KeyFeatures detectFeatures(const cv::Mat& gray, const cv::Mat& mask,
                           const FeatureDetectorOptions& options) {
  options.validate();
  if (gray.empty() || gray.type() != CV_8UC1)
    throw InputError("", "image", "detectFeatures needs a non-empty 8-bit gray (CV_8UC1) image");
  if (!mask.empty() && (mask.size() != gray.size() || mask.type() != CV_8UC1))
    throw InputError("", "mask", "detectFeatures: mask must be CV_8UC1 of the image's size");

  const cv::Mat detection_mask =
      options.erode_mask && !mask.empty() ? erodeByPatchRadius(mask, options.patch_size) : mask;
  const int edge = options.edge_threshold.value_or(options.patch_size);
  const auto orb = [&](int n) {
    return cv::ORB::create(n, static_cast<float>(options.scale_factor), options.pyramid_levels, edge, 0, 2,
                           cv::ORB::HARRIS_SCORE, options.patch_size, options.fast_threshold);
  };

  KeyFeatures out;
  if (!options.bucketing) {
    const cv::Ptr<cv::ORB> detector = orb(options.max_features);
    detector->detectAndCompute(gray, detection_mask, out.keypoints, out.descriptors);
    const int room = options.max_features - static_cast<int>(out.keypoints.size());
    appendWeak(gray, *detector,
               weakCorners(gray, detection_mask, out.keypoints, options.max_features, room, edge, options), &out);
    if (out.descriptors.empty()) out.descriptors = cv::Mat(0, 32, CV_8U);
    return out;
  }

  const int requested = static_cast<int>(std::ceil(options.max_features * options.oversampling));
  const cv::Ptr<cv::ORB> detector = orb(requested);
  std::vector<cv::KeyPoint> kps;
  detector->detect(gray, kps, detection_mask);
  std::vector<cv::KeyPoint> kept = bucket(kps, gray.size(), options);
  std::vector<cv::KeyPoint> weak =
      weakCorners(gray, detection_mask, kps, requested, options.max_features - static_cast<int>(kept.size()), edge,
                  options);
  if (!kept.empty()) detector->compute(gray, kept, out.descriptors);
  out.keypoints = std::move(kept);
  appendWeak(gray, *detector, std::move(weak), &out);
  if (out.descriptors.empty()) out.descriptors = cv::Mat(0, 32, CV_8U);
  return out;
}

}  // namespace vmnav
