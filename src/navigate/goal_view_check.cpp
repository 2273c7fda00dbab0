#include "vmnav/navigate/goal_view_check.h"

#include <algorithm>

#include "vmnav/geometry/floor_motion.h"

namespace vmnav {

std::vector<bool> floorFeatureMask(const KeyImage& key, const CameraRig& rig, double min_depression) {
  std::vector<bool> mask(key.features.keypoints.size(), false);
  Eigen::Vector2d p;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const cv::Point2f& kp = key.features.keypoints[i].pt;
    const auto ray = rig.camera.lift(Eigen::Vector2d(kp.x, kp.y));
    mask[i] = ray && floorPoint(*ray, rig.rMc, min_depression, p);
  }
  return mask;
}

std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const std::vector<bool>& mask) {
  std::vector<cv::Point2f> px;
  for (std::size_t i = 0; i < mask.size() && i < key.features.keypoints.size(); ++i)
    if (mask[i]) px.push_back(key.features.keypoints[i].pt);
  return px;
}

std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const CameraRig& rig, double min_depression) {
  return floorFeaturePoints(key, floorFeatureMask(key, rig, min_depression));
}

FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, double min_depression,
                             const PatchSearchOptions& search, FloorMotionOptions registration) {
  FloorShift r;
  r.candidates = static_cast<int>(key_floor_px.size());
  if (key_floor_px.empty()) return r;
  const std::vector<std::optional<cv::Point2f>> found = searchPatches(key_image, view, key_floor_px, search);
  std::vector<double> shifts;
  std::vector<Eigen::Vector3d> key_rays, view_rays;
  Eigen::Vector2d p_key, p_view;
  for (std::size_t i = 0; i < key_floor_px.size(); ++i) {
    if (!found[i]) continue;
    const auto key_ray = rig.camera.lift(Eigen::Vector2d(key_floor_px[i].x, key_floor_px[i].y));
    const auto view_ray = rig.camera.lift(Eigen::Vector2d(found[i]->x, found[i]->y));
    if (key_ray && view_ray && floorPoint(*key_ray, rig.rMc, min_depression, p_key) &&
        floorPoint(*view_ray, rig.rMc, min_depression, p_view)) {
      shifts.push_back((p_view - p_key).norm());
      key_rays.push_back(*key_ray);
      view_rays.push_back(*view_ray);
    }
  }
  r.found = static_cast<int>(shifts.size());
  if (shifts.empty()) return r;
  registration.min_depression = min_depression;
  r.motion = estimateFloorMotion(key_rays, view_rays, rig.rMc, registration);
  std::nth_element(shifts.begin(), shifts.begin() + shifts.size() / 2, shifts.end());
  r.median_m = shifts[shifts.size() / 2];
  return r;
}

}  // namespace vmnav
