// vmnav-navigate in the simulator: the mission in a simulated world, and the
// evaluation's outputs of a replay (log.csv, summary.json of MissionSummary)
// (docs/design.md §6, §7). Built only with the simulator (VMNAV_BUILD_SIM).

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/app_util.h"
#include "common/world_option.h"
#include "navigate/navigate_app.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/eval/mission_log.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/navigate/goal.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;

namespace vmnav::navigate_app {

namespace {

void printSummary(const MissionSummary& s, const std::string& out) {
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "mission: " << (s.success ? "goal reached" : "FAILED (" + s.stop_reason + ")") << "\n"
            << "  route: " << s.route_keyimages.size() << " key images over " << s.route_paths << " visual paths, "
            << s.distance_m << " m travelled in " << std::setprecision(1) << s.mission_time_s << " s, "
            << s.relocalizations << " relocalizations\n"
            << std::setprecision(4);
  if (s.has_ground_truth)
    std::cout << "  final error: " << s.final_position_error_m * 100 << " cm, " << s.final_heading_error_deg
              << " deg; lateral error along the route: max " << s.max_lateral_error_m * 100 << " cm, rms "
              << s.rms_lateral_error_m * 100 << " cm, held over " << std::defaultfloat
              << MissionEvaluator::kHeldDistance << " m " << std::fixed << s.max_held_lateral_offset_m * 100
              << " cm\n";
  std::cout << std::setprecision(2) << "  frame time: mean " << s.mean_frame_ms << " ms, max " << s.max_frame_ms
            << " ms; real-time factor " << (s.wall_time_s > 0 ? s.mission_time_s / s.wall_time_s : 0.0) << "x";
  if (s.command_latency_s > 0) std::cout << "; command latency " << s.command_latency_s * 1000 << " ms";
  std::cout << "\n";
  if (!out.empty()) std::cout << "  outputs: " << out << "/{summary.json,log.csv,errors.png,trajectory.png}\n";
}

/// A replay's log.csv and summary.json, as a simulated mission's without the ground truth.
class EvaluatedReplayOutputs : public ReplayOutputs {
 public:
  EvaluatedReplayOutputs(const VisualMemory& memory, OutputDir& out)
      : log_(out.file("log.csv")), eval_(memory, nullptr) {}
  void add(const NavigationStepReport& r, const Odometry& odometry) override {
    log_.write(r, {});
    eval_.add(r, std::nullopt, odometry);
  }
  bool finish(const Navigator& navigator, int goal, double wall_time_s, const std::string& camera,
              OutputDir& out) override {
    log_.close();
    summary_ = eval_.summarize(navigator, goal, wall_time_s);
    summary_.camera = camera;
    std::ofstream(out.file("summary.json")) << summary_.toJson() << "\n";
    return summary_.success;
  }
  void print(const std::string& out) const override { printSummary(summary_, out); }

 private:
  MissionLogWriter log_;
  MissionEvaluator eval_;
  MissionSummary summary_;
};

std::unique_ptr<ReplayOutputs> replayOutputs(const VisualMemory& memory, OutputDir& out) {
  return std::make_unique<EvaluatedReplayOutputs>(memory, out);
}

void checkOptions(const Args& a) { (void)parseSensorModel(a.sensor, "--sensor"); }

int navigateInSimulator(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig,
                        const NavigatorOptions& nopt, const MixedCameraPlan& plan) {
  const SensorModel sensor = parseSensorModel(a.sensor, "--sensor");
  // Checked before the goal, so that a bad world file is reported as such.
  const World world = app::loadWorldOption(a.world);
  const int goal = resolveGoal(memory, a.goal.empty() ? std::string("P1:2") : a.goal);
  std::optional<TeachGroundTruth> truth;
  if (!a.no_groundtruth) {
    const std::string gt = a.groundtruth.empty() ? groundTruthDirFor(a.memory) : a.groundtruth;
    if (fs::exists(gt)) truth = loadTeachGroundTruth(gt);
    else if (!a.groundtruth.empty()) throw InputError(gt, "", "ground truth directory not found");
  }
  Pose2D start;
  if (!a.start.empty()) {
    auto v = app::parseNumbers(a.start, "--start", 3);
    start = {v[0], v[1], v[2] * M_PI / 180.0};
  } else {
    start = defaultMissionStart(world);
  }

  SimMissionConfig cfg;
  cfg.world = &world;
  cfg.memory = &memory;
  cfg.truth = truth ? &*truth : nullptr;
  // The simulated robot carries the memory's camera, or, with mixed cameras
  // (docs/design.md §2.11), the one given; the navigator gets the plan's.
  const bool mixed = plan.mode != MixedCameraMode::kNone;
  cfg.sim_rig = mixed ? nav_rig : memory.rig;
  cfg.nav_rig = mixed ? plan.navigator_rig : nav_rig;
  cfg.current_view = plan.current_view;
  if (mixed) {
    cfg.mixed_cameras = toString(plan.mode);
    cfg.memory_camera = plan.memory_camera;
  }
  cfg.start = start;
  cfg.goal_key = goal;
  cfg.navigator = nopt;
  cfg.pipelined = a.pipelined;
  cfg.simulator.seed = a.seed;
  cfg.simulator.camera_rate = a.rate;
  cfg.simulator.effects.noise_sigma = a.noise;
  cfg.simulator.effects.setSensorModel(sensor);
  cfg.simulator.validate();
  // The teach's lens, when its ground truth recorded it: only a note when this
  // run's differs (the run itself never depends on the ground truth).
  if (truth && truth->sensor) {
    const VignettingOptions &taught = truth->sensor->vignetting, &now = cfg.simulator.effects.vignetting;
    if (taught.enabled != now.enabled ||
        (now.enabled && (taught.strength != now.strength || taught.rim_field_angle != now.rim_field_angle)))
      std::cerr << "vmnav-navigate: note: the memory was taught with "
                << (taught.enabled ? "vignetting " + formatValue(taught.strength) : std::string("no vignetting"))
                << ", this run renders "
                << (now.enabled ? "vignetting " + formatValue(now.strength) : std::string("none"))
                << ": a lens changed between teach and repeat (docs/design.md §7.1)\n";
  }
  OutputDir out(a.out);
  cfg.out_dir = out.path();
  if (a.video) cfg.video_path = out.file("video.avi");
  app::Progress progress(app::stderrIsTerminal());
  cfg.on_frame = [&](const NavigationStepReport& r) {
    if (r.frame_index % 10 != 0) return;
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "t=" << r.timestamp << "s  " << toString(r.phase) << "  key "
       << r.target_key << " (" << r.route_position + 1 << "/" << memory.size() << ")  inliers " << r.inliers;
    progress.show(os.str());
  };
  SimMissionResult res = runSimMission(cfg);
  progress.done();
  out.commit();
  printSummary(res.summary, a.out);
  if (!res.plot_error.empty()) std::cerr << "vmnav-navigate: warning: " << res.plot_error << "\n";
  return res.summary.success ? 0 : 1;
}

const SimulatorCommands kCommands{&checkOptions, &navigateInSimulator, &replayOutputs};

}  // namespace

const SimulatorCommands* simulatorCommands() { return &kCommands; }

}  // namespace vmnav::navigate_app
