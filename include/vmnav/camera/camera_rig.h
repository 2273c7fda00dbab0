#pragma once
/// @file
/// A camera mounted on the robot (intrinsics + hand-eye transform) and its files.

#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/camera/central_camera.h"

namespace vmnav {

/// A central camera and its pose on the robot.
struct CameraRig {
  std::string name;        ///< e.g. "perspective", "catadioptric"
  CentralCamera camera;    ///< intrinsics
  vpHomogeneousMatrix rMc; ///< camera frame in the robot frame (m, rad); robot x forward, z up
  std::string source;      ///< file it was loaded from (informative)
};

/// Loads a camera in any of the accepted formats, chosen by content:
/// - a vmnav camera YAML (key `vmnav_camera`), which holds `rMc` and either the
///   intrinsics inline or a reference to a ViSP XML or cv::omnidir YAML file;
/// - a ViSP XML calibration (`vpXmlParserCamera`), with a default `rMc`;
/// - an OpenCV `cv::omnidir` calibration YAML (`camera_matrix`,
///   `distortion_coefficients`, `xi`, `image_width`, `image_height`), default `rMc`.
/// `name_or_path` is resolved by resolveDataFile(name_or_path, "cameras", ".yaml"):
/// a bare name (no `/`, no extension) is a preset, `share/cameras/<name>.yaml`
/// ("perspective", "catadioptric"), whatever the working directory holds (a
/// regular file of that name in it only when there is no such preset); a name
/// with a `/` or an extension is a file path (`./perspective`, `robot.yaml`). A
/// directory is never read as a camera file. Throws InputError naming file,
/// field, value.
CameraRig loadCameraRig(const std::string& name_or_path);

/// Loads a ViSP XML perspective calibration. `camera_name` selects the camera in
/// the file (empty: the first); image size comes from the file or from
/// `width`/`height` when the file has none (0: required in the file).
CentralCamera loadVispXmlCamera(const std::string& path, const std::string& camera_name = "",
                                int width = 0, int height = 0);

/// Loads an OpenCV cv::omnidir calibration YAML (cv::FileStorage format).
CentralCamera loadOmnidirCamera(const std::string& path);

/// Writes a self-contained vmnav camera YAML (intrinsics inline and rMc).
/// Writes to a temporary file beside `path`, then renames it.
void saveCameraRig(const CameraRig& rig, const std::string& path);

/// The hand-eye transform used when a calibration file carries none: the
/// perspective camera 0.30 m above the axle midpoint, 0.10 m forward, looking
/// forward (z_c along x_r); for xi > 0, a catadioptric sensor 0.45 m above the
/// axle with its axis pointing down (z_c = -z_r, x_c = -y_r).
vpHomogeneousMatrix defaultHandEye(bool catadioptric);

}  // namespace vmnav
