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
  int grid_cols = 9;                ///< candidate window centres across the image (count)
  int grid_rows = 7;                ///< candidate window centres down the image (count)
  /// Model points of each tracked pattern given as pairs, evenly chosen (count, >= 1).
  int points_per_pattern = 24;
  /// Acquisition when a new target is set: the patterns are searched around their
  /// key-image pose with these spreads (px, rad, scale) over this many
  /// iterations on the first image.
  double acquire_spread_xy = 10.0;
  double acquire_spread_theta = 0.05;  ///< (rad)
  double acquire_spread_s = 0.05;      ///< scale spread (relative)
  int acquire_iterations = 6;          ///< iterations on the first image
  /// Before acquisition, each pattern's key window is searched by normalized
  /// cross-correlation this far around its key-image position (px, >= 0; 0: no
  /// search, the condensation starts at the key-image position). A heading or a
  /// lateral offset moves the patterns by far more than acquire_spread_xy. (A
  /// search across the whole width, for turns, finds more false positions than
  /// patterns: tried, 20 relocalizations instead of 15 on the default mission.)
  int acquire_search_radius = 120;
  /// ... at scales of the key window from this ... (dimensionless, > 0)
  double acquire_min_scale = 0.5;
  /// ... to this, about 12 % apart (dimensionless, >= acquire_min_scale).
  double acquire_max_scale = 1.2;
  /// A pattern whose best correlation is below this is not acquired (lost until
  /// the next target), in [-1, 1].
  double acquire_min_score = 0.4;
  /// Refine each tracked pattern's similarity into a homography of its window
  /// (enhanced correlation coefficient, cv::findTransformECC) before forming the
  /// pairs: the similarity of the condensation is only a first-order model of a
  /// plane seen from another pose, and pairs of several patterns of one plane
  /// agree with one homography only once each is refined. A refinement that
  /// fails or moves the model points by more than `refine_max_shift` keeps the
  /// similarity.
  bool refine_homography = true;
  int refine_iterations = 30;          ///< ECC iterations per pattern (count, >= 1)
  double refine_max_shift = 6.0;       ///< (px, > 0), see refine_homography
  /// Constant-velocity prediction: each pattern's particles first move by its
  /// motion over the previous frame (a turning camera shifts the patterns by
  /// several pixels per frame, more than the random walk's sigma).
  bool constant_velocity = true;
  /// A pattern lost while tracking is searched again (as at acquisition, around
  /// its last position) every this many frames (count, >= 0; 0: never).
  int research_interval = 5;
  /// Fewer patterns tracked (not lost) than this: the target is lost (count, >= 1).
  int min_patterns = 2;
  /// Throws InputError naming every bad field and value (nested options included).
  void validate() const;
};

/// How well a pattern constrains its similarity (dimensionless score, >= 0):
/// the number of model points, times the isotropy (smallest over largest
/// eigenvalue) of their gradient directions and of their positions, times the
/// RMS distance of the points from their mean (px). Points along one edge, or
/// all with one gradient direction, score near 0.
double patternScore(const PatternModel& model);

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
  /// The pattern's initial state in `image`: the best correlation of its key
  /// window within acquire_search_radius; false when below acquire_min_score.
  bool searchPattern(const cv::Mat& image, const PatternModel& model, PatternState& found) const;
  /// The same search around `around` (a last known state, its scale kept).
  bool searchPatternAt(const cv::Mat& image, const PatternModel& model, const PatternState& around,
                       PatternState& found) const;
  /// Refines `state` of pattern `p` in `image` into the homography `cHk_px`
  /// (current pixel <- key pixel); false when the refinement is not used.
  bool refinePattern(const cv::Mat& image, std::size_t p, const PatternState& state, cv::Matx33f& cHk_px) const;
  cv::Mat mask_;
  cv::Mat key_image_;
  std::vector<bool> acquired_pattern_;
  std::vector<PatternState> last_state_;   // per pattern: last tracked state
  std::vector<PatternState> velocity_;     // per pattern: motion over the last frame (s: ratio)
  std::vector<bool> has_velocity_;
  std::vector<int> lost_frames_;           // per pattern: frames since it was lost
  std::vector<PatternTracker> trackers_;
  std::vector<PatternTrackResult> results_;
  std::vector<std::vector<int>> chosen_points_;
  RayHomographyResult homography_;
  bool has_target_ = false;
  bool acquired_ = false;
};

}  // namespace vmnav
