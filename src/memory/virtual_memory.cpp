#include "vmnav/memory/virtual_memory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "vmnav/camera/virtual_view.h"
#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"
#include "vmnav/memory/global_descriptor.h"

namespace vmnav {

namespace {

// Focal lengths further apart than this are two cameras, not two calibrations
// of one (relative).
constexpr double kSameFocal = 0.10;

}  // namespace

void VirtualMemoryOptions::validate() const {
  internal::OptionErrors e("virtual memory options");
  e.require(border >= 0, "border", border, ">= 0 px");
  e.nested("detector", detector);
  e.throwIfAny();
}

bool needsVirtualViews(const VisualMemory& memory, const CameraRig& robot_rig) {
  const CentralCameraParameters& a = memory.rig.camera.parameters();
  const CentralCameraParameters& b = robot_rig.camera.parameters();
  if (a.width != b.width || a.height != b.height || a.xi != b.xi) return true;
  if (std::abs(b.gx / a.gx - 1.0) > kSameFocal || std::abs(b.gy / a.gy - 1.0) > kSameFocal) return true;
  return (rotationOf(memory.rig.rMc) - rotationOf(robot_rig.rMc)).norm() > 1e-6;
}

VirtualMemory viewThrough(const VisualMemory& memory, const CameraRig& robot_rig,
                          const VirtualMemoryOptions& options) {
  options.validate();
  if (memory.rig.camera.width() <= 0)
    throw InputError("", "camera", "the memory has no valid camera: it cannot be seen through another");
  // The virtual key camera: the robot camera's model and orientation, the key
  // camera's centre.
  CameraRig key_rig = robot_rig;
  for (int i = 0; i < 3; ++i) key_rig.rMc[i][3] = memory.rig.rMc[i][3];
  key_rig.name = memory.rig.name + " seen as " + robot_rig.name;
  const VirtualView view = VirtualView::betweenRigs(memory.rig, key_rig);
  if (view.overlap() <= 0.0)
    throw InputError("", "camera",
                     "the memory's camera (" + memory.rig.name + ") and the robot's (" + robot_rig.name +
                         ") share no view");
  VirtualMemory out;
  out.key_rMc = key_rig.rMc;
  out.overlap = view.overlap();
  out.scale = view.scale();
  out.centre_offset = (translationOf(memory.rig.rMc) - translationOf(robot_rig.rMc)).norm();
  cv::Mat mask;
  cv::erode(view.validMask() & key_rig.camera.fieldOfViewMask(), mask, cv::Mat(), cv::Point(-1, -1),
            options.border);
  out.memory = VisualMemory(key_rig);
  out.memory.descriptor_options = memory.descriptor_options;
  long features = 0;
  for (const VisualPath& path : memory.paths()) {
    std::vector<KeyImage> keys;
    keys.reserve(path.key_ids.size());
    for (int id : path.key_ids) {
      const KeyImage& k = memory.keyImage(id);
      if (k.image.empty())
        throw InputError("", "key_images[id=" + std::to_string(id) + "].image",
                         "is empty: a memory without images cannot be seen through another camera");
      KeyImage v = k;
      v.image = view.warp(k.image);
      v.features = detectFeatures(v.image, mask, options.detector);
      v.global_descriptor = computeGlobalDescriptor(v.image, key_rig.camera, memory.descriptor_options);
      if (!k.nk.isZero()) v.nk = view.tRs() * k.nk;  // the plane's normal in the turned key camera frame
      // The share of the taught features the robot's camera sees.
      if (!k.features.keypoints.empty()) {
        std::size_t seen = 0;
        for (const cv::KeyPoint& kp : k.features.keypoints)
          if (view.toTarget(Eigen::Vector2d(kp.pt.x, kp.pt.y))) ++seen;
        v.view_share = static_cast<double>(seen) / static_cast<double>(k.features.keypoints.size());
      }
      out.min_view_share = std::min(out.min_view_share, v.view_share);
      features += static_cast<long>(v.features.keypoints.size());
      keys.push_back(std::move(v));
    }
    out.memory.restorePath(path.id, path.name, std::move(keys));
  }
  for (const Junction& j : memory.junctions()) out.memory.addJunction(j);
  out.mean_features = memory.size() > 0 ? static_cast<double>(features) / memory.size() : 0.0;
  return out;
}

std::string toString(MixedCameraMode mode) {
  switch (mode) {
    case MixedCameraMode::kNone: return "none";
    case MixedCameraMode::kKeyViews: return "key views";
    case MixedCameraMode::kCurrentViews: return "current views";
  }
  return "none";
}

std::string MixedCameraPlan::describe() const {
  std::string s = "mixed cameras: " + toString(mode);
  if (mode == MixedCameraMode::kKeyViews) s += " (the key images seen through the robot's camera)";
  if (mode == MixedCameraMode::kCurrentViews) s += " (the robot's frames seen through the memory's camera)";
  s += ", " + std::to_string(static_cast<int>(std::lround(100.0 * overlap))) + " % of the view covered, centres " +
       formatValue(centre_offset) + " m apart";
  if (key_views)
    s += ", " + std::to_string(static_cast<long>(std::lround(key_views->mean_features))) +
         " features per key image, at least " +
         std::to_string(static_cast<int>(std::lround(100.0 * key_views->min_view_share))) +
         " % of a key image's taught features in view";
  return s;
}

MixedCameraPlan planMixedCameras(const VisualMemory& memory, const CameraRig& robot_rig, double min_overlap,
                                 const VirtualMemoryOptions& options) {
  MixedCameraPlan plan;
  plan.navigator_rig = robot_rig;
  plan.memory_camera = memory.rig.name;
  if (!needsVirtualViews(memory, robot_rig)) return plan;
  plan.centre_offset = (translationOf(memory.rig.rMc) - translationOf(robot_rig.rMc)).norm();
  // The memory's camera model and orientation at the robot camera's centre.
  CameraRig as_memory = memory.rig;
  for (int i = 0; i < 3; ++i) as_memory.rMc[i][3] = robot_rig.rMc[i][3];
  as_memory.name = robot_rig.name + " seen as " + memory.rig.name;
  VirtualView current = VirtualView::betweenRigs(robot_rig, as_memory);
  if (current.overlap() >= min_overlap) {
    plan.mode = MixedCameraMode::kCurrentViews;
    plan.navigator_rig = as_memory;
    plan.key_rMc = memory.rig.rMc;
    plan.overlap = current.overlap();
    plan.current_view = std::move(current);
    return plan;
  }
  plan.mode = MixedCameraMode::kKeyViews;
  plan.key_views = viewThrough(memory, robot_rig, options);
  plan.key_rMc = plan.key_views->key_rMc;
  plan.overlap = plan.key_views->overlap;
  return plan;
}

}  // namespace vmnav
