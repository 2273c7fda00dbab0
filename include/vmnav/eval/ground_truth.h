#pragma once
/// @file
/// Ground truth of simulated runs, kept apart from the memory (docs/design.md
/// §5): TUM trajectories (`timestamp tx ty tz qx qy qz qw`) and key image poses.
/// Only the evaluation reads these files; navigation never does.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/eval/teach_sensor_record.h"
#include "vmnav/sim/pose2d.h"

namespace vmnav {

/// A robot pose at a time.
struct StampedPose {
  double timestamp = 0.0;   ///< (s)
  vpHomogeneousMatrix wMr;  ///< robot frame in the world frame (m)
};

/// Writes a TUM trajectory file (`timestamp tx ty tz qx qy qz qw`, one pose per line).
void writeTum(const std::string& path, const std::vector<StampedPose>& poses);
/// Reads a TUM trajectory file (comments with '#'); throws InputError naming file and line.
std::vector<StampedPose> readTum(const std::string& path);

/// True pose of one key image at teach time.
struct KeyImageTruth {
  int key_id = -1;   ///< key image id in the memory
  int path_id = -1;  ///< its visual path
  int index = -1;    ///< its position in the path
  double timestamp = 0.0;  ///< teach time (s) of the path's run
  Pose2D wPr;              ///< robot pose (m, rad)
};

/// Ground truth of a teach session: every path's dense robot trajectory, the
/// pose of every key image, and the camera sensor it was taught with.
struct TeachGroundTruth {
  std::map<int, std::vector<StampedPose>> trajectories;  ///< path id -> robot trajectory
  std::map<int, KeyImageTruth> key_images;               ///< key id -> true pose
  std::string world;                                     ///< world file used
  /// The simulated teach's camera sensor (docs/design.md §7.1); empty for a
  /// ground truth written before the record existed.
  std::optional<TeachSensorRecord> sensor;
};

/// Writes `dir/keyimages.csv`, `dir/keyimages.tum`, `dir/taught_path_<id>.tum`
/// and, when `truth.sensor` is set, `dir/sensor.yaml` (kTeachSensorFile)
/// (written beside, then renamed).
void saveTeachGroundTruth(const TeachGroundTruth& truth, const std::string& dir);
/// Reads what saveTeachGroundTruth() wrote (`sensor` from `dir/sensor.yaml` when
/// that file exists); throws InputError on bad files.
TeachGroundTruth loadTeachGroundTruth(const std::string& dir);

/// The ground-truth directory that goes with a memory directory: `<memory>_groundtruth`.
std::string groundTruthDirFor(const std::string& memory_dir);

}  // namespace vmnav
