#pragma once
/// @file
/// Compact whole-image descriptors for localization in the memory (docs/design.md §2.8).
///
/// - Perspective camera (xi = 0): the image reduced (area average) to
///   `image_width × image_height` cells, blurred, zero-mean, unit norm.
/// - Catadioptric camera (xi > 0): the image unwrapped to a panorama of
///   `panorama_rows` elevations × `panorama_cols` azimuths through the camera
///   model (each cell averages several lifted sample rays), blurred, zero-mean,
///   unit norm. A rotation of the robot about the sensor axis (its heading, the
///   mirror axis being vertical) is a circular shift of the columns, so
///   panoramas are compared under circular shift (see compareGlobalDescriptors()).
///
/// The descriptor is one CV_32F row, row-major over the grid (row = elevation or
/// image row). Similarities are normalized cross-correlations in [-1, 1].

#include <string>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"

namespace vmnav {

/// Options of computeGlobalDescriptor(). Stored with the memory: queries must use
/// the options the key images were described with.
struct GlobalDescriptorOptions {
  int image_width = 32;    ///< perspective: descriptor grid width (cells), >= 4
  int image_height = 24;   ///< perspective: descriptor grid height (cells), >= 4
  int panorama_cols = 64;  ///< catadioptric: azimuth samples over 2 pi (cells), >= 8
  int panorama_rows = 10;  ///< catadioptric: elevation samples (cells), >= 2
  /// Catadioptric: elevation band unwrapped (rad, camera convention of
  /// CentralCameraParameters: above the plane orthogonal to the axis, counted
  /// against the axis). When min >= max (the default 0, 0), the camera's
  /// elevation limits are used, shrunk by `elevation_margin` (or ±0.6 rad
  /// without limits).
  double min_elevation = 0.0;
  double max_elevation = 0.0;  ///< (rad), see `min_elevation`
  double elevation_margin = 0.05;  ///< (rad) kept inside the camera's limits, >= 0
  int samples_per_cell = 3;  ///< catadioptric: sub-samples per cell side (>= 1)
  double blur_sigma = 0.7;   ///< Gaussian blur on the grid (cells), >= 0 (0: none)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Shape of the descriptor grid for `camera` (rows × cols).
cv::Size globalDescriptorGrid(const CentralCamera& camera, const GlobalDescriptorOptions& options);

/// True when descriptors of this camera are compared under circular shift
/// (catadioptric cameras).
bool globalDescriptorIsPanoramic(const CentralCamera& camera);

/// Computes the global descriptor of an 8-bit gray image of `camera`'s size.
/// Throws InputError when the image is empty, not CV_8UC1, or of another size, or
/// when the options are invalid. A uniform image gives an all-zero descriptor.
cv::Mat computeGlobalDescriptor(const cv::Mat& image, const CentralCamera& camera,
                                const GlobalDescriptorOptions& options = {});

/// Result of compareGlobalDescriptors().
struct DescriptorSimilarity {
  double score = 0.0;  ///< normalized cross-correlation, in [-1, 1]
  /// Best circular shift for panoramas, in azimuth (rad, in (-pi, pi]): the query
  /// column `c` matches the key column `c + shift`; horizontal shift (cells) for
  /// perspective images.
  double shift = 0.0;
};

/// Similarity of a query and a key descriptor of the same grid: maximum over
/// circular shifts for panoramas, over horizontal shifts of up to
/// `max_shift_cells` (with re-normalization on the overlap) for perspective grids.
DescriptorSimilarity compareGlobalDescriptors(const cv::Mat& query, const cv::Mat& key, cv::Size grid,
                                              bool panoramic, int max_shift_cells = 0);

}  // namespace vmnav
