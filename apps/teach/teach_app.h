#pragma once
// vmnav-teach's parts (private to apps/teach): the options, the recorded-run
// teach (recorded_run.cpp: --images, --bag; no simulator) and the simulator's
// commands (simulator.cpp, or none: no_simulator.cpp when VMNAV_BUILD_SIM=OFF).

#include <string>
#include <vector>

#include "common/bag_option.h"
#include "common/world_name.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/robot/drive.h"
#include "vmnav/teach/stream_recording.h"
#include "vmnav/teach/teach_pipeline.h"

namespace vmnav::teach_app {

/// vmnav-teach's options, as parsed.
struct Args {
  app::WorldName world;
  std::string paths = "default";
  std::string camera = "perspective";
  std::string out = "out/memory";
  std::string tracker = "features";
  std::string images;
  std::string odometry;  // TUM file; empty: no odometry
  app::BagArgs bag;
  std::vector<std::string> path_names;  // with --bag: one per bag; empty: the bags' names
  std::string segments;  // with one --bag: the paths as time segments of it (robot/run_segments.h)
  std::string truth_topic;  // with --bag: ground-truth poses (evaluation only)
  std::string record_bag;   // simulator: also write the drive to <dir>/<path>.bag
  std::string sensor = "ideal";
  std::vector<std::string> only;
  std::uint64_t seed = 1;
  double speed = 0.0;
  double rate = 30.0;  // (Hz)
  double steering_noise = 0.0;  // (1/m)
};

/// The options only the simulator reads (given without it: exit 2).
inline const std::vector<std::string> kSimulatorOptions = {"--world",  "--paths",          "--path",
                                                           "--speed",  "--steering-noise", "--sensor",
                                                           "--record-bag", "--truth-topic"};

/// What vmnav-teach does with the simulator (vmnav::eval).
struct SimulatorCommands {
  /// Drives the taught paths in the simulator and writes the memory and its
  /// ground truth; returns the exit code.
  int (*teach)(const Args& a, const CameraRig& rig, const TeachOptions& topt);
  /// Writes the ground truth of a memory taught from bags (--truth-topic, one
  /// pose list per recorded path, poses of the world) beside `out`; returns
  /// the directory written.
  std::string (*saveBagTruth)(const VisualMemory& memory, const std::vector<RecordedPath>& recorded,
                              const std::vector<std::vector<Odometry>>& truth, const std::string& out);
};

/// The simulator's commands; nullptr when vmnav is built without the simulator.
const SimulatorCommands* simulatorCommands();

/// Teaches from the recorded image directories of --images (one path per sub-directory).
int teachImages(const Args& a, const CameraRig& rig, const TeachOptions& topt);
/// Teaches from the bags of --bag (one path per bag).
int teachBags(const Args& a, CameraRig rig, const TeachOptions& topt);
/// Saves the memory to `out` (atomically) and writes its graph beside it.
void saveOutputs(const VisualMemory& memory, const std::string& out);

}  // namespace vmnav::teach_app
