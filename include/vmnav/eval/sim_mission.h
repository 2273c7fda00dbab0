#pragma once
/// @file
/// One navigation mission in the simulator, with its outputs (docs/design.md §6):
/// `log.csv`, `summary.json`, `errors.png`, `trajectory.png`, TUM trajectories and
/// optionally a video. Used by `vmnav-navigate`, the closed-loop tests and the trials.

#include <functional>
#include <optional>
#include <string>

#include "vmnav/camera/virtual_view.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// Everything one simulated mission needs.
struct SimMissionConfig {
  const World* world = nullptr;          ///< required
  const VisualMemory* memory = nullptr;  ///< required
  const TeachGroundTruth* truth = nullptr;  ///< optional: evaluation only, never seen by the navigator
  CameraRig sim_rig;    ///< the camera the simulator renders with (the true one)
  CameraRig nav_rig;    ///< the camera as calibrated for navigation
  /// Mixed cameras (docs/design.md §2.11): the frames of `sim_rig` warped into
  /// `nav_rig` before the navigator sees them; empty: as rendered.
  std::optional<VirtualView> current_view;
  /// Mixed cameras: how the robot's camera and the memory's were joined ("key
  /// views", "current views"), for the summary; empty: one camera.
  std::string mixed_cameras;
  std::string memory_camera;  ///< mixed cameras: the memory's camera name, for the summary
  Pose2D start;         ///< true start pose of the robot (m, rad)
  int goal_key = -1;    ///< goal key image id
  NavigatorOptions navigator;    ///< the navigator under test
  Simulator::Options simulator;  ///< world, robot and camera simulation
  std::string out_dir;  ///< where outputs go; empty: none written
  bool write_plots = true;  ///< also write errors.png and trajectory.png
  std::string video_path;  ///< empty: no video
  /// Simulate the next frame while the navigator processes the current one
  /// (PipelinedSimStream): each command acts one camera period after the frame
  /// it was computed from, as on a robot whose commands leave after its image
  /// processing. false (default): the simulation waits for each command, which
  /// acts at once (no latency).
  bool pipelined = false;
  /// Called every frame (progress display); may be empty.
  std::function<void(const NavigationStepReport&)> on_frame;
};

/// What a simulated mission gives.
struct SimMissionResult {
  MissionSummary summary;                      ///< what summary.json holds
  StopReason stop_reason = StopReason::kNone;  ///< why the mission ended
  bool collided = false;          ///< the robot touched a wall or box
  /// Lowest and highest exposure gain of the camera over the frames with an
  /// image (dimensionless; 1 without auto-exposure).
  double exposure_gain_min = 1.0;
  double exposure_gain_max = 1.0;  ///< (dimensionless)
  std::string plot_error;         ///< non-empty when a plot could not be drawn
};

/// The default mission's true start pose in `world`: 0.2 m to the left of and
/// 10 deg off the world's spawn pose (the start of the first taught path in the
/// default world) (m, m, rad).
Pose2D defaultMissionStart(const World& world);

/// Runs the mission to its end (goal, failure or timeout) and writes the outputs.
/// Throws InputError on bad configuration.
SimMissionResult runSimMission(const SimMissionConfig& config);

}  // namespace vmnav
