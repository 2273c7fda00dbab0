#pragma once
// Sub-pixel alignment of a key-image patch, warped by a local affine map, to the
// current image (inverse-compositional Lucas-Kanade, translation only, with gain
// and bias compensation). Anchors tracked points to the key image so that
// frame-to-frame KLT drift does not accumulate.

#include <Eigen/Dense>
#include <optional>

#include <opencv2/core.hpp>

namespace vmnav::internal {

/// Finds the position in `cur` of the key point `key_px`, starting at `guess`.
/// `J` maps small current-image offsets to key-image offsets (the inverse of the
/// local Jacobian of key → current). `half` is the half window (px). Returns
/// nullopt when a window leaves an image, the patch is flat, the solution
/// moves more than `max_shift` px from `guess`, or the normalized correlation of
/// the aligned patches is below `min_ncc` (-1: not checked).
std::optional<cv::Point2f> alignPatch(const cv::Mat& key, const cv::Point2f& key_px,
                                      const Eigen::Matrix2f& J, const cv::Mat& cur,
                                      const cv::Point2f& guess, int half, int iterations,
                                      float max_shift, float min_ncc = -1.f);

}  // namespace vmnav::internal
