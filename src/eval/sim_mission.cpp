#include "vmnav/eval/sim_mission.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "vmnav/core/error.h"
#include "vmnav/eval/mission_log.h"
#include "vmnav/robot/virtual_view_source.h"
#include "vmnav/eval/mission_video.h"
#include "vmnav/eval/plots.h"
#include "vmnav/navigate/mission_loop.h"
#include "vmnav/sim/pipelined_sim.h"
#include "vmnav/sim/sim_image_source.h"

namespace fs = std::filesystem;

namespace vmnav {

Pose2D defaultMissionStart(const World& world) {
  const Pose2D& sp = world.spawn;
  return {sp.x - 0.2 * std::sin(sp.yaw), sp.y + 0.2 * std::cos(sp.yaw), sp.yaw + 10.0 * M_PI / 180.0};
}

SimMissionResult runSimMission(const SimMissionConfig& cfg) {
  if (!cfg.world) throw InputError("mission", "world", "no world given");
  if (!cfg.memory) throw InputError("mission", "memory", "no memory given");
  const auto wall0 = std::chrono::steady_clock::now();

  Simulator sim(*cfg.world, cfg.sim_rig, cfg.simulator);
  sim.reset(cfg.start);
  std::optional<SimImageSource> seq_source;
  std::optional<SimDrive> seq_drive;
  std::optional<PipelinedSimStream> stream;
  if (cfg.pipelined) {
    stream.emplace(sim);
  } else {
    seq_source.emplace(sim);
    seq_drive.emplace(sim);
  }
  ImageSource& rendered = stream ? static_cast<ImageSource&>(*stream) : *seq_source;
  std::optional<VirtualViewSource> seen;
  if (cfg.current_view) seen.emplace(rendered, *cfg.current_view);
  ImageSource& source = seen ? static_cast<ImageSource&>(*seen) : rendered;
  Drive& drive = stream ? static_cast<Drive&>(*stream) : *seq_drive;
  // The simulator's state at the frame being evaluated.
  auto currentState = [&]() { return stream ? stream->state() : frameState(sim); };
  Navigator navigator(*cfg.memory, cfg.nav_rig, cfg.navigator);
  navigator.setGoal(cfg.goal_key);

  MissionEvaluator evaluator(*cfg.memory, cfg.truth);
  std::optional<MissionLogWriter> log;
  std::unique_ptr<MissionVideoWriter> video;
  if (!cfg.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(cfg.out_dir, ec);
    if (ec) throw InputError(cfg.out_dir, "", "cannot create output directory: " + ec.message());
    log.emplace((fs::path(cfg.out_dir) / "log.csv").string());
  }
  if (!cfg.video_path.empty()) video = std::make_unique<MissionVideoWriter>(cfg.video_path, cfg.simulator.camera_rate);

  std::vector<StampedPose> repeated;
  std::vector<double> switch_times;
  bool collided = false;
  double gain_min = 0.0, gain_max = 0.0;
  bool have_gain = false;
  auto on_frame = [&](const Frame& frame, const NavigationStepReport& report) {
    // The navigator (re)plans exactly when it localizes: the taught segments of
    // every route it follows count for the lateral error.
    if (report.route_planned) evaluator.setRoute(navigator.route());
    const SimFrameState st = currentState();
    const Pose2D wPr = st.wPr;
    collided = collided || st.collided;
    if (!frame.image.empty()) {
      gain_min = have_gain ? std::min(gain_min, st.exposure_gain) : st.exposure_gain;
      gain_max = have_gain ? std::max(gain_max, st.exposure_gain) : st.exposure_gain;
      have_gain = true;
    }
    evaluator.add(report, wPr, st.odometry);
    repeated.push_back({frame.timestamp, st.wMr});
    if (report.switched) switch_times.push_back(report.timestamp);
    if (log) {
      LogTruth truth;
      if (cfg.truth) {
        truth.wPr = wPr;
        if (report.target_key >= 0) truth.state = evaluator.trueState(report.target_key, wPr);
        truth.lateral = evaluator.lateralError(wPr);
      }
      log->write(report, truth);
    }
    if (video && !frame.image.empty()) {
      cv::Mat key;
      if (report.target_key >= 0) key = cfg.memory->keyImage(report.target_key).image;
      video->write(frame.image, key, report);
    }
    if (cfg.on_frame) cfg.on_frame(report);
  };
  const StopReason reason = runMission(source, drive, navigator, on_frame);
  if (stream) {
    // The period simulated after the last frame ran with the command before the
    // stop; the stop is in force from here on.
    stream->finish();
    sim.setCommand({0.0, 0.0});
  }
  // Let the robot come to rest on the last command (a stop) before measuring.
  for (int i = 0; i < 20; ++i) sim.advance(0.01);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  SimMissionResult result;
  result.stop_reason = reason;
  result.collided = collided || sim.collided();  // also while coming to rest
  if (have_gain) {
    result.exposure_gain_min = gain_min;
    result.exposure_gain_max = gain_max;
  }
  // The final errors are measured on the robot at rest.
  NavigationStepReport rest;
  rest.timestamp = sim.time();
  evaluator.add(rest, sim.groundTruthPose(), sim.odometry());
  result.summary = evaluator.summarize(navigator, cfg.goal_key, wall);
  result.summary.camera = cfg.nav_rig.name;
  if (!cfg.mixed_cameras.empty()) {
    result.summary.mixed_cameras = cfg.mixed_cameras;
    result.summary.memory_camera = cfg.memory_camera;
    result.summary.robot_camera = cfg.sim_rig.name;
  }
  result.summary.command_latency_s = cfg.pipelined ? 1.0 / cfg.simulator.camera_rate : 0.0;

  if (!cfg.out_dir.empty()) {
    log->close();
    const fs::path dir(cfg.out_dir);
    {
      std::ofstream js(dir / "summary.json");
      js << result.summary.toJson() << "\n";
      if (!js) throw InputError((dir / "summary.json").string(), "", "write error");
    }
    writeTum((dir / "repeated.tum").string(), repeated);
    std::vector<PlotPolyline> taught;
    std::vector<PlotKeyPose> keys;
    if (cfg.truth) {
      std::set<int> paths;
      for (const RouteStep& st : navigator.route().steps) paths.insert(st.path_id);
      std::vector<StampedPose> taught_all;
      for (int pid : paths) {
        auto it = cfg.truth->trajectories.find(pid);
        if (it == cfg.truth->trajectories.end()) continue;
        PlotPolyline line;
        line.label = "taught " + cfg.memory->path(pid).name;
        for (const StampedPose& p : it->second) {
          line.points.push_back(toPose2D(p.wMr));
          taught_all.push_back(p);
        }
        taught.push_back(std::move(line));
      }
      writeTum((dir / "taught.tum").string(), taught_all);
      for (const RouteStep& st : navigator.route().steps) {
        auto k = cfg.truth->key_images.find(st.key_id);
        if (k != cfg.truth->key_images.end()) keys.push_back({st.key_id, k->second.wPr});
      }
    }
    if (cfg.write_plots) {
      PlotPolyline rep;
      rep.label = "repeated";
      for (const StampedPose& p : repeated) rep.points.push_back(toPose2D(p.wMr));
      std::string err;
      if (!writeErrorsPlot(cfg.out_dir, switch_times, cfg.truth != nullptr,
                           "vmnav-navigate: errors along the route (" + result.summary.stop_reason + ")", &err))
        result.plot_error = err;
      if (!writeTopView(cfg.out_dir, "trajectory", cfg.world, taught, {rep}, keys,
                        "vmnav-navigate: taught vs repeated (top view)", &err))
        result.plot_error = err;
    }
  }
  return result;
}

}  // namespace vmnav
