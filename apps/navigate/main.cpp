// vmnav-navigate: follow a visual route to a goal key image, in the simulator or
// on a recorded image sequence (docs/design.md §6). Exit codes: 0 goal reached,
// 1 mission failed, 2 bad input.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "common/app_util.h"
#include "common/bag_option.h"
#include "common/method_options.h"
#include "common/world_option.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/robot/run_replay.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/eval/mission_log.h"
#include "vmnav/core/output_dir.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/navigate/goal.h"
#include "vmnav/navigate/mission_loop.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

struct Args {
  app::WorldArgs world;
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
  double timeout = 600.0;
  double speed = 0.2;
  double convergence = 0.3;
  double rate = 30.0;
  double noise = 0.0;
  double switch_distance = 0.25;
};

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

/// Replays `frames` (with `odometry`, may be nullptr; `count`: frames in it, for the progress).
int runReplay(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
              int goal, ImageSource& frames, const OdometryTrack* odometry, std::size_t count) {
  RunReplay drive(frames, odometry);  // the frames, and the odometry at each one's time
  Navigator navigator(memory, nav_rig, nopt);
  navigator.setGoal(goal);
  OutputDir out(a.out);
  MissionLogWriter log(out.file("log.csv"));
  std::ofstream cmds(out.file("commands.csv"));
  cmds << "time_s,frame,v_mps,omega_radps\n" << std::setprecision(9);
  MissionEvaluator eval(memory, nullptr);
  app::Progress progress(app::stderrIsTerminal());
  const auto t0 = std::chrono::steady_clock::now();
  runMission(drive, drive, navigator, [&](const Frame& f, const NavigationStepReport& r) {
    log.write(r, {});
    cmds << r.timestamp << ',' << r.frame_index << ',' << r.command.v << ',' << r.command.omega << '\n';
    eval.add(r, std::nullopt, drive.odometry());
    progress.show("frame " + std::to_string(f.index) + "/" + std::to_string(count) + "  " +
                  toString(r.phase) + "  target " + std::to_string(r.target_key));
  });
  progress.done();
  log.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MissionSummary s = eval.summarize(navigator, goal, wall);
  s.camera = nav_rig.name;
  std::ofstream(out.file("summary.json")) << s.toJson() << "\n";
  out.commit();
  printSummary(s, a.out);
  std::cout << "  commands it would have sent: " << a.out << "/commands.csv\n";
  return s.success ? 0 : 1;
}

int runOffline(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt,
               int goal) {
  ImageSequenceOptions sopt;
  sopt.rate = a.rate;
  sopt.expected_width = nav_rig.camera.width();
  sopt.expected_height = nav_rig.camera.height();
  ImageSequenceSource source(a.images, sopt);
  return runReplay(a, memory, nav_rig, nopt, goal, source, nullptr, source.files().size());
}

