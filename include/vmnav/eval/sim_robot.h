#pragma once
/// @file
/// The simulator as a robot that a navigator in another process drives (a
/// middleware node's simulator, docs/design.md §3.3): frames and odometry out,
/// commands in, in lock-step with the navigator or in real time, and the
/// mission evaluated on the ground truth from the navigator's status lines.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/velocity_command.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/session_status.h"
#include "vmnav/robot/drive.h"
#include "vmnav/sim/pipelined_sim.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// Everything a SimRobot needs.
struct SimRobotConfig {
  const World* world = nullptr;  ///< required; must outlive the robot
  CameraRig rig;                 ///< the camera the simulator renders with (the true one)
  Pose2D start;                  ///< true start pose (m, m, rad)
  Simulator::Options simulator;  ///< world, robot and camera simulation (camera_rate: the frame rate)
  /// Evaluation only (may be null): the memory the navigator follows, to
  /// evaluate the mission; with `truth`, the errors against the ground truth.
  /// Both must outlive the robot.
  const VisualMemory* memory = nullptr;
  const TeachGroundTruth* truth = nullptr;  ///< evaluation only (may be null)
  std::string out_dir;  ///< where summary.json and repeated.tum go at finish(); empty: none
  /// Lock-step with the navigator: each frame's command is the one its status
  /// line reports (SessionStatus::v, omega: the command sent for that frame,
  /// every digit), applied at the next capture(); command() only records what
  /// came. false: real time, command() applies at once.
  bool lockstep = false;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// One frame of the simulated camera, with the odometry read at it.
struct SimRobotFrame {
  double time = 0.0;  ///< (s) simulated time of the frame
  cv::Mat image;      ///< 8-bit gray; empty when the frame is dropped
  Odometry odometry;  ///< wheel odometry at the frame (what a robot's base reports; drifts)
  Pose2D wPr;         ///< ground truth (evaluation only, m, m, rad)
};

/// A simulated robot served to a navigator elsewhere. Each capture() advances
/// the physics by one camera period with the command in effect, then renders:
/// in lock-step (one frame, one step, one command) this is the in-process
/// mission's loop (runSimMission(), sequential), bit for bit on the robot's
/// side. report() gives the navigator's status line of a frame, which the
/// evaluation needs; finish() brings the robot to rest and summarizes as
/// runSimMission() does. Not thread-safe.
class SimRobot {
 public:
  /// Builds the simulator, the robot at rest at `config.start`. Throws
  /// InputError on a bad configuration.
  explicit SimRobot(const SimRobotConfig& config);
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  /// The next frame: one camera period of physics, then the image.
  SimRobotFrame capture();
  /// A command from the navigator (m/s, rad/s): in real time applied at once
  /// and held until the next one; in lock-step recorded for answered().
  void command(const VelocityCommand& command);
  /// The navigator's status line `status` on the frame of simulated time
  /// `frame_time` (s; the status's stamp on the simulator's clock). Matched to
  /// the nearest frame captured and not yet reported, within half a camera
  /// period; false (and nothing recorded) when there is none. A status of the
  /// mission's end (SessionStatus::finished()) makes finished() true.
  bool report(const SessionStatus& status, double frame_time);
  /// Lock-step: the last frame captured has its status reported, and a command
  /// equal to the one that status reports came since it was captured (true
  /// before the first capture). capture() then applies it.
  bool answered() const;
  /// The navigator reported the end of its mission.
  bool finished() const;
  /// The last status reported (nullopt before one).
  const std::optional<SessionStatus>& lastStatus() const;
  /// Frames captured so far.
  int frames() const;
  /// Frames whose status was reported.
  int reportedFrames() const;

  /// Ends the mission: a zero command, the robot brought to rest (0.2 s), the
  /// final errors measured on it, and the summary (summary.json and
  /// repeated.tum in `out_dir`) from the last status reported. Requires a
  /// memory; throws InputError without one, or when a status names key images
  /// the memory does not have.
  MissionSummary finish();

  /// The simulator (ground truth, options).
  const Simulator& simulator() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
