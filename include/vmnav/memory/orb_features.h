#pragma once
/// @file
/// ORB point features as the memory uses them: detection inside the camera's
/// field of view (for queries and for building key images) and binary
/// descriptor matching with a ratio test (for localization and junctions).

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// Options of detectOrbFeatures() (cv::ORB parameters).
struct OrbOptions {
  int max_features = 600;      ///< at most this many keypoints (>= 8)
  double scale_factor = 1.2;   ///< pyramid decimation ratio (> 1, <= 2)
  int levels = 4;              ///< pyramid levels (>= 1)
  int edge_threshold = 19;     ///< border without features (px, >= 0)
  int patch_size = 31;         ///< descriptor patch (px, >= 2)
  int fast_threshold = 12;     ///< FAST threshold (gray levels, 1..254)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Detects ORB keypoints and 32-byte descriptors in an 8-bit gray image, only
/// where `mask` is non-zero (empty mask: everywhere). Deterministic.
/// Throws InputError on an empty or non-CV_8UC1 image, or a mask of another size.
KeyFeatures detectOrbFeatures(const cv::Mat& image, const cv::Mat& mask, const OrbOptions& options = {});

/// The detection mask for a field-of-view mask: eroded by the descriptor patch
/// radius so that no descriptor reads pixels outside the field of view (the
/// mask unchanged when it covers the whole image). Compute it once per camera.
cv::Mat orbDetectionMask(const cv::Mat& fov_mask, const OrbOptions& options = {});

/// Detects inside `orbDetectionMask(camera.fieldOfViewMask())` (computes the
/// mask each call: cache it and use the overload above for repeated calls).
KeyFeatures detectOrbFeatures(const cv::Mat& image, const CentralCamera& camera, const OrbOptions& options = {});

/// Options of matchBinaryFeatures().
struct BinaryMatchOptions {
  double ratio = 0.8;       ///< Lowe ratio: best distance < ratio * second best (0, 1]
  int max_distance = 64;    ///< reject matches with a larger Hamming distance (bits, >= 0)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Matches binary descriptors `query` to `train` (CV_8U rows): nearest neighbour
/// in Hamming distance, ratio test, distance cap, and at most one query per train
/// descriptor (the closest). `DMatch::queryIdx` indexes `query`, `trainIdx` `train`.
/// Empty inputs give no match.
std::vector<cv::DMatch> matchBinaryFeatures(const cv::Mat& query, const cv::Mat& train,
                                            const BinaryMatchOptions& options = {});

}  // namespace vmnav
