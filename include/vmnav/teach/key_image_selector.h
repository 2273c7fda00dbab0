#pragma once
/// @file
/// Choice of the key images of a visual path during teach (paper Hypothesis 2,
/// docs/design.md §2.6): a new key image is stored when what has been tracked
/// since the last one is about to leave the image; the stored frame is the last
/// one that still shares enough verified correspondences with the previous key
/// image.

#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {

/// Options of KeyImageSelector.
struct KeyImageSelectorOptions {
  /// A new key image is due when the points still tracked from the last key
  /// image (CorrespondenceResult::tracked_px, inside the border margin) fall under
  /// this fraction of those tracked right after it (dimensionless, [0, 1]) ...
  double min_surviving_fraction = 0.5;
  /// ... or when they, or the homography-verified pairs, fall under this count;
  /// it is also the number of verified correspondences with the previous key
  /// image that a stored frame must have (Hypothesis 2) (count, >= 4).
  int min_count = 50;
  /// Pairs closer than this to the image border or to the edge of the
  /// field-of-view mask do not count as surviving: they are about to leave (px).
  double border_margin = 20.0;
  /// Verify frames by matching their features against the previous key image's
  /// from scratch (as navigate will have to when it switches targets), every
  /// `verify_interval` frames and before storing; otherwise the tracked,
  /// homography-verified count is used.
  bool verify_by_matching = true;
  /// Frames between two matching verifications while tracking is good; a failed
  /// verification makes the last verified frame the next key image (frames, >= 1).
  int verify_interval = 5;
  /// The bound on key images per metre (docs/design.md §2.6.1): no key image is
  /// stored less than this path length after the previous one, so a path has at
  /// most 1 / min_spacing key images per metre (m, >= 0; 0: no bound). Needs the
  /// path length passed to process(); without it there is no bound.
  double min_spacing = 0.1;
  /// A poor scene: when no frame since the last key image (beyond min_spacing)
  /// verifies with `min_count`, the frames that keep this many verified
  /// correspondences still count as tracking, and the next key image is the
  /// newest of them, so key images stay as far apart as the scene allows
  /// instead of one per frame. It is flagged (KeyImageDecision::hypothesis2 =
  /// false) and teach reports where. The value is the least a navigator can
  /// estimate from (count, in [4, min_count]; the navigator's estimator needs 20
  /// inliers by default).
  int min_poor_count = 20;
  FeatureDetectorOptions detector;   ///< features of the stored key images
  FeatureMatchOptions matcher;       ///< verification matching
  RayHomographyOptions homography;   ///< verification homography
  /// Throws InputError naming every bad field and value (nested options included).
  void validate() const;
};

/// What KeyImageSelector decided for one frame.
struct KeyImageDecision {
  bool store = false;        ///< a key image is to be stored
  cv::Mat image;             ///< the frame to store (may be an earlier frame than the one processed)
  int frame_index = -1;      ///< its index in the stream
  double timestamp = 0.0;    ///< its time stamp (s)
  KeyFeatures features;      ///< its features, to store with the memory
  /// Verified correspondences between it and the previous key image (0 for the
  /// first key image of a path).
  int verified_matches = 0;
  /// False when even the best remembered frame had fewer than min_count verified
  /// correspondences with the previous key image: Hypothesis 2 does not hold
  /// there (the path moved too fast or the view was poor). The frame is still
  /// stored so that the path goes on; teach should report it.
  bool hypothesis2 = true;
  /// Path length at the stored frame (m; NaN when process() was given none).
  double path_length_m = std::numeric_limits<double>::quiet_NaN();
};

/// Per-frame tracking figures of the last process() call (for logs and tests).
struct KeyImageSelectorStatus {
  int verified = 0;      ///< homography-verified pairs with the last key image
  int surviving = 0;     ///< points still tracked from it, inside the border margin
  int reference = 0;     ///< surviving points right after the last key image
  int matched = -1;      ///< verified matches of a matching verification this frame (-1: none)
  bool lost = false;     ///< the source lost the last key image
  bool poor_scene = false;  ///< Hypothesis 2 failed and no frame beyond min_spacing had it (see min_poor_count)
};

