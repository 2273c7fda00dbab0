#pragma once
// Geometric verification of a pair of views, shared by the localizer and the
// junction finder: binary descriptor matches, lifted rays, ray homography inliers.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/tracking/feature_matcher.h"
#include "vmnav/tracking/key_features.h"

namespace vmnav::internal {

/// Features of one view with their lifted unit rays (valid[i] = 0: not liftable).
struct LiftedFeatures {
  const KeyFeatures* features = nullptr;
  std::vector<Eigen::Vector3d> rays;
  std::vector<char> valid;
};

/// Lifts every keypoint of `f` through `camera`.
LiftedFeatures liftFeatures(const KeyFeatures& f, const CentralCamera& camera);

/// Result of verifyPair().
struct PairEvidence {
  int matches = 0;        ///< descriptor matches with both rays valid
  int inliers = 0;        ///< ray homography inliers (0 when the estimate failed)
  bool homography_ok = false;
  Eigen::Matrix3d cHk = Eigen::Matrix3d::Identity();  ///< maps key rays to current rays
  std::vector<Eigen::Vector3d> cur_inlier_rays;  ///< inlier rays of the current view
  std::vector<Eigen::Vector3d> key_inlier_rays;  ///< the matching key rays
};

/// Matches `cur` (query) to `key` and estimates `cHk` on the matched rays.
/// Skips the homography when there are fewer than `min_matches` matches.
PairEvidence verifyPair(const LiftedFeatures& cur, const LiftedFeatures& key, const FeatureMatchOptions& match,
                        const RayHomographyOptions& homography, int min_matches);

}  // namespace vmnav::internal
