// vmnav-teach: the human-guided learning stage. Drives the taught paths in the
// simulator (scripted driver) or reads a recorded image sequence, and writes the
// visual memory (docs/design.md §5, §6). Exit codes: 0 done, 1 failure, 2 bad
// input. The options and the dispatch; the recorded-run teach is
// recorded_run.cpp, the simulator's simulator.cpp (teach_app.h).

#include <iostream>

#include "common/app_util.h"
#include "common/simulator_commands.h"
#include "teach/teach_app.h"
#include "vmnav/camera/camera_rig.h"

using namespace vmnav;
using namespace vmnav::teach_app;

namespace {

int run(int argc, char** argv) {
  Args a;
  CLI::App cli{"vmnav-teach: drive the taught paths and build a visual memory of key images.\n"
               "Runs in the simulator by default; --images builds the memory from a recorded sequence.",
               "vmnav-teach"};
  a.world.add(cli);
  cli.add_option("--paths", a.paths,
                 "paths: a name in share/paths (default, corridor_straight) or a file path (with a / or an "
                 "extension); several paths per file")
      ->capture_default_str();
  cli.add_option("--path", a.only, "teach only these paths of the file (repeatable)");
  cli.add_option("--camera", a.camera, "camera file (vmnav YAML, ViSP XML, cv::omnidir YAML) or preset "
                                       "(perspective, catadioptric)")
      ->capture_default_str();
  cli.add_option("--out", a.out, "memory directory to write (replaced atomically)")->capture_default_str();
  cli.add_option("--tracker", a.tracker, "what selects key images: features or pattern")->capture_default_str();
  cli.add_option("--images", a.images,
                 "build the memory from this recorded image directory (one sub-directory per path) instead "
                 "of simulating");
  cli.add_option("--odometry", a.odometry,
                 "with --images: the recorded odometry, a TUM file (timestamp x y z qx qy qz qw per line) on the "
                 "images' clock; gives the key images their odometry and metric plane distances. Images outside "
                 "its time span are skipped with a warning");
  a.bag.add(cli, true,
            "build the memory from this ROS 1 bag of a robot run, one path per bag (repeatable), as --images "
            "with --odometry does from the same data: images of --image-topic, odometry of --odom-topic");
  cli.add_option("--path-name", a.path_names, "with --bag: the name of each bag's path, in order (repeatable); "
                                              "default: the bag's file name without .bag");
  cli.add_option("--segments", a.segments,
                 "with one --bag holding several paths one after another: a YAML file naming each path and its "
                 "span, in s after the bag's first message as rosbag play --start counts them "
                 "(paths: [{name: P0, start: 0, end: 61.5}, ...]; README, \"On a ROS robot\")");
  cli.add_option("--truth-topic", a.truth_topic,
                 "with --bag: a nav_msgs/Odometry topic of true poses in the world (evaluation only, e.g. the "
                 "simulator's, or motion capture), written to <out>_groundtruth");
  cli.add_option("--record-bag", a.record_bag,
                 "in the simulator: also write the drive to <dir>/<path>.bag, one ROS 1 bag per path (images "
                 "mono8 on /camera/image_raw, the simulated odometry on /odom, /camera/camera_info, the true pose "
                 "on /ground_truth; stamps are the simulated time + 1 s)");
  cli.add_option("--seed", a.seed, "seed of every random effect")->capture_default_str();
  cli.add_option("--speed", a.speed, "driving speed (m/s); 0: the path file's, else 0.2")->capture_default_str();
  cli.add_option("--rate", a.rate, "camera frame rate (Hz)")->capture_default_str();
  cli.add_option("--steering-noise", a.steering_noise, "human-like steering noise of the driver (1/m)")
      ->capture_default_str();
  cli.add_option("--sensor", a.sensor,
                 "simulated camera sensor (docs/design.md §7.1): ideal, or realistic (the default lens's "
                 "vignetting, shot and read noise, auto-exposure); recorded in <out>_groundtruth/sensor.yaml, "
                 "whose lens the trials on this memory use")
      ->capture_default_str();
  if (int rc = app::parseOptions(cli, argc, argv); rc >= 0) return rc;
  if (!a.odometry.empty() && a.images.empty())
    throw InputError("--odometry", "", "needs --images (the simulator has its own odometry)");
  if (a.bag.given() && !a.images.empty()) throw InputError("--bag", "", "give --images or --bag, not both");
  if (!a.bag.given() && (!a.path_names.empty() || !a.truth_topic.empty() || !a.bag.odom_topic.empty() ||
                         !a.bag.camera_info_topic.empty() || !a.segments.empty()))
    throw InputError("--path-name/--truth-topic/--odom-topic/--camera-info-topic/--segments", "", "need --bag");
  if (!a.segments.empty() && !a.path_names.empty())
    throw InputError("--segments", "", "names the paths itself: not with --path-name");
  if (!a.record_bag.empty() && (a.bag.given() || !a.images.empty()))
    throw InputError("--record-bag", "", "records the simulator's drive: not with --images or --bag");
  if (!a.record_bag.empty() && !app::kWithRosbag)
    throw InputError("--record-bag", "", "vmnav was built without ROS 1 (rosbag): rebuild with ROS 1 installed "
                                         "(scripts/setup.sh) and VMNAV_BUILD_ROS=ON");
  a.bag.requireSupport();

  const SimulatorCommands* sim = simulatorCommands();
  if (!sim) {
    app::refuseSimulatorOptions(cli, kSimulatorOptions);
    if (a.images.empty() && !a.bag.given()) throw InputError(app::kNoSimulator);
  }

  const CameraRig rig = loadCameraRig(a.camera);
  TeachOptions topt;
  topt.tracker = parseTrackerKind(a.tracker);
  topt.homography.seed = a.seed;
  topt.validate();
  if (!a.images.empty()) return teachImages(a, rig, topt);
  if (a.bag.given()) return teachBags(a, rig, topt);
  return sim->teach(a, rig, topt);
}

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-teach", [&] { return run(argc, argv); }); }
