#pragma once
// vmnav-navigate's parts (private to apps/navigate): the options, the replay of
// recorded runs (recorded_run.cpp: --images, --bag; no simulator) and the
// simulator's commands (simulator.cpp, or none: no_simulator.cpp when
// VMNAV_BUILD_SIM=OFF).

#include <memory>
#include <string>
#include <vector>

#include "common/bag_option.h"
#include "common/method_options.h"
#include "common/world_name.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/output_dir.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/memory/virtual_memory.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/robot/drive.h"

namespace vmnav::navigate_app {

/// vmnav-navigate's options, as parsed.
struct Args {
  app::WorldName world;
  std::string memory = "out/memory";
  std::string start;  // empty: the mission default
  std::string goal;  // empty: the simulator's P1:2, a replay's defaultReplayGoal()
  std::string out = "out/run";
  std::string camera;  // empty: the memory's camera
  std::string tracker = "features";
  std::string controller = "chained";
  std::string sensor = "ideal";
  app::MethodArgs method;
  std::string images;
  app::BagArgs bag;
  std::string groundtruth;  // empty: <memory>_groundtruth when it exists
  std::uint64_t seed = 1;
  bool video = false;
  bool no_groundtruth = false;
  bool pipelined = false;
  double timeout = 600.0;  // (s)
  double speed = 0.2;  // (m/s)
  double convergence = 0.3;  // (m)
  double rate = 30.0;  // (Hz)
  double noise = 0.0;  // (gray levels)
  double switch_distance = 0.25;  // (m)
};

/// The options only the simulator reads (given without it: exit 2).
inline const std::vector<std::string> kSimulatorOptions = {
    "--world", "--world-change", "--start", "--groundtruth", "--no-groundtruth", "--pipelined", "--video", "--noise", "--sensor"};

/// What a replay writes besides commands.csv, frame by frame and at the end.
class ReplayOutputs {
 public:
  virtual ~ReplayOutputs() = default;
  /// Records one navigator step; `odometry`: the run's at its frame.
  virtual void add(const NavigationStepReport& report, const Odometry& odometry) = 0;
  /// After the run, before `out` is committed: writes the summary into `out`;
  /// `wall_time_s`: the run's processing time (s); returns whether the goal was reached.
  virtual bool finish(const Navigator& navigator, int goal, double wall_time_s, const std::string& camera,
                      OutputDir& out) = 0;
  /// Prints the summary (after finish()) of the run written to `out`.
  virtual void print(const std::string& out) const = 0;
};

/// What vmnav-navigate does with the simulator (vmnav::eval).
struct SimulatorCommands {
  /// Checks the simulator's options that are parsed in every mode (--sensor),
  /// throwing InputError as the simulator would.
  void (*checkOptions)(const Args& a);
  /// Runs the mission in the simulator (world, start, goal from `a`); returns the exit code.
  /// `nav_rig`: the robot's camera as calibrated; `plan`: how it navigates on
  /// `memory` when it is another camera than the memory's (the simulated robot
  /// then carries `nav_rig`).
  int (*navigate)(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
                  const MixedCameraPlan& plan);
  /// The evaluation's outputs of a replay (log.csv, summary.json of
  /// MissionSummary), writing into `out`.
  std::unique_ptr<ReplayOutputs> (*replayOutputs)(const VisualMemory& memory, OutputDir& out);
};

/// The simulator's commands; nullptr when vmnav is built without the simulator.
const SimulatorCommands* simulatorCommands();

/// Replays the recorded image directory of --images to `goal`; returns the exit code.
int replayImages(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
                 int goal);
/// Replays the bag of --bag (goal: --goal, else the path named like the bag); returns the exit code.
int replayBag(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt);

}  // namespace vmnav::navigate_app
