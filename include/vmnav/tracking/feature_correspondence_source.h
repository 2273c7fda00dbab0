#pragma once
/// @file
/// Point-feature correspondences with a key image: descriptor matching when the
/// target changes or the tracked set thins, pyramidal KLT in between, outliers
/// removed through the ray homography (docs/design.md §2.9, issue 5).

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {

/// Options of FeatureCorrespondenceSource. Defaults suit 640×480 images.
struct FeatureCorrespondenceOptions {
  FeatureDetectorOptions detector;  ///< detection in the current image on (re)matching
  FeatureMatchOptions matcher;      ///< descriptor matching key → current
  RayHomographyOptions homography;  ///< outlier rejection
  int klt_window = 21;              ///< KLT window side (px, odd, >= 5)
  int klt_levels = 3;               ///< KLT pyramid levels above full resolution (count, 0..6)
  int klt_iterations = 20;          ///< KLT iterations per level (count)
  double klt_epsilon = 0.03;        ///< KLT convergence (px)
  double klt_min_eigen = 1e-4;      ///< KLT minimum eigenvalue threshold (OpenCV units)
  /// Every this many frames (and after every re-match) the tracked points are
  /// re-aligned on the key image: its patch, warped by the local affine map
  /// fitted to the neighbouring pairs (or derived from the current homography), is
  /// aligned to the current image (Lucas-Kanade with gain and bias), which removes
  /// the drift of frame-to-frame KLT; points that cannot be re-aligned are
  /// dropped (frames, 0 = never).
  int anchor_interval = 4;
  /// An anchoring that moves a point more than this is rejected (px).
  double anchor_max_shift = 2.0;
  int max_tracked = 300;            ///< points kept after matching, well spread (count)
  /// Re-detect and re-match when fewer verified pairs than this survive (count).
  int min_tracked = 60;
  /// ... or fewer than this fraction of the verified pairs of the last match
  /// (dimensionless, [0, 1]).
  double min_tracked_fraction = 0.5;
  /// Fewer verified pairs than this after re-matching: the target is lost (count, >= 4).
  int min_verified = 12;
  /// Keep tracking the points that fail the homography check (off its plane, or
  /// not yet separable) instead of dropping them; only inliers are returned as
  /// pairs, all are reported in `tracked_px`.
  bool keep_unverified = true;
  /// Return every tracked pair, not only the inliers of the verification
  /// homography (whose plane is the dominant one): for consumers that fit their
  /// own plane, e.g. the floor (the result is then not `verified`).
  bool output_all_tracked = false;
  /// Points closer than this to the image border or the edge of the field-of-view
  /// mask are dropped (px).
  double border_margin = 4.0;
  /// Guided matching (guide()): at most this many untracked key features are
  /// searched per update, well spread (count, >= 0) ...
  int guide_max_points = 60;
  /// ... each at most this far from its predicted position (px) ...
  double guide_max_shift = 6.0;
  /// ... and kept only when the aligned patches correlate at least this much
  /// (normalized correlation, in [-1, 1]): a wrong prediction must not pull the
  /// features onto a look-alike spot (a repeated floor tile) that confirms it.
  double guide_min_ncc = 0.8;
  /// Throws InputError naming every bad field and value (nested options included).
  void validate() const;
};

/// Extra information about the last update(), for logging and tests.
struct FeatureTrackingStats {
  int tracked_before = 0;   ///< pairs carried from the previous frame
  int klt_survivors = 0;    ///< after KLT and the mask check
  int matched = 0;          ///< descriptor matches on re-matching (0 when none happened)
  int verified = 0;         ///< after the homography check
  int anchored = 0;         ///< points re-aligned on the key image this frame
  int guided = 0;           ///< points added by guided matching this frame
  int key_features = 0;     ///< features of the target key image
  RayHomographyResult homography;  ///< last homography estimate (current ← key)
};

/// CorrespondenceSource over point features: the target's stored ORB features are
/// matched to features detected in the current image on the first update() after
/// setTarget() (and whenever the verified set thins), re-aligned to sub-pixel on
/// the key image, then tracked frame to frame with pyramidal KLT (re-aligned on
/// the key image every `anchor_interval` frames). Every frame the pairs are lifted
/// to rays and verified through estimateRayHomography(); only inliers are returned
/// as pairs (the others are kept tracking when `keep_unverified`). Works for any
/// CentralCamera: points leaving its field-of-view mask are dropped.
class FeatureCorrespondenceSource : public CorrespondenceSource {
 public:
  /// Throws InputError on bad options.
  explicit FeatureCorrespondenceSource(const CentralCamera& camera,
                                       const FeatureCorrespondenceOptions& options = {});

  /// Sets the target; when `target.features` is empty they are detected in
  /// `target.image` (which must then be given). Throws InputError when neither is.
  void setTarget(const TrackingTarget& target) override;
  /// Processes the current image (CV_8UC1, the camera's size). An empty image
  /// (dropped frame) returns `lost` with a reason and keeps the state.
  CorrespondenceResult update(const cv::Mat& image) override;

  /// Guided matching for the next update(): the key features flagged in
  /// `key_mask` that are not tracked are predicted with `cHk` (rays, current ←
  /// key; e.g. the floor's homography for the estimated motion) and aligned on
  /// the image (the key patch warped by the homography's local derivative,
  /// Lucas-Kanade with gain and bias); those that converge within
  /// `guide_max_shift` join the tracks. For textures that descriptors do not
  /// match under strong perspective, such as a floor seen at a grazing angle.
  void guide(const Eigen::Matrix3d& cHk, const std::vector<bool>& key_mask) override;
  /// Details of the last update().
  const FeatureTrackingStats& stats() const { return stats_; }
  /// The field-of-view mask used (the camera's, CV_8UC1).
  const cv::Mat& mask() const { return mask_; }
  /// The options.
  const FeatureCorrespondenceOptions& options() const { return options_; }

 private:
  struct Track {
    int key_idx;        // index into the target's keypoints
    cv::Point2f cur;    // position in the current (last) image (px)
    bool inlier = true; // passed the last homography check
  };
  std::vector<Track> matchFromScratch(const cv::Mat& image);
  // Adds the guided key features (guide()) aligned on `image` to tracks_.
  void addGuided(const cv::Mat& image);
  bool has_guide_ = false;
  Eigen::Matrix3d guide_H_ = Eigen::Matrix3d::Identity();
  std::vector<bool> guide_mask_;
  bool insideMask(const cv::Point2f& p) const;
  // Lifts and verifies; marks the inliers (and drops the outliers unless
  // keep_unverified). Returns the number of inliers, -1 when not verified.
  int verify(std::vector<Track>& tracks);
  // Re-aligns the tracks on the key image through the last homography.
  void anchor(std::vector<Track>& tracks, const cv::Mat& image);
  // Fills the result's pairs from the tracks.
  void output(const std::vector<Track>& tracks, CorrespondenceResult& out) const;

  CentralCamera camera_;
  FeatureCorrespondenceOptions options_;
  cv::Mat mask_, inner_mask_;
  TrackingTarget target_;
  std::vector<Eigen::Vector3d> key_rays_;
  std::vector<char> key_ray_ok_;
  std::vector<cv::Mat> prev_pyr_;
  std::vector<Track> tracks_;
  bool has_target_ = false;
  bool need_match_ = true;
  int ref_count_ = 0;
  int frames_since_anchor_ = 0;
  FeatureTrackingStats stats_;
};

}  // namespace vmnav
