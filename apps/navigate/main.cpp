// vmnav-navigate: follow a visual route to a goal key image, in the simulator or
// on a recorded image sequence (docs/design.md §6). Exit codes: 0 goal reached,
// 1 mission failed, 2 bad input. The options and the dispatch; the replay of
// recorded runs is recorded_run.cpp, the simulator's simulator.cpp
// (navigate_app.h).

#include <cmath>
#include <iostream>

#include "common/app_util.h"
#include "common/simulator_commands.h"
#include "navigate/navigate_app.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/memory/virtual_memory.h"
#include "vmnav/navigate/goal.h"

using namespace vmnav;
using namespace vmnav::navigate_app;

namespace {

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
                 "camera file or preset (perspective, catadioptric) used by navigation; default: the memory's. "
                 "A calibration of the memory's camera, or another camera (model, size, field of view, place on the "
                 "robot): the memory is then seen through virtual views (docs/design.md §2.11)");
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
  const SimulatorCommands* sim = simulatorCommands();
  if (!sim) {
    app::refuseSimulatorOptions(cli, kSimulatorOptions);
    if (!replay) throw InputError(app::kNoSimulator);
  }

  // Load and validate every input before anything is written.
  VisualMemory memory = loadMemory(a.memory);
  CameraRig nav_rig = a.camera.empty() ? memory.rig : loadCameraRig(a.camera);
#ifdef VMNAV_WITH_ROSBAG
  if (!a.bag.camera_info_topic.empty())
    nav_rig.camera = cameraFromPinhole(readBagCameraInfo(a.bag.bags.front(), a.bag.camera_info_topic),
                                       a.bag.bags.front() + " " + a.bag.camera_info_topic);
#endif
  NavigatorOptions nopt = a.method.options();
  // Another camera than the memory's (docs/design.md §2.11): the key images
  // seen through it, or its frames seen through the memory's camera.
  MixedCameraPlan plan;
  if (!a.camera.empty()) plan = planMixedCameras(memory, nav_rig);
  if (plan.mode != MixedCameraMode::kNone) {
    std::cout << plan.describe() << " (memory '" << memory.rig.name << "', robot '" << nav_rig.name << "')\n";
    if (plan.current_view && replay)
      throw InputError(a.camera, "", "a replay with another camera than the memory's, seen through the memory's "
                                     "camera, is not supported yet");
    if (plan.key_views) memory = std::move(plan.key_views->memory);
    nopt.key_rMc = plan.key_rMc;
  }
  const CameraRig& checked_rig = plan.mode == MixedCameraMode::kNone ? nav_rig : plan.navigator_rig;
  if (checked_rig.camera.width() != memory.rig.camera.width() ||
      checked_rig.camera.height() != memory.rig.camera.height())
    throw InputError(a.camera, "", "camera image size differs from the memory's key images");
  nopt.tracker = parseTrackerKind(a.tracker);
  nopt.controller = parseControllerKind(a.controller);
  nopt.control.speed = a.speed;
  nopt.control.convergence_distance = a.convergence;
  nopt.mission_timeout = a.timeout;
  nopt.route.switch_distance = a.switch_distance;
  nopt.seed = a.seed;
  nopt.validate();
  if (sim) sim->checkOptions(a);
  if (a.bag.given()) return replayBag(a, memory, nav_rig, nopt);
  if (!a.images.empty())
    return replayImages(a, memory, nav_rig, nopt,
                        !a.goal.empty() ? resolveGoal(memory, a.goal) : defaultReplayGoal(memory, a.images));
  return sim->navigate(a, memory, nav_rig, nopt, plan);
}

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-navigate", [&] { return run(argc, argv); }); }
