#pragma once
/// @file
/// Teach in the simulator: drive each path with the scripted "human" driver,
/// record key images, build the memory, and keep the ground truth apart.

#include <functional>
#include <string>
#include <vector>

#include "vmnav/eval/ground_truth.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/scripted_driver.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"
#include "vmnav/teach/teach_pipeline.h"

namespace vmnav {

/// Everything a simulated teach session needs.
struct SimTeachConfig {
  const World* world = nullptr;       ///< required
  CameraRig rig;                      ///< the robot's camera
  std::vector<TaughtPath> paths;      ///< driven in order
  TeachOptions teach;              ///< key image selection
  Simulator::Options simulator;    ///< world, robot and camera simulation
  ScriptedDriver::Options driver;  ///< how the taught paths are driven
  double max_path_time = 600.0;       ///< give up on a path after this simulated time (s)
  /// Progress: path name, fraction of its length driven, key images so far.
  std::function<void(const std::string&, double, int)> on_progress;
  /// Every frame as the teach records it (e.g. to write the drive to a bag): the
  /// path's index in `paths`, the frame, the simulated wheel odometry fed with it,
  /// and the true robot pose then (m, m, rad; evaluation only).
  std::function<void(std::size_t, const Frame&, const Odometry&, const Pose2D&)> on_frame;
};

/// What a simulated teach session gives.
struct SimTeachResult {
  VisualMemory memory;      ///< the memory built
  TeachGroundTruth truth;   ///< evaluation only: never saved inside the memory
  TeachReport report;                  ///< per-path summary, junctions, connectivity
  std::vector<RecordedPath> recorded;  ///< the key images as recorded, per path
  double simulated_time_s = 0.0;       ///< total simulated time (s)
};

/// Drives every path and builds the memory. Throws InputError on bad input, and
/// when the driver cannot finish a path (collision, time limit).
SimTeachResult runSimTeach(const SimTeachConfig& config);

/// The ground truth of a teach from the robot's true poses along each path:
/// `dense[i]` (time order) is recorded path `recorded[i]`'s trajectory, which
/// became path `memory.paths()[i]`; each key image gets the first pose at or
/// after its time (the last one after the end). A path without poses gets
/// neither trajectory nor key image poses. `world` and `sensor` are left empty.
TeachGroundTruth teachGroundTruthOf(const VisualMemory& memory, const std::vector<RecordedPath>& recorded,
                                    const std::vector<std::vector<StampedPose>>& dense);

/// Writes the top view of the taught paths with every key image pose
/// (`<dir>/topview.png` and its gnuplot script). Returns false with `error` set
/// when the plot could not be drawn.
bool writeTeachTopView(const std::string& dir, const World& world, const VisualMemory& memory,
                       const TeachGroundTruth& truth, std::string* error = nullptr);

}  // namespace vmnav
