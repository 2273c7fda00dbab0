#pragma once
/// @file
/// Features detected once in a key image and stored with the memory.

#include <vector>

#include <opencv2/core.hpp>

namespace vmnav {

/// Point features of a key image: keypoints (px) and binary descriptors (one row
/// each, CV_8U), detected inside the camera's field-of-view mask.
struct KeyFeatures {
  std::vector<cv::KeyPoint> keypoints;  ///< detected keypoints (px)
  cv::Mat descriptors;  ///< rows = keypoints.size(), CV_8U (ORB: 32 columns)
  /// True when keypoints and descriptors agree in count.
  bool consistent() const { return static_cast<int>(keypoints.size()) == descriptors.rows; }
};

}  // namespace vmnav
