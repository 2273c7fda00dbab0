#pragma once
/// @file
/// How far the floor seen in a view has moved from where a key image sees it,
/// from patches searched around their own positions (patch_search.h): a check of
/// a pose claimed to be the key image's own that uses no prediction, no guided
/// matching and no plane fit. At the key pose the displacement is 0 whatever the
/// calibration error; elsewhere it is about the translation between the two.

#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/geometry/floor_motion.h"
#include "vmnav/memory/key_image.h"
#include "vmnav/tracking/patch_search.h"

namespace vmnav {

/// Result of floorShiftFromKey().
struct FloorShift {
  int candidates = 0;      ///< key floor points searched
  int found = 0;           ///< found in the view, with both rays on the floor
  double median_m = -1.0;  ///< median distance on the floor between the two points (m); -1: none found
  /// The robot's pose in the key robot frame registered from the found pairs
  /// (estimateFloorMotion): the state measured without any prediction.
  FloorMotionResult motion;
};

/// For each of the key image's features, whether its ray points below the
/// horizon of `rig`'s robot by more than `min_depression` (rad): on the floor.
std::vector<bool> floorFeatureMask(const KeyImage& key, const CameraRig& rig, double min_depression);

/// The positions (px) of the features that `mask` (floorFeatureMask()) flags.
std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const std::vector<bool>& mask);

/// floorFeaturePoints() of floorFeatureMask().
std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const CameraRig& rig, double min_depression);

/// Searches the patches of `key_image` at `key_floor_px` in `view` (both 8-bit
/// gray, same size) and measures, for each found one, the distance on the floor
/// (the plane at the camera height of `rig.rMc`) between its key and view rays,
/// and registers the found pairs (`registration`, its min_depression set to
/// `min_depression`).
FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, double min_depression,
                             const PatchSearchOptions& search = {}, FloorMotionOptions registration = {});

}  // namespace vmnav
