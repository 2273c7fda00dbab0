// vmnav-teach: the human-guided learning stage. Drives the taught paths in the
// simulator (scripted driver) or reads a recorded image sequence, and writes the
// visual memory (docs/design.md §5, §6). Exit codes: 0 done, 1 failure, 2 bad
// input.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "common/app_util.h"
#include "common/bag_option.h"
#include "common/world_option.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/robot/tum_odometry.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/junction_truth.h"
#include "vmnav/eval/sim_teach.h"
#include "vmnav/memory/graph_export.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"
#include "vmnav/teach/stream_recording.h"
#include "vmnav/teach/teach_pipeline.h"

#ifdef VMNAV_WITH_ROSBAG
#include "drive_bag_recorder.h"
#endif

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

struct Args {
  app::WorldArgs world;
  std::string paths = "default";
  std::string camera = "perspective";
  std::string out = "out/memory";
  std::string tracker = "features";
  std::string images;
  std::string odometry;  // TUM file; empty: no odometry
  app::BagArgs bag;
  std::vector<std::string> path_names;  // with --bag: one per bag; empty: the bags' names
  std::string truth_topic;  // with --bag: ground-truth poses (evaluation only)
  std::string record_bag;   // simulator: also write the drive to <dir>/<path>.bag
  std::string sensor = "ideal";
  std::vector<std::string> only;
  std::uint64_t seed = 1;
  double speed = 0.0;
  double rate = 30.0;
  double steering_noise = 0.0;
};

/// Saves the memory and writes the graph beside it.
void saveOutputs(const VisualMemory& memory, const std::string& out) {
  saveMemory(memory, out);
  const std::string dot = out + "_graph.dot";
  writeGraphDot(memory, dot);
  std::string err;
  if (graphvizAvailable() && !renderGraphPng(memory, out + "_graph.png", {}, &err))
    std::cerr << "vmnav-teach: warning: " << err << "\n";
}

/// Warns about the frames of `name` outside the odometry's span, or throws when all are.
void checkOdometrySpan(const StreamRecordingStats& st, const std::string& name, const std::string& source,
                       const OdometryTrack& track, const std::string& odometry_source) {
  if (st.outside_odometry == 0) return;
  const std::string span = "the odometry's time span [" + formatValue(track.start()) + ", " +
                           formatValue(track.end()) + "] s of " + odometry_source;
  if (st.outside_odometry == st.frames) throw InputError(source, "", "no image time lies in " + span);
  std::cerr << "vmnav-teach: warning: " << name << ": skipped " << st.outside_odometry << " of " << st.frames
            << " images outside " << span << "\n";
}

/// Builds the memory of the recorded paths and writes it (with the ground truth when given).
int finishOffline(const Args& a, const CameraRig& rig, TeachOptions topt, const std::vector<RecordedPath>& recorded,
                  bool with_odometry, const std::vector<std::vector<StampedPose>>& truth = {}) {
  // Without odometry, plane distances take the nominal value and Hypothesis 1 cannot be checked.
  if (!with_odometry) topt.max_curvature = 0.0;
  TeachReport report;
  VisualMemory memory = buildMemory(rig, recorded, topt, &report);
  saveOutputs(memory, a.out);
  std::cout << report.text() << "memory written to " << a.out << "\n";
  if (!truth.empty()) {
    const std::string gt = groundTruthDirFor(a.out);
    saveTeachGroundTruth(teachGroundTruthOf(memory, recorded, truth), gt);
    std::cout << "ground truth (evaluation only): " << gt << "\n";
  }
  return 0;
}

