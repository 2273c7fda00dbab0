#pragma once
/// @file
/// Localization in the visual memory: the key image closest to a query image
/// (docs/design.md §2.8, paper §2.2: the route starts from it).
///
/// Three stages:
/// 1. global descriptor of the query against every key image: one matrix-vector
///    product over a contiguous float matrix (for catadioptric cameras, on
///    rotation-invariant azimuthal Fourier magnitudes of the panoramas);
/// 2. the best `shortlist` candidates re-scored exactly (circular shift for
///    panoramas, small horizontal shifts for perspective images);
/// 3. the best `rerank` candidates verified geometrically: ORB matches in the
///    camera's field of view, lifted rays, ray homography inliers; among those
///    with enough inliers, the best global score wins.

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/geometry/ray_homography.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {

/// Options of Localizer.
struct LocalizerOptions {
  int shortlist = 64;  ///< candidates re-scored exactly after the fast stage (>= 1)
  int rerank = 6;      ///< candidates verified geometrically (>= 1, <= shortlist)
  /// Perspective: horizontal shift tolerated in the exact re-scoring, as a
  /// fraction of the descriptor width (covers heading offsets), in [0, 0.5].
  double max_shift_fraction = 0.2;
  int min_inliers = 15;        ///< fewer homography inliers: the candidate is rejected (>= 4)
  /// Geometry gates, appearance ranks: the verified candidates with at least
  /// min_inliers and this fraction of the most inliers are eligible, and the one
  /// of best global score among them is the answer (in [0, 1]). A homography can
  /// be fooled by a repeated texture (floor tiles a period away), the whole image
  /// much less; the global descriptor can be fooled by look-alike places, which
  /// the geometry rejects.
  double eligible_inlier_fraction = 0.3;
  int confident_inliers = 30;  ///< `confident` needs at least this many inliers (>= min_inliers)
  /// `confident` also needs the answer unrivalled: no eligible candidate outside
  /// its graph neighbourhood (2 edges) with a global score within
  /// `ambiguity_score_margin` of the answer's and at least `ambiguity_ratio` × its
  /// inliers.
  double ambiguity_score_margin = 0.05;
  double ambiguity_ratio = 0.8;  ///< see `ambiguity_score_margin`, in (0, 1]
  /// Query feature detection (plain ORB, see FeatureDetectorOptions::memoryDefaults()).
  /// Detects inside the camera's field-of-view mask eroded once by featureDetectionMask():
  /// `erode_mask` is not used.
  FeatureDetectorOptions orb = FeatureDetectorOptions::memoryDefaults();
  /// Query-to-key descriptor matching (see FeatureMatchOptions::memoryDefaults()).
  FeatureMatchOptions matching = FeatureMatchOptions::memoryDefaults();
  /// Threads of one localization (>= 1): the query's features are detected
  /// while its global descriptor ranks the memory, and the candidates are
  /// verified in parallel. The answer does not depend on it (every verification
  /// has its own seed and result slot).
  int threads = 2;
  /// Verification (inlier angle, RANSAC). Only the inlier count matters here, so
  /// the defaults trade precision for speed: no refinement, 0.99 confidence, at
  /// most 500 samples.
  RayHomographyOptions homography = [] {
    RayHomographyOptions o;
    o.refine = false;
    o.confidence = 0.99;
    o.max_iterations = 500;
    return o;
  }();
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// One candidate key image of a localization.
struct LocalizationCandidate {
  int key_id = -1;            ///< key image id
  double global_score = 0.0;  ///< descriptor similarity after exact re-scoring, in [-1, 1]
  /// Catadioptric: robot heading of the query relative to the key image from the
  /// panorama shift (rad, counter-clockwise about the robot's z axis); 0 otherwise.
  double heading = 0.0;
  /// `heading` is a measurement (a panoramic descriptor, whose circular shift
  /// gives the robot's yaw relative to the key image); false: it is 0 by default.
  bool heading_measured = false;
  bool verified = false;  ///< geometric verification was run on it
  int matches = 0;        ///< descriptor matches (verified candidates)
  int inliers = 0;        ///< ray homography inliers (verified candidates)
};

/// Result of Localizer::localize(). "Not found" is a normal outcome.
struct LocalizationResult {
  bool found = false;     ///< a key image passed geometric verification (>= min_inliers)
  int key_id = -1;        ///< the closest key image (-1 when not found)
  /// Score of the chosen key image: its inlier count when found, else the best
  /// global descriptor similarity (its global score is in `candidates`).
  double score = 0.0;
  bool confident = false; ///< found, with enough inliers and no rival elsewhere in the memory
  int query_features = 0; ///< ORB features detected in the query
  /// The verified candidates first (the eligible ones by decreasing global score,
  /// then the others by decreasing inliers), then the rest of the shortlist (by
  /// decreasing global score).
  std::vector<LocalizationCandidate> candidates;
  std::string reason;     ///< why not found / not confident (empty otherwise)
};

/// Finds the key image of a memory closest to a query image. Holds a reference to
/// the memory (which must outlive it and not change while it is used) and a
/// contiguous copy of the global descriptors. `localize()` is const and
/// thread-safe.
class Localizer {
 public:
  /// Builds the descriptor index. Key images without a global descriptor get one
  /// computed from their image. Throws InputError on invalid options, on a memory
  /// without a valid camera, or on a descriptor of the wrong length that cannot be
  /// recomputed.
  Localizer(const VisualMemory& memory, LocalizerOptions options = {});
  ~Localizer();
  Localizer(const Localizer&) = delete;
  Localizer& operator=(const Localizer&) = delete;

  /// Localizes an 8-bit gray image of the memory's camera. Throws InputError
  /// only on a bad image (empty, wrong type or size).
  LocalizationResult localize(const cv::Mat& image) const;

  /// Stage 1 + 2 only (no feature detection): the shortlist by descriptor
  /// similarity, best first.
  std::vector<LocalizationCandidate> rankByDescriptor(const cv::Mat& image) const;

  /// The options in use.
  const LocalizerOptions& options() const { return options_; }

 private:
  struct Index;
  std::vector<LocalizationCandidate> rank(const cv::Mat& query_descriptor) const;
  const VisualMemory& memory_;
  LocalizerOptions options_;
  std::unique_ptr<Index> index_;
};

}  // namespace vmnav
