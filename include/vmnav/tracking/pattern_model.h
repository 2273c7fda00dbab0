#pragma once
/// @file
/// The condensation tracker's pattern model (paper §4.1.1, eq. 14; docs/design.md §2.9):
/// contour points sampled in a window of interest, each with its gradient
/// orientation, a gray-level profile along the gradient and the slope of the
/// profile's normalized auto-correlation.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vmnav {

/// Options of buildPatternModel().
struct PatternModelOptions {
  int num_points = 64;           ///< N_m: model points (count)
  int num_samples = 20;          ///< N_s: gray levels per profile (count, >= 4)
  double sample_step = 1.0;      ///< delta: step between profile samples (px)
  double blur_sigma = 1.0;       ///< Gaussian smoothing before edges and gradients (px)
  double canny_low = 30.0;       ///< Canny hysteresis low threshold (gray levels/px, Sobel units)
  double canny_high = 90.0;      ///< Canny hysteresis high threshold (same units, >= low)
  double poly_epsilon = 1.0;     ///< approxPolyDP tolerance of the contour polygons (px)
  double min_contour_length = 12.0;  ///< contours shorter than this are ignored (px)
  double min_gradient = 8.0;     ///< points on weaker gradients are not sampled (gray levels/px)
  /// The auto-correlation line is fitted over shifts of 1..autocorr_shifts samples
  /// on both sides of the point (count, >= 1).
  int autocorr_shifts = 3;
  /// Points whose auto-correlation falls slower than this are not distinctive
  /// enough along their gradient and are dropped (1/px, > 0).
  double min_slope = 0.01;
  /// Fewer selected points than this: the model is not valid (count, >= 3).
  int min_points = 16;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// One model point: the paper's `(U, V, W)` triple.
struct PatternPoint {
  /// Position relative to the window centre in the key image (px). The paper's
  /// normalized coordinates are `offset.x / window.width`, `offset.y / window.height`.
  cv::Point2f offset;
  float phi = 0.f;       ///< gradient orientation at the point (rad, image frame, x right, y down)
  float slope = 0.f;     ///< W: slope of the auto-correlation line C(λ) ≈ 1 - W |λ| (1/px)
};

/// A pattern model (paper eq. 14) built in a window of the key image.
struct PatternModel {
  cv::Rect2f window;                 ///< window of interest in the key image (px)
  cv::Point2f centre;                ///< window centre (x_c, y_c) in the key image (px)
  std::vector<PatternPoint> points;  ///< N_m points (may be fewer when the window is poor)
  /// Profiles, row-major `points.size() × num_samples`: the gray levels along the
  /// gradient, centred on the point, made zero-mean and unit-norm (so that the
  /// inter-correlation with an observed profile is its normalized correlation).
  std::vector<float> profiles;
  int num_samples = 0;               ///< N_s
  double sample_step = 1.0;          ///< delta (px)
  /// Contour polygons found in the window (key image px): the first level of the
  /// paper's model, kept for display and recognition.
  std::vector<std::vector<cv::Point2f>> polygons;
  bool valid = false;                ///< at least min_points distinctive points
  std::string reason;                ///< why not valid
  /// Model point j in the key image (px).
  cv::Point2f keyPoint(int j) const { return centre + points[static_cast<std::size_t>(j)].offset; }
};

/// Builds the model of the pattern inside `window` of `gray` (CV_8UC1): Canny
/// edges, contours approximated by polygons, candidate points along the polygon
/// sides with a usable gradient, `num_points` of them chosen well spread
/// (farthest-point sampling), and for each the profile and auto-correlation slope.
/// The window is clipped to the image. A poor window gives `valid == false` with a
/// reason (an expected outcome, not an exception); bad arguments throw InputError.
PatternModel buildPatternModel(const cv::Mat& gray, const cv::Rect2f& window,
                               const PatternModelOptions& options = {});

/// Normalized auto-correlation of point j's profile in `gray` at shift `lambda`
/// (px) along its gradient: the centred normalized correlation between the stored
/// profile and the profile re-sampled `lambda` px further. 1 at lambda = 0.
/// Exposed for tests and tuning.
double patternAutoCorrelation(const cv::Mat& gray, const PatternModel& model, int j,
                              double lambda);

}  // namespace vmnav
