// vmnav-teach in the simulator: drives the taught paths with the scripted
// driver (vmnav::eval), and the ground truth of a memory taught from bags
// (docs/design.md §5, §7). Built only with the simulator (VMNAV_BUILD_SIM).

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/app_util.h"
#include "common/world_option.h"
#include "teach/teach_app.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/junction_truth.h"
#include "vmnav/eval/sim_teach.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

#ifdef VMNAV_WITH_ROSBAG
#include "drive_bag_recorder.h"
#endif

namespace vmnav::teach_app {

namespace {

int teachInSimulator(const Args& a, const CameraRig& rig, const TeachOptions& topt) {
  const World world = app::loadWorldOption(a.world);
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

std::string saveBagTruth(const VisualMemory& memory, const std::vector<RecordedPath>& recorded,
                         const std::vector<std::vector<Odometry>>& truth, const std::string& out) {
  std::vector<std::vector<StampedPose>> poses;
  for (const std::vector<Odometry>& path : truth) {
    poses.emplace_back();
    for (const Odometry& o : path) poses.back().push_back({o.timestamp, toHomogeneous(o.oPr)});
  }
  const std::string gt = groundTruthDirFor(out);
  saveTeachGroundTruth(teachGroundTruthOf(memory, recorded, poses), gt);
  return gt;
}

const SimulatorCommands kCommands{&teachInSimulator, &saveBagTruth};

}  // namespace

const SimulatorCommands* simulatorCommands() { return &kCommands; }

}  // namespace vmnav::teach_app