int runOffline(const Args& a, const CameraRig& rig, const TeachOptions& topt) {
  // One path per sub-directory (in name order), or the directory itself as one path.
  std::vector<std::string> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(a.images, ec))
    if (e.is_directory()) dirs.push_back(e.path().string());
  std::sort(dirs.begin(), dirs.end());
  if (ec) throw InputError(a.images, "", "cannot list directory: " + ec.message());
  if (dirs.empty()) dirs.push_back(a.images);
  std::vector<RecordedPath> recorded;
  ImageSequenceOptions sopt;
  sopt.rate = a.rate;
  sopt.expected_width = rig.camera.width();
  sopt.expected_height = rig.camera.height();
  // The odometry of every image, at its time (times.txt, else index / rate) on the odometry's clock.
  std::optional<OdometryTrack> oTrack;
  if (!a.odometry.empty()) oTrack.emplace(loadTumOdometry(a.odometry), a.odometry);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    ImageSequenceSource source(dirs[i], sopt);
    const std::string name = fs::path(dirs[i]).filename().string();
    app::Progress progress(app::stderrIsTerminal());
    StreamRecordingStats st;
    recorded.push_back(recordStream(source, oTrack ? &*oTrack : nullptr, rig, topt, name, &st, [&](int n, int keys) {
      progress.show(name + ": frame " + std::to_string(n) + "/" + std::to_string(source.files().size()) + ", " +
                    std::to_string(keys) + " key images");
    }));
    progress.done();
    if (oTrack) checkOdometrySpan(st, name, dirs[i], *oTrack, a.odometry);
  }
  return finishOffline(a, rig, topt, recorded, oTrack.has_value());
}

/// One path per bag, as --images with --odometry (docs/design.md §5).
int runBags(const Args& a, CameraRig rig, const TeachOptions& topt) {
  a.bag.requireSupport();
#ifdef VMNAV_WITH_ROSBAG
  if (!a.path_names.empty() && a.path_names.size() != a.bag.bags.size())
    throw InputError("--path-name", "", "given " + std::to_string(a.path_names.size()) + " times for " +
                                            std::to_string(a.bag.bags.size()) + " bags: give one per bag, or none");
  if (!a.bag.camera_info_topic.empty())
    rig.camera = cameraFromPinhole(readBagCameraInfo(a.bag.bags.front(), a.bag.camera_info_topic),
                                   a.bag.bags.front() + " " + a.bag.camera_info_topic);
  BagRunOptions bopt;
  bopt.image_topic = a.bag.image_topic;
  bopt.odometry_topic = a.bag.odom_topic;
  bopt.expected_width = rig.camera.width();
  bopt.expected_height = rig.camera.height();
  // Every bag and topic checked before any image is read.
  std::vector<std::unique_ptr<BagRun>> runs;
  std::vector<std::vector<StampedPose>> truth;
  for (const std::string& b : a.bag.bags) {
    runs.push_back(std::make_unique<BagRun>(b, bopt));
    if (a.truth_topic.empty()) continue;
    truth.emplace_back();
    for (const Odometry& o : readBagPoses(b, a.truth_topic, "--truth-topic"))
      truth.back().push_back({o.timestamp, toHomogeneous(o.oPr)});
  }
  std::vector<RecordedPath> recorded;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    BagRun& run = *runs[i];
    const std::string name = a.path_names.empty() ? app::BagArgs::pathName(run.path()) : a.path_names[i];
    app::Progress progress(app::stderrIsTerminal());
    StreamRecordingStats st;
    const OdometryTrack* track = run.odometry() ? &*run.odometry() : nullptr;
    recorded.push_back(recordStream(run, track, rig, topt, name, &st, [&](int n, int keys) {
      progress.show(name + ": image " + std::to_string(n) + "/" + std::to_string(run.imageCount()) + ", " +
                    std::to_string(keys) + " key images");
    }));
    progress.done();
    if (track) checkOdometrySpan(st, name, run.path(), *track, run.path() + " " + a.bag.odom_topic);
  }
  return finishOffline(a, rig, topt, recorded, !a.bag.odom_topic.empty(), truth);
#else
  (void)rig;
  (void)topt;
  return 2;
