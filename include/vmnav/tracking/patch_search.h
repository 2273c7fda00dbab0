#pragma once
/// @file
/// Where the patches of a key image are in another image, searched by normalized
/// correlation around their own positions: correspondences that assume nothing
/// about the motion (no prediction, no guidance), for checking a pose claimed to
/// be the key image's own.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace vmnav {

/// Options of searchPatches().
struct PatchSearchOptions {
  int patch_size = 15;        ///< side of the key patch (px, odd, >= 5)
  int search_radius = 80;     ///< largest displacement searched on each axis (px, >= 1)
  /// The search runs on the image halved this many times (patch and radius
  /// halved with it), then is refined within ±`refine_radius` px at each finer
  /// level: a wide search for the cost of a narrow one (count, 0..3).
  int pyramid_levels = 1;
  int refine_radius = 2;      ///< (px, >= 1)
  double min_score = 0.75;    ///< lowest normalized correlation of a match (in (0, 1])
  /// The best score must exceed the best one farther than `patch_size / 2` px
  /// from it by this much: a repeated texture (floor tiles) gives no match.
  double min_peak_margin = 0.05;
  /// Patches whose standard deviation is below this (gray levels) are skipped:
  /// flat areas have no defined position.
  double min_patch_stddev = 4.0;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// For each point of `key_image` (8-bit gray), the sub-pixel position in `image`
/// (8-bit gray, same size) of the best normalized-correlation (TM_CCOEFF_NORMED:
/// insensitive to gain and offset) match of its patch, searched within
/// `search_radius` of the same position (the search area clipped to the image).
/// Empty where the patch leaves the image, the patch is flat, or the match is
/// weak or ambiguous.
std::vector<std::optional<cv::Point2f>> searchPatches(const cv::Mat& key_image, const cv::Mat& image,
                                                      const std::vector<cv::Point2f>& key_points,
                                                      const PatchSearchOptions& options = {});

}  // namespace vmnav
