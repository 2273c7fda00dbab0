// vmnav-navigate on a recorded robot run (--images, --bag): replays the frames
// through the navigator and writes the commands it would have sent; no
// simulator, what a robot-only build (VMNAV_BUILD_SIM=OFF) runs (docs/design.md §6).

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/app_util.h"
#include "navigate/navigate_app.h"
#include "vmnav/navigate/goal.h"
#include "vmnav/navigate/mission_loop.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/robot/run_replay.h"

namespace vmnav::navigate_app {

namespace {

/// The outputs of a replay without the evaluation (vmnav built without the
/// simulator): summary.json of the navigator's own figures.
class NavigatorOnlyOutputs : public ReplayOutputs {
 public:
  void add(const NavigationStepReport& r, const Odometry& odometry) override {
    ++frames_;
    if (t0_ < 0) t0_ = r.timestamp;
    t1_ = r.timestamp;
    sum_ms_ += r.frame_ms;
    max_ms_ = std::max(max_ms_, r.frame_ms);
    if (r.target_key >= 0 && (targeted_.empty() || targeted_.back() != r.target_key)) targeted_.push_back(r.target_key);
    if (last_) distance_ += std::hypot(odometry.oPr.x - last_->oPr.x, odometry.oPr.y - last_->oPr.y);
    last_ = odometry;
  }
  bool finish(const Navigator& navigator, int goal, double wall_time_s, const std::string& camera,
              OutputDir& out) override {
    success_ = navigator.stopReason() == StopReason::kGoalReached;
    stop_reason_ = toString(navigator.stopReason());
    relocalizations_ = navigator.relocalizations();
    nlohmann::json j;
    j["success"] = success_;
    j["stop_reason"] = stop_reason_;
    j["goal_key"] = goal;
    j["route_keyimages"] = targeted_;
    j["relocalizations"] = relocalizations_;
    j["frames"] = frames_;
    j["mission_time_s"] = missionTime();
    j["wall_time_s"] = wall_time_s;
    j["distance_m"] = distance_;
    j["has_ground_truth"] = false;
    j["mean_frame_ms"] = frames_ > 0 ? sum_ms_ / frames_ : 0.0;
    j["max_frame_ms"] = max_ms_;
    j["tracker"] = toString(navigator.options().tracker);
    j["controller"] = toString(navigator.options().controller);
    j["method"] = navigator.options().method;
    j["camera"] = camera;
    std::ofstream(out.file("summary.json")) << j.dump(2) << "\n";
    return success_;
  }
  void print(const std::string& out) const override {
    std::cout << std::fixed << std::setprecision(4)
              << "mission: " << (success_ ? "goal reached" : "FAILED (" + stop_reason_ + ")") << "\n"
              << "  route: " << targeted_.size() << " key images, " << distance_ << " m travelled (odometry) in "
              << std::setprecision(1) << missionTime() << " s, " << relocalizations_ << " relocalizations\n"
              << std::setprecision(2) << "  frame time: mean " << (frames_ > 0 ? sum_ms_ / frames_ : 0.0)
              << " ms, max " << max_ms_ << " ms\n"
              << "  outputs: " << out << "/{summary.json,commands.csv}\n";
  }

 private:
  double missionTime() const { return t0_ >= 0 ? t1_ - t0_ : 0.0; }
  int frames_ = 0;
  double t0_ = -1, t1_ = 0;  // first and last frame (s)
  double sum_ms_ = 0, max_ms_ = 0;  // navigator step times (ms)
  double distance_ = 0;  // by odometry (m)
  std::optional<Odometry> last_;
  std::vector<int> targeted_;
  bool success_ = false;
  std::string stop_reason_;
  int relocalizations_ = 0;
};

/// Replays `frames` (with `odometry`, may be nullptr; `count`: frames in it, for the progress).
int runReplay(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
              int goal, ImageSource& frames, const OdometryTrack* odometry, std::size_t count) {
  RunReplay drive(frames, odometry);  // the frames, and the odometry at each one's time
  Navigator navigator(memory, nav_rig, nopt);
  navigator.setGoal(goal);
  OutputDir out(a.out);
  const SimulatorCommands* sim = simulatorCommands();
  std::unique_ptr<ReplayOutputs> outputs =
      sim ? sim->replayOutputs(memory, out) : std::make_unique<NavigatorOnlyOutputs>();
  std::ofstream cmds(out.file("commands.csv"));
  cmds << "time_s,frame,v_mps,omega_radps\n" << std::setprecision(9);
  app::Progress progress(app::stderrIsTerminal());
  const auto t0 = std::chrono::steady_clock::now();
  runMission(drive, drive, navigator, [&](const Frame& f, const NavigationStepReport& r) {
    cmds << r.timestamp << ',' << r.frame_index << ',' << r.command.v << ',' << r.command.omega << '\n';
    outputs->add(r, drive.odometry());
    progress.show("frame " + std::to_string(f.index) + "/" + std::to_string(count) + "  " +
                  toString(r.phase) + "  target " + std::to_string(r.target_key));
  });
  progress.done();
  cmds.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool success = outputs->finish(navigator, goal, wall, nav_rig.name, out);
  out.commit();
  outputs->print(a.out);
  std::cout << "  commands it would have sent: " << a.out << "/commands.csv\n";
  return success ? 0 : 1;
}

}  // namespace

int replayImages(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
                 int goal) {
  ImageSequenceOptions sopt;
  sopt.rate = a.rate;
  sopt.expected_width = nav_rig.camera.width();
  sopt.expected_height = nav_rig.camera.height();
  ImageSequenceSource source(a.images, sopt);
  return runReplay(a, memory, nav_rig, nopt, goal, source, nullptr, source.files().size());
}

/// The bag is opened and checked before the goal is resolved (by default the
/// path named like the bag's file).
int replayBag(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt) {
  a.bag.requireSupport();
#ifdef VMNAV_WITH_ROSBAG
  BagRunOptions bopt;
  bopt.image_topic = a.bag.image_topic;
  bopt.odometry_topic = a.bag.odom_topic;
  bopt.expected_width = nav_rig.camera.width();
  bopt.expected_height = nav_rig.camera.height();
  BagRun run(a.bag.bags.front(), bopt);
  const int goal = !a.goal.empty() ? resolveGoal(memory, a.goal)
                                   : defaultReplayGoal(memory, app::BagArgs::pathName(run.path()));
  const OdometryTrack* track = run.odometry() ? &*run.odometry() : nullptr;
  return runReplay(a, memory, nav_rig, nopt, goal, run, track, static_cast<std::size_t>(run.imageCount()));
#else
  (void)memory, (void)nav_rig, (void)nopt;
  return 2;
#endif
}

}  // namespace vmnav::navigate_app
