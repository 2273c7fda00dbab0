#pragma once
/// @file
/// The teach pipeline (docs/design.md §1, §2.6): record key images along each
/// driven path, estimate their plane distances from odometry and homographies,
/// build the visual memory, find its junctions and report its connectivity.

#include <memory>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/memory/junction_finder.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/teach/key_image_selector.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/tracker_kind.h"

namespace vmnav {

/// Options of the teach pipeline.
struct TeachOptions {
  TrackerKind tracker = TrackerKind::kFeatures;  ///< what is tracked to select key images
  KeyImageSelectorOptions selector;              ///< when to store a key image
  FeatureDetectorOptions features;               ///< features stored with each key image
  JunctionFinderOptions junctions;               ///< automatic junctions (Proposition 1)
  RayHomographyOptions homography;               ///< for the plane distance estimates
  double nominal_dk = 2.0;      ///< plane distance when it cannot be estimated (m)
  double min_dk = 0.3;          ///< estimates outside [min_dk, max_dk] fall back to nominal (m)
  double max_dk = 30.0;         ///< (m)
  double min_dk_baseline = 0.1; ///< odometric baseline needed for an estimate (m)
  double max_curvature = 2.5;   ///< Hypothesis 1: |dyaw| / distance between key images bound (1/m)
  /// A key image is also stored when the odometric heading has turned this much
  /// since the previous one (rad, 0: no limit). Keeps consecutive key images of a
  /// turn close enough in heading for navigation to follow the turn (the
  /// controller regulates onto each key image's axis in turn).
  double max_key_rotation = 0.35;
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// One key image recorded during teach, before the memory is built.
struct RecordedKeyImage {
  cv::Mat image;           ///< 8-bit gray
  Odometry odometry;       ///< wheel odometry when it was taken
  double timestamp = 0.0;  ///< (s)
  int frame_index = 0;     ///< index of its frame in the stream
  int verified_matches = 0;  ///< verified correspondences with the previous key image (0 for the first)
  bool hypothesis2 = true;   ///< the selector verified Hypothesis 2 with the previous key image
  KeyFeatures features;      ///< features detected when it was stored (empty: detect in buildMemory)
  double path_length_m = 0.0;  ///< odometric path length from the start of the path (m)
};

/// A stretch of a taught path where the scene was too poor for Hypothesis 2:
/// consecutive key images stored without enough verified correspondences.
struct PoorStretch {
  double from_m = 0.0;  ///< path length of the last good key image before it (m, odometry)
  double to_m = 0.0;    ///< path length of its last flagged key image (m, odometry)
  int key_images = 0;   ///< flagged key images in it
};

/// A recorded visual path.
struct RecordedPath {
  std::string name;                    ///< path name
  std::vector<RecordedKeyImage> keys;  ///< key images, in order
  int frames = 0;  ///< frames seen
  int hypothesis2_violations = 0;  ///< key images stored without enough verified correspondences
  std::vector<PoorStretch> poor_stretches;  ///< where they are, in path order
};

/// Records the key images of one path from a stream of frames and odometry.
class PathRecorder {
 public:
  /// Records path `name` seen through `rig`.
  PathRecorder(const CameraRig& rig, const TeachOptions& options, const std::string& name);
  ~PathRecorder();
  PathRecorder(const PathRecorder&) = delete;
  PathRecorder& operator=(const PathRecorder&) = delete;
  /// Feeds one frame (dropped frames are ignored); returns true when a key image was stored.
  bool addFrame(const Frame& frame, const Odometry& odometry);
  /// Ends the path (stores its last frame as the final key image) and returns it.
  RecordedPath finish();
  /// Key images stored so far.
  int keyImageCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What buildMemory() did.
struct TeachReport {
  /// One taught path.
  struct PathInfo {
    std::string name;    ///< path name
    int path_id = -1;    ///< its id in the memory
    int key_images = 0;  ///< key images stored
    int frames = 0;      ///< frames seen
    int dk_estimated = 0;   ///< key images whose dk was estimated
    int hypothesis2_violations = 0;  ///< see RecordedPath
    std::vector<PoorStretch> poor_stretches;  ///< see RecordedPath
    double length_odometry_m = 0.0;  ///< path length from odometry (m)
  };
  std::vector<PathInfo> paths;      ///< one per path, in order
  int junctions = 0;                ///< junctions found between paths
  /// Candidates that passed the image tests but disagreed with the other
  /// candidates between the same paths or with the chains of junctions through
  /// other paths (aliasing, see filterByConsensus()).
  int junctions_outvoted = 0;
  /// Junctions added that no other candidate nor chain corroborated ("from -> to"
  /// as path[index]).
  std::vector<std::string> junctions_uncorroborated;
  /// Junctions added that a chain contradicts, on a cycle that cannot tell which
  /// of its junctions is wrong ("from -> to" as path[index]).
  std::vector<std::string> junctions_contested;
  ConnectivityReport connectivity;  ///< reachability over the memory's graph
  /// Human-readable summary (several lines).
  std::string text() const;
};

/// Builds the memory from recorded paths: features, global descriptors,
/// odometry between consecutive key images, plane distances dk, junctions,
/// connectivity. Throws InputError when a path violates Hypothesis 1 (backwards
/// motion or a turn sharper than `max_curvature` between two key images).
VisualMemory buildMemory(const CameraRig& rig, const std::vector<RecordedPath>& paths, const TeachOptions& options,
                         TeachReport* report = nullptr);

}  // namespace vmnav
