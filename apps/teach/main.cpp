// vmnav-teach: the human-guided learning stage. Drives the taught paths in the
// simulator (scripted driver) or reads a recorded image sequence, and writes the
// visual memory (docs/design.md §5, §6). Exit codes: 0 done, 1 failure, 2 bad
// input.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "common/app_util.h"
#include "common/world_option.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/robot/tum_odometry.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_teach.h"
#include "vmnav/memory/graph_export.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"
#include "vmnav/teach/teach_pipeline.h"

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

int runOffline(const Args& a, const CameraRig& rig, TeachOptions topt) {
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
    PathRecorder rec(rig, topt, name);
    app::Progress progress(app::stderrIsTerminal());
    int outside = 0;  // images outside the odometry's time span, skipped
    while (auto f = source.next()) {
      Odometry odometry{f->timestamp, {0, 0, 0}};
      if (oTrack) {
        const std::optional<Odometry> at = oTrack->at(f->timestamp);
        if (!at) {
          ++outside;
          continue;
        }
        odometry = *at;
      }
      rec.addFrame(*f, odometry);
      progress.show(name + ": frame " + std::to_string(f->index + 1) + "/" + std::to_string(source.files().size()) +
                    ", " + std::to_string(rec.keyImageCount()) + " key images");
    }
    progress.done();
    if (outside > 0) {
      const std::string span = "the odometry's time span [" + formatValue(oTrack->start()) + ", " +
                               formatValue(oTrack->end()) + "] s of " + a.odometry;
      if (outside == static_cast<int>(source.files().size()))
        throw InputError(dirs[i], "", "no image time lies in " + span);
      std::cerr << "vmnav-teach: warning: " << name << ": skipped " << outside << " of " << source.files().size()
                << " images outside " << span << "\n";
    }
    recorded.push_back(rec.finish());
  }
  // Without odometry, plane distances take the nominal value and Hypothesis 1 cannot be checked.
  if (!oTrack) topt.max_curvature = 0.0;
  TeachReport report;
  VisualMemory memory = buildMemory(rig, recorded, topt, &report);
  saveOutputs(memory, a.out);
  std::cout << report.text() << "memory written to " << a.out << "\n";
  return 0;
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

  const CameraRig rig = loadCameraRig(a.camera);
  TeachOptions topt;
  topt.tracker = parseTrackerKind(a.tracker);
  topt.homography.seed = a.seed;
  topt.validate();
  if (!a.images.empty()) return runOffline(a, rig, topt);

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
  SimTeachResult res = runSimTeach(cfg);
  progress.done();

  saveOutputs(res.memory, a.out);
  const std::string gt = groundTruthDirFor(a.out);
  saveTeachGroundTruth(res.truth, gt);
  std::string err;
  if (!writeTeachTopView(gt, world, res.memory, res.truth, &err))
    std::cerr << "vmnav-teach: warning: " << err << "\n";
  std::cout << res.report.text() << "memory written to " << a.out << " (graph: " << a.out << "_graph.png)\n"
            << "ground truth (evaluation only) and top view: " << gt << "/topview.png\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-teach", [&] { return run(argc, argv); }); }