/// Replays the bag: opened and checked before the goal is resolved (by default
/// the path named like the bag's file).
int runBag(const Args& a, const VisualMemory& memory, const CameraRig& nav_rig, const NavigatorOptions& nopt) {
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

int run(int argc, char** argv) {
  Args a;
  CLI::App cli{"vmnav-navigate: follow a visual route through a visual memory to a goal key image.\n"
               "Runs in the simulator by default; --images replays a recorded sequence instead.",
               "vmnav-navigate"};
  a.world.add(cli);
  a.world.addChange(cli);
  cli.add_option("--memory", a.memory, "visual memory directory (written by vmnav-teach)")->capture_default_str();
  cli.add_option("--start", a.start,
                 "true start pose x,y,yaw_deg in the world (m, m, deg); default: 0.2 m to the left of and "
                 "10 deg off the world's spawn pose (the start of path P0 in the default world)");
  cli.add_option("--goal", a.goal,
                 "goal: key image id, PATH:INDEX (e.g. P1:-1, P1:mid) or an image file; default: P1:2 in the "
                 "simulator; with --images, the last key image of the path named like the image directory, "
                 "or of the memory's only path");
  cli.add_option("--out", a.out, "run directory for log.csv, summary.json, plots")->capture_default_str();
  cli.add_option("--camera", a.camera,
                 "camera file or preset (perspective, catadioptric) used by navigation; default: the memory's");
  cli.add_option("--tracker", a.tracker, "correspondence source: features or pattern")->capture_default_str();
  cli.add_option("--controller", a.controller, "steering law: chained (the method) or bearing (baseline)")
      ->capture_default_str();
  a.method.add(cli);
  cli.add_option("--images", a.images, "replay this recorded image directory instead of simulating");
  a.bag.add(cli, false,
            "replay this ROS 1 bag of a robot run instead of simulating, as --images does: images of "
            "--image-topic, and with --odom-topic its odometry for dead reckoning");
  cli.add_option("--groundtruth", a.groundtruth, "teach ground truth directory (evaluation only)");
  cli.add_flag("--no-groundtruth", a.no_groundtruth, "ignore the teach ground truth");
  cli.add_flag("--pipelined", a.pipelined,
               "simulate the next frame while the navigator works: each command acts one camera period "
               "(1/rate) later, as a robot's processing latency; default: every command acts at once");
  cli.add_option("--seed", a.seed, "seed of every random effect")->capture_default_str();
  cli.add_flag("--video", a.video, "write video.avi: camera view, tracked features, target key image");
  cli.add_option("--timeout", a.timeout, "mission timeout (s)")->capture_default_str();
  cli.add_option("--speed", a.speed, "cruise speed V (m/s)")->capture_default_str();
  cli.add_option("--convergence-distance", a.convergence, "controller convergence distance L (m)")
      ->capture_default_str();
  cli.add_option("--rate", a.rate, "camera frame rate (Hz)")->capture_default_str();
  cli.add_option("--switch-distance", a.switch_distance,
                 "a key image counts as reached this far before it (m): the next one becomes the target")
      ->capture_default_str();
  cli.add_option("--noise", a.noise, "simulated constant sensor noise std (gray levels)")->capture_default_str();
  cli.add_option("--sensor", a.sensor,
                 "simulated camera sensor (docs/design.md §7.1): ideal, or realistic (the default lens's "
                 "vignetting, shot and read noise, auto-exposure); pass the one the memory was taught with (the lens "
                 "is the camera's, the same at teach and repeat)")
      ->capture_default_str();
  if (int rc = app::parseOptions(cli, argc, argv); rc >= 0) return rc;

  if (a.bag.given() && !a.images.empty()) throw InputError("--bag", "", "give --images or --bag, not both");
  if (a.bag.bags.size() > 1) throw InputError("--bag", "", "a replay reads one bag, given " +
                                                         std::to_string(a.bag.bags.size()));
  if (!a.bag.given() && (!a.bag.odom_topic.empty() || !a.bag.camera_info_topic.empty()))
    throw InputError("--odom-topic/--camera-info-topic", "", "need --bag");
  a.bag.requireSupport();
  const bool replay = !a.images.empty() || a.bag.given();

  // Load and validate every input before anything is written.
  VisualMemory memory = loadMemory(a.memory);
  CameraRig nav_rig = a.camera.empty() ? memory.rig : loadCameraRig(a.camera);
#ifdef VMNAV_WITH_ROSBAG
  if (!a.bag.camera_info_topic.empty())
    nav_rig.camera = cameraFromPinhole(readBagCameraInfo(a.bag.bags.front(), a.bag.camera_info_topic),
                                       a.bag.bags.front() + " " + a.bag.camera_info_topic);
#endif
  if (nav_rig.camera.width() != memory.rig.camera.width() || nav_rig.camera.height() != memory.rig.camera.height())
    throw InputError(a.camera, "", "camera image size differs from the memory's key images");
  NavigatorOptions nopt = a.method.options();
  nopt.tracker = parseTrackerKind(a.tracker);
  nopt.controller = parseControllerKind(a.controller);
  nopt.control.speed = a.speed;
  nopt.control.convergence_distance = a.convergence;
  nopt.mission_timeout = a.timeout;
  nopt.route.switch_distance = a.switch_distance;
  nopt.seed = a.seed;
  nopt.validate();
  const SensorModel sensor = parseSensorModel(a.sensor, "--sensor");
  // The world is only read in simulation; check it before the goal so that a bad
  // world file is reported as such.
  std::optional<World> world_file;
  if (!replay) world_file = a.world.load();
  if (a.bag.given()) return runBag(a, memory, nav_rig, nopt);
  const int goal = !a.goal.empty() ? resolveGoal(memory, a.goal)
                   : !replay       ? resolveGoal(memory, "P1:2")
                                   : defaultReplayGoal(memory, a.images);

  if (!a.images.empty()) return runOffline(a, memory, nav_rig, nopt, goal);

  const World& world = *world_file;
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
  cfg.sim_rig = memory.rig;
  cfg.nav_rig = nav_rig;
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

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-navigate", [&] { return run(argc, argv); }); }
