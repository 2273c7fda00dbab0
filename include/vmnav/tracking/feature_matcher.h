#pragma once
/// @file
/// Descriptor matching between two sets of binary features (Hamming distance).

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// Options of matchFeatures().
struct FeatureMatchOptions {
  /// Lowe's ratio test: best distance < ratio * second best (dimensionless, (0, 1]).
  double ratio = 0.8;
  /// Absolute cap on the Hamming distance of a match (bits, 0..256).
  int max_distance = 80;
  /// Keep a match only when it is also the best match the other way round.
  bool cross_check = true;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Matches every query feature to its nearest train feature (brute force, Hamming)
/// and keeps the distinctive ones (ratio test, distance cap, optional cross check).
/// Each DMatch has `queryIdx` into `query`, `trainIdx` into `train`, `distance` in
/// bits; the list is sorted by `queryIdx`. Empty inputs give no match.
/// Throws InputError when a feature set is inconsistent or not 8-bit descriptors.
std::vector<cv::DMatch> matchFeatures(const KeyFeatures& query, const KeyFeatures& train,
                                      const FeatureMatchOptions& options = {});

}  // namespace vmnav