/// Selects key images along one taught path. Feed every frame to process() in
/// order, then call finish() once at the end of the path. The given
/// CorrespondenceSource (features or patterns) is retargeted by the selector.
class KeyImageSelector {
 public:
  /// `source` must outlive the selector. Throws InputError on bad options.
  KeyImageSelector(const CentralCamera& camera, CorrespondenceSource& source,
                   const KeyImageSelectorOptions& options = {});

  /// Processes one teach frame. The first valid frame is always stored.
  /// Dropped frames (empty image) are ignored. `path_length_m` is the length
  /// driven since the start of the path (odometry, m, non-decreasing); NaN: not
  /// known, and then KeyImageSelectorOptions::min_spacing is not applied.
  KeyImageDecision process(const Frame& frame,
                           double path_length_m = std::numeric_limits<double>::quiet_NaN());
  /// Ends the path: stores the last processed frame as its final key image
  /// (nothing when it already is the last key image). When that frame does not
  /// verify against the previous key image, the newest frame in between that does
  /// is stored first: zero, one or two decisions, in path order.
  std::vector<KeyImageDecision> finish();
  /// Stores the last processed frame as a key image now (e.g. because the robot
  /// turned too much since the previous one, TeachOptions::max_key_rotation).
  /// Nothing when there is no processed frame or it already is the last key image.
  /// The decision records whether it verifies against the previous key image.
  KeyImageDecision storeLastFrame();

  /// Key images stored so far.
  int keyImageCount() const { return count_; }
  /// Figures of the last process() call.
  const KeyImageSelectorStatus& status() const { return status_; }

 private:
  struct Candidate {
    Frame frame;
    double path_length_m = 0.0;  // (m; NaN: unknown)
    int verified = 0;       // tracked and homography-verified pairs
    int matched = -1;       // matching verification (-1: not done)
    KeyFeatures features;   // detected when matched
  };
  KeyImageDecision storeKey(const Frame& frame, double path_length_m, int verified, bool hypothesis2,
                            KeyFeatures features);
  // Too close to the last key image for another one (min_spacing).
  bool tooClose(double path_length_m) const;
  int verifyAgainstKey(const Frame& frame, int tracked, KeyFeatures* features) const;
  int surviving(const CorrespondenceResult& r) const;
  // The newest of `frames` (newest first) beyond min_spacing whose matching
  // verification reaches `count`.
  std::optional<Candidate> newestVerifying(std::deque<Candidate>& frames, int count) const;
  std::optional<Candidate> strictCandidate();
  KeyImageDecision storePoor(const Frame& current);
  KeyImageDecision store(Candidate& chosen, const Frame& current);
  // Tracks one frame; true when Hypothesis 2 still holds for it (it joined the history).
  bool track(const Frame& frame);
  static constexpr std::size_t kMaxPoorHistory = 32;  // frames kept of a poor scene (memory bound)

  CentralCamera camera_;
  CorrespondenceSource& source_;
  KeyImageSelectorOptions options_;
  cv::Mat inner_mask_;
  std::deque<Candidate> history_;  // good frames since the last verified one, newest first
  std::optional<Candidate> verified_;  // newest frame that passed matching verification
  std::deque<Candidate> poor_history_;  // frames of a poor scene (min_poor_count) since the last verified one
  std::optional<Candidate> poor_verified_;  // newest such frame that passed matching verification
  int since_verify_ = 0;
  Frame key_frame_;
  KeyFeatures key_features_;
  Frame last_frame_;
  double last_length_m_ = std::numeric_limits<double>::quiet_NaN();
  double key_length_m_ = std::numeric_limits<double>::quiet_NaN();
  bool has_key_ = false;
  bool last_is_key_ = false;
  int reference_ = -1;
  int count_ = 0;
  KeyImageSelectorStatus status_;
};

}  // namespace vmnav
