#pragma once
/// @file
/// Correspondences between the current image and a key image, and the common
/// interface of their sources (feature tracker, condensation pattern tracker).

#include <Eigen/Core>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// Pixel pairs and their lifted unit rays; index i of every vector is one pair.
struct Correspondences {
  std::vector<cv::Point2f> key_px;         ///< in the key image (px)
  std::vector<cv::Point2f> cur_px;         ///< in the current image (px)
  std::vector<Eigen::Vector3d> key_rays;   ///< unit rays of key_px (key camera frame)
  std::vector<Eigen::Vector3d> cur_rays;   ///< unit rays of cur_px (current camera frame)
  /// Number of pairs.
  std::size_t size() const { return cur_px.size(); }
};

/// What the correspondence source needs of a key image.
struct TrackingTarget {
  int key_id = -1;        ///< key image id in the memory
  cv::Mat image;          ///< 8-bit gray key image
  KeyFeatures features;   ///< features detected in it (may be empty for the pattern tracker)
};

/// Result of CorrespondenceSource::update().
struct CorrespondenceResult {
  Correspondences pairs;  ///< after outlier rejection when `verified`
  bool verified = false;  ///< outliers removed through the ray homography
  bool lost = false;      ///< the source cannot see the target any more
  bool reinitialized = false; ///< a full re-detection / re-match happened this frame
  std::string reason;     ///< why lost
  /// Current positions (px) of everything the source still tracks from the
  /// target, verified or not (e.g. points off the homography's plane, pattern
  /// points): what key image selection watches leave the image.
  std::vector<cv::Point2f> tracked_px;
};

/// A source of correspondences with a target key image. Call setTarget() when the
/// target changes, then update() with each new current image.
class CorrespondenceSource {
 public:
  virtual ~CorrespondenceSource() = default;
  /// Sets a new target key image. The next update() matches it from scratch.
  virtual void setTarget(const TrackingTarget& target) = 0;
  /// Processes the current image (8-bit gray) and returns the correspondences.
  virtual CorrespondenceResult update(const cv::Mat& image) = 0;
  /// Guided matching hint for the next update(): `cHk` (rays, current ← key)
  /// predicts where the key features flagged in `key_mask` (indexed like
  /// TrackingTarget::features) are; a source may search for the ones it does not
  /// track there. Default: ignored.
  virtual void guide(const Eigen::Matrix3d& cHk, const std::vector<bool>& key_mask) {
    (void)cHk;
    (void)key_mask;
  }
};

}  // namespace vmnav
