#pragma once
/// @file
/// Detection of ORB point features (keypoints and 256-bit descriptors) inside a
/// camera's field of view: the one detector of the project. The tracking uses it
/// with grid bucketing (well-spread features, once per key image and on
/// re-detection); the visual memory (localizer queries, key images) as plain ORB
/// (FeatureDetectorOptions::memoryDefaults()).

#include <optional>

#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// Options of detectFeatures(). The defaults are the tracking's (640×480 images,
/// grid bucketing); memoryDefaults() gives the visual memory's.
struct FeatureDetectorOptions {
  int max_features = 1000;      ///< upper bound on the returned features (count, >= 8)
  /// Spread the features over the image: the detector keeps `oversampling` ×
  /// `max_features` corners, then takes them round robin over a grid of
  /// `grid_cols` × `grid_rows` cells (the i-th strongest corner of every cell before
  /// the (i+1)-th of any cell). false: plain ORB, the `max_features` corners of best
  /// Harris score wherever they are (grid and oversampling unused).
  bool bucketing = true;
  int grid_cols = 8;            ///< buckets across the image for spatial spreading (count, >= 1)
  int grid_rows = 6;            ///< buckets down the image (count, >= 1)
  /// FAST threshold of the detector (gray levels, 1..254). Low on purpose: the grid
  /// keeps only the strongest corners of each bucket, so low-contrast areas still get some.
  int fast_threshold = 12;
  /// Contrast fallback (docs/design.md §2.6.2): the grid cells (`grid_cols` ×
  /// `grid_rows`, in both modes) where `fast_threshold` finds fewer than
  /// `min_cell_share` of a cell's even share of the corners are searched again
  /// at this lower threshold, and those corners fill the room that the strong
  /// ones leave under `max_features` (they never displace a strong corner): plain
  /// paint, carpet and dim rooms keep corners, and an image rich enough to fill
  /// `max_features` is described exactly as without the fallback (gray levels,
  /// 1..fast_threshold; equal to `fast_threshold`: no fallback). The default, 5,
  /// is 2.5 times the sensor noise of a usual camera (σ ≈ 2 gray levels): FAST
  /// needs 9 contiguous pixels beyond the threshold, which noise of that level
  /// almost never makes.
  int min_fast_threshold = 5;
  /// See `min_fast_threshold` (fraction of max_features / (grid_cols × grid_rows), [0, 1];
  /// 0: no fallback).
  double min_cell_share = 0.25;
  int pyramid_levels = 4;       ///< ORB scale levels (count, 1..12)
  double scale_factor = 1.2;    ///< ORB pyramid ratio between levels (in (1, 2])
  int patch_size = 31;          ///< ORB descriptor patch (px, odd, >= 7)
  /// ORB border of each pyramid level without features (px, >= 0); unset: `patch_size`.
  std::optional<int> edge_threshold;
  /// Oversampling of the raw detector output before bucketing (dimensionless, >= 1).
  double oversampling = 4.0;
  /// true: the mask given to detectFeatures() is a field-of-view mask, eroded there
  /// (at each call) by the descriptor patch radius so that no descriptor reads pixels
  /// outside the field of view. false: the mask is used as it is, typically a
  /// featureDetectionMask() computed once per camera.
  bool erode_mask = true;

  /// Throws InputError naming every bad field and value.
  void validate() const;

  /// The visual memory's detection (localizer queries, key images): plain ORB
  /// (no bucketing), 600 features, scale 1.2, 4 levels, edge 19 px, patch 31 px,
  /// FAST 12 with the contrast fallback at 5 in cells under a quarter of their
  /// share, and a mask used as it is (pass featureDetectionMask()).
  static FeatureDetectorOptions memoryDefaults() {
    FeatureDetectorOptions o;
    o.max_features = 600;
    o.bucketing = false;
    o.scale_factor = 1.2;
    o.pyramid_levels = 4;
    o.edge_threshold = 19;
    o.patch_size = 31;
    o.fast_threshold = 12;
    o.min_fast_threshold = 5;
    o.min_cell_share = 0.25;
    o.erode_mask = false;
    return o;
  }
};

/// Detects ORB keypoints (FAST corners ranked by Harris score, oriented, over a
/// scale pyramid) in `gray` (CV_8UC1) where `mask` is non-zero, and computes their
/// 256-bit ORB descriptors (32 bytes per row; an empty result has 0 × 32
/// descriptors). `mask` (CV_8UC1, same size; may be empty = whole image) is eroded
/// first when `options.erode_mask` (see there). With `options.bucketing` the
/// features are spread over the image by grid bucketing, else they are plain
/// `cv::ORB::detectAndCompute()` output. In either mode, when fewer than
/// `max_features` corners are found, the grid cells that are poor at
/// `fast_threshold` add corners found at `min_fast_threshold` after them (the
/// contrast fallback, see FeatureDetectorOptions). Deterministic: the same image gives the
/// same features. Throws InputError for invalid options, an empty or non-8-bit
/// image, or a mask that is not CV_8UC1 of the image's size.
KeyFeatures detectFeatures(const cv::Mat& gray, const cv::Mat& mask = cv::Mat(),
                           const FeatureDetectorOptions& options = {});

/// The detection mask of a field-of-view mask (CV_8UC1): eroded by the descriptor
/// patch radius (`options.patch_size / 2 + 1`) so that no descriptor reads pixels
/// outside the field of view, in a new buffer; the mask itself (not a copy) when it
/// is empty or non-zero everywhere. Compute it once per camera and detect with
/// `erode_mask = false`.
cv::Mat featureDetectionMask(const cv::Mat& fov_mask, const FeatureDetectorOptions& options = {});

}  // namespace vmnav
