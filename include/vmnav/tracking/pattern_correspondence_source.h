#pragma once
/// @file
/// Correspondences from condensation-tracked patterns (paper §4.1.1): several
/// patterns are modelled in each key image; the model points in the key image and
/// their positions under each pattern's tracked similarity form the pairs.

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/pattern_model.h"
#include "vmnav/tracking/pattern_tracker.h"

namespace vmnav {

/// Options of PatternCorrespondenceSource.
struct PatternCorrespondenceOptions {
  PatternModelOptions model;        ///< per-pattern model (64 points, 20 samples by default)
  PatternTrackerOptions tracker;    ///< per-pattern tracker (256 particles by default)
  RayHomographyOptions homography;  ///< verification of the pairs
  int num_patterns = 6;             ///< patterns modelled per key image (count, >= 1)
  int window_size = 96;             ///< side of the square windows of interest (px, >= 16)
  int grid_cols = 5;                ///< candidate window centres across the image (count)
  int grid_rows = 4;                ///< candidate window centres down the image (count)
  /// Model points of each tracked pattern given as pairs, evenly chosen (count, >= 1).
  int points_per_pattern = 24;
  /// Acquisition when a new target is set: the patterns are searched around their
  /// key-image pose with these spreads (px, rad, scale) over this many
  /// iterations on the first image.
  double acquire_spread_xy = 10.0;
  double acquire_spread_theta = 0.05;  ///< (rad)
  double acquire_spread_s = 0.05;      ///< scale spread (relative)
  int acquire_iterations = 6;          ///< iterations on the first image
  /// Fewer patterns tracked (not lost) than this: the target is lost (count, >= 1).
  int min_patterns = 2;
  /// Throws InputError naming every bad field and value (nested options included).
  void validate() const;
};

/// CorrespondenceSource over condensation-tracked patterns. setTarget() builds up
/// to `num_patterns` pattern models in well spread, contour-rich windows of the key
/// image (inside the field-of-view mask); the first update() acquires them, later
/// ones track them. The pairs are verified through estimateRayHomography() (at
/// least two patterns are needed for a homography that is not a mere similarity).
class PatternCorrespondenceSource : public CorrespondenceSource {
 public:
  /// Throws InputError on bad options.
  explicit PatternCorrespondenceSource(const CentralCamera& camera,
                                       const PatternCorrespondenceOptions& options = {});

  /// Builds the pattern models in `target.image` (required; features are unused).
  void setTarget(const TrackingTarget& target) override;
  /// Tracks the patterns in `image` (CV_8UC1, the camera's size). An empty image
  /// (dropped frame) returns `lost` with a reason and keeps the state.
  CorrespondenceResult update(const cv::Mat& image) override;

  /// The trackers of the current target's patterns.
  const std::vector<PatternTracker>& trackers() const { return trackers_; }
  /// The per-pattern results of the last update().
  const std::vector<PatternTrackResult>& lastResults() const { return results_; }
  /// The last homography estimate (current ← key).
  const RayHomographyResult& homography() const { return homography_; }
  /// The options.
  const PatternCorrespondenceOptions& options() const { return options_; }

 private:
  CentralCamera camera_;
  PatternCorrespondenceOptions options_;
  cv::Mat mask_;
  std::vector<PatternTracker> trackers_;
  std::vector<PatternTrackResult> results_;
  std::vector<std::vector<int>> chosen_points_;
  RayHomographyResult homography_;
  bool has_target_ = false;
  bool acquired_ = false;
};

}  // namespace vmnav
