#pragma once
/// @file
/// Descriptor matching between two sets of binary features (Hamming distance):
/// the one matcher of the project (tracking, teaching, and the visual memory's
/// localization and junctions with FeatureMatchOptions::memoryDefaults()).

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// The one-to-one constraint of a matching, applied after the ratio test and the
/// distance cap. In every mode each query row has at most one match, to its
/// nearest train row (the first of equally near ones).
enum class MatchMode {
  /// None: several query rows may match the same train row. Matches sorted by `queryIdx`.
  kNone,
  /// A match is kept only when its query row is also the nearest query row of its
  /// train row (the first of equally near ones). Matches sorted by `queryIdx`.
  kCrossCheck,
  /// At most one match per train row: of the query rows matched to it, the nearest
  /// one (the first of equally near ones). Matches in the order in which their
  /// train rows were first matched (query order).
  kUniqueTrain,
};

/// Options of matchFeatures() and matchDescriptors(). The defaults are the
/// tracking's; memoryDefaults() gives the visual memory's.
struct FeatureMatchOptions {
  /// Lowe's ratio test: best distance < ratio * second best (dimensionless, (0, 1]);
  /// not applied when the train set has a single row.
  double ratio = 0.8;
  /// Absolute cap on the Hamming distance of a match (bits, >= 0).
  int max_distance = 80;
  /// The one-to-one constraint (see MatchMode).
  MatchMode mode = MatchMode::kCrossCheck;
  /// Throws InputError naming every bad field and value.
  void validate() const;

  /// The visual memory's matching (localization, junctions): ratio 0.8, at most 64
  /// bits, one match per train row (MatchMode::kUniqueTrain).
  static FeatureMatchOptions memoryDefaults() {
    FeatureMatchOptions o;
    o.ratio = 0.8;
    o.max_distance = 64;
    o.mode = MatchMode::kUniqueTrain;
    return o;
  }
};

/// Matches every query feature to its nearest train feature (brute force, Hamming
/// distance on a packed 64-bit popcount kernel) and keeps the distinctive ones
/// (ratio test, distance cap, then `options.mode`). Each DMatch has `queryIdx` into
/// `query`, `trainIdx` into `train`, `distance` in bits. Empty inputs give no match.
/// Throws InputError for invalid options, a feature set whose keypoint and
/// descriptor counts differ or whose descriptors are not CV_8UC1, or descriptor
/// lengths that differ.
std::vector<cv::DMatch> matchFeatures(const KeyFeatures& query, const KeyFeatures& train,
                                      const FeatureMatchOptions& options = {});

/// The same on bare descriptor matrices (rows of CV_8U bytes, any width): no match
/// when either has no row; else throws InputError unless both are single-channel
/// CV_8U of the same width.
std::vector<cv::DMatch> matchDescriptors(const cv::Mat& query, const cv::Mat& train,
                                         const FeatureMatchOptions& options = {});

}  // namespace vmnav
