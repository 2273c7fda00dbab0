#pragma once
/// @file
/// A visual memory seen through another camera (docs/design.md §2.11, mixed
/// cameras): every key image replaced by its virtual view in the robot's camera
/// model, turned to the robot camera's orientation, from the key camera's own
/// centre (camera/virtual_view.h). The features and global descriptors are
/// those of the virtual views, the plane normals are turned with them, the plane
/// distances stay (the centre does not move); paths, odometry and junctions are
/// the memory's. The memory's rig becomes the robot camera's model at the key
/// camera's centre: the navigator then estimates its state with that key rig and
/// its own (NavigatorOptions::key_rMc).

#include <optional>
#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/virtual_view.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/feature_detector.h"

namespace vmnav {

/// Options of viewThrough().
struct VirtualMemoryOptions {
  FeatureDetectorOptions detector;  ///< features of the virtual key images (teach's defaults)
  /// Pixels of a virtual view this close to the edge of its valid area get no
  /// feature (px, >= 0): the warp's border is not a corner of the scene.
  int border = 4;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// A memory seen through another camera, and what the conversion measured.
struct VirtualMemory {
  VisualMemory memory;          ///< the virtual key images, rig = robot camera model at the key camera's centre
  vpHomogeneousMatrix key_rMc;  ///< the key images' camera in the key robot frame (= memory.rig.rMc)
  double overlap = 0.0;         ///< share of the robot camera's view the memory's camera sees (0..1)
  double scale = 1.0;           ///< memory px per robot px, median (< 1: the virtual views are magnified)
  double centre_offset = 0.0;   ///< distance between the two cameras' centres on the robot (m)
  double mean_features = 0.0;   ///< features per virtual key image, mean
  /// Key images whose view the robot's camera shares least: KeyImage::view_share,
  /// minimum over the memory (0..1).
  double min_view_share = 1.0;
};

/// `memory` seen through the camera of `robot_rig` (its model and its orientation
/// on the robot; its centre is the robot's own and stays there). Throws
/// InputError when the memory has no camera, a key image has no image, or the
/// two cameras share no view.
VirtualMemory viewThrough(const VisualMemory& memory, const CameraRig& robot_rig,
                          const VirtualMemoryOptions& options = {});

/// True when `robot_rig` is another camera than `memory`'s, so that the memory
/// must be seen through it: another image size, model (xi), orientation on the
/// robot, or a focal length more than 10 % away (a calibration of the same
/// camera is within a few per cent: the trials perturb it by 5 %). A centre
/// that differs alone (another height) does not count: the navigator's key rig
/// (NavigatorOptions::key_rMc) handles it.
bool needsVirtualViews(const VisualMemory& memory, const CameraRig& robot_rig);

/// How a robot with another camera than the memory's navigates on it (docs/design.md
/// §2.11): the warp goes the way that keeps the view whole.
enum class MixedCameraMode {
  kNone,          ///< the same camera: nothing is warped
  kKeyViews,      ///< the key images seen through the robot's camera (it does not see all the memory's)
  kCurrentViews,  ///< the robot's frames seen through the memory's camera (it sees all of it)
};

/// "none", "key views", "current views".
std::string toString(MixedCameraMode mode);

/// What the navigator runs with, for a robot camera and a memory.
struct MixedCameraPlan {
  MixedCameraMode mode = MixedCameraMode::kNone;  ///< which way the views are warped
  /// The memory as navigation sees it: the key views (kKeyViews), else empty:
  /// the memory itself (use the memory given to planMixedCameras()).
  std::optional<VirtualMemory> key_views;
  /// The camera the navigator is given: the robot's (kNone, kKeyViews), or the
  /// memory's model and orientation at the robot camera's centre (kCurrentViews).
  CameraRig navigator_rig;
  /// The key images' camera in the key robot frame (NavigatorOptions::key_rMc);
  /// empty with kNone.
  std::optional<vpHomogeneousMatrix> key_rMc;
  /// kCurrentViews: the warp of the robot's frames into the navigator's camera.
  std::optional<VirtualView> current_view;
  std::string memory_camera;   ///< the memory's camera name (reports)
  double overlap = 1.0;        ///< share of the navigated view that the other camera covers
  double centre_offset = 0.0;  ///< distance between the two cameras' centres on the robot (m)
  /// One line for reports: the two cameras, the mode, overlap and offset.
  std::string describe() const;
};

/// The plan for `robot_rig` on `memory`: kNone unless needsVirtualViews();
/// kCurrentViews when the robot's camera sees at least `min_overlap` of the
/// memory camera's view, else kKeyViews (viewThrough()).
MixedCameraPlan planMixedCameras(const VisualMemory& memory, const CameraRig& robot_rig, double min_overlap = 0.98,
                                 const VirtualMemoryOptions& options = {});

}  // namespace vmnav
