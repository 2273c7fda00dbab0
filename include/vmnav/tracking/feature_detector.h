#pragma once
/// @file
/// Detection of well-spread point features (ORB keypoints and descriptors) inside a
/// camera's field-of-view mask: used once per key image and on re-detection.

#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// Options of detectFeatures(). Defaults suit 640×480 images.
struct FeatureDetectorOptions {
  int max_features = 1000;      ///< upper bound on the returned features (count)
  int grid_cols = 8;            ///< buckets across the image for spatial spreading (count)
  int grid_rows = 6;            ///< buckets down the image (count)
  /// FAST threshold of the detector (gray levels). Low on purpose: the grid keeps
  /// only the strongest corners of each bucket, so low-contrast areas still get some.
  int fast_threshold = 12;
  int pyramid_levels = 4;       ///< ORB scale levels (count, >= 1)
  double scale_factor = 1.2;    ///< ORB pyramid ratio between levels (> 1)
  int patch_size = 31;          ///< ORB descriptor patch (px, odd, >= 7)
  /// Oversampling of the raw detector output before bucketing (dimensionless, >= 1).
  double oversampling = 4.0;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Detects ORB keypoints (FAST corners ranked by Harris score, oriented, over a
/// scale pyramid) in `gray` (CV_8UC1), keeps them well spread over the image by a
/// grid bucketing, and computes their 256-bit ORB descriptors (32 bytes per row).
/// `mask` (CV_8UC1, same size, 0 = not seen; may be empty = whole image) is eroded
/// by the descriptor patch radius so that no descriptor reads pixels outside the
/// field of view. Deterministic: the same image gives the same features.
/// Throws InputError for an empty or non-8-bit image or a mask of another size.
KeyFeatures detectFeatures(const cv::Mat& gray, const cv::Mat& mask = cv::Mat(),
                           const FeatureDetectorOptions& options = {});

}  // namespace vmnav