#endif
}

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
                         !a.bag.camera_info_topic.empty()))
    throw InputError("--path-name/--truth-topic/--odom-topic/--camera-info-topic", "", "need --bag");
  if (!a.record_bag.empty() && (a.bag.given() || !a.images.empty()))
    throw InputError("--record-bag", "", "records the simulator's drive: not with --images or --bag");
  if (!a.record_bag.empty() && !app::kWithRosbag)
    throw InputError("--record-bag", "", "vmnav was built without ROS 1 (rosbag): rebuild with ROS 1 installed "
                                         "(scripts/setup.sh) and VMNAV_BUILD_ROS=ON");
  a.bag.requireSupport();

  const CameraRig rig = loadCameraRig(a.camera);
  TeachOptions topt;
  topt.tracker = parseTrackerKind(a.tracker);
  topt.homography.seed = a.seed;
  topt.validate();
  if (!a.images.empty()) return runOffline(a, rig, topt);
  if (a.bag.given()) return runBags(a, rig, topt);

  const World world = a.world.load();
  std::vector<TaughtPath> paths = loadPaths(resolveDataFile(a.paths, "paths", ".yaml"));
  if (!a.only.empty()) {
    std::vector<TaughtPath> chosen;
    for (const std::string& n : a.only) {
      auto it = std::find_if(paths.begin(), paths.end(), [&](const TaughtPath& p) { return p.name == n; });
      if (it == paths.end()) throw InputError("--path", "", "no path named '" + n + "' in " + a.paths);
      chosen.push_back(*it);
    }
    paths = chosen;
  }
  SimTeachConfig cfg;
  cfg.world = &world;
  cfg.rig = rig;
  cfg.paths = paths;
  cfg.teach = topt;
  cfg.simulator.seed = a.seed;
  cfg.simulator.camera_rate = a.rate;
  cfg.simulator.effects.setSensorModel(parseSensorModel(a.sensor, "--sensor"));
  cfg.simulator.validate();
  cfg.driver.seed = a.seed;
  if (a.speed > 0) cfg.driver.speed = a.speed;
  cfg.driver.steering_noise = a.steering_noise;
  if (a.speed > 0)
    for (TaughtPath& p : cfg.paths) p.speed = a.speed;
  cfg.driver.validate();
  app::Progress progress(app::stderrIsTerminal());
  cfg.on_progress = [&](const std::string& name, double frac, int keys) {
    std::ostringstream os;
    os << "teach " << name << ": " << std::fixed << std::setprecision(0) << 100 * frac << "% driven, " << keys
       << " key images";
    progress.show(os.str());
  };
#ifdef VMNAV_WITH_ROSBAG
  std::optional<DriveBagRecorder> bags;
  if (!a.record_bag.empty()) {
    std::vector<std::string> names;
    for (const TaughtPath& p : cfg.paths) names.push_back(p.name);
    bags.emplace(a.record_bag, names, rig.camera);
    cfg.on_frame = [&](std::size_t path, const Frame& f, const Odometry& o, const Pose2D& wPr) {
      bags->add(path, f, o, wPr);
    };
  }
#endif
  SimTeachResult res = runSimTeach(cfg);
  progress.done();
#ifdef VMNAV_WITH_ROSBAG
  if (bags) {
    bags->finish();
    for (const std::string& f : bags->files()) std::cout << "drive recorded to " << f << "\n";
  }
#endif

  saveOutputs(res.memory, a.out);
  const std::string gt = groundTruthDirFor(a.out);
  saveTeachGroundTruth(res.truth, gt);
  std::string err;
  if (!writeTeachTopView(gt, world, res.memory, res.truth, &err))
    std::cerr << "vmnav-teach: warning: " << err << "\n";
  std::cout << res.report.text();
  // Evaluation only: the simulator knows where each key image was taught.
  const std::vector<JunctionTruth> checks = checkJunctions(res.memory, res.truth);
  std::cout << "junctions against the ground truth (evaluation only): " << checks.size() << ", "
            << countWrongJunctions(checks) << " wrong (taught more than 3 m or 60 deg apart)\n";
  for (const JunctionTruth& c : checks)
    if (c.wrong)
      std::cout << "  wrong junction " << c.label << ": taught " << std::fixed << std::setprecision(2)
                << c.distance_m << " m and " << std::setprecision(0) << c.heading_rad * 180 / M_PI
                << " deg apart\n";
  std::cout << "memory written to " << a.out << " (graph: " << a.out << "_graph.png)\n"
            << "ground truth (evaluation only) and top view: " << gt << "/topview.png\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-teach", [&] { return run(argc, argv); }); }
