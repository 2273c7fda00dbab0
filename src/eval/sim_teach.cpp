#include "vmnav/eval/sim_teach.h"

#include <algorithm>

#include "vmnav/core/error.h"
#include "vmnav/eval/plots.h"
#include "vmnav/sim/sim_image_source.h"

namespace vmnav {

SimTeachResult runSimTeach(const SimTeachConfig& cfg) {
  if (!cfg.world) throw InputError("teach", "world", "no world given");
  if (cfg.paths.empty()) throw InputError("teach", "paths", "no path to teach");
  cfg.teach.validate();
  SimTeachResult result;
  result.truth.world = cfg.world->source;
  result.truth.sensor = TeachSensorRecord::of(cfg.simulator.effects);  // the lens of its repeats (§7.1)
  std::vector<std::vector<StampedPose>> dense;
  for (std::size_t pi = 0; pi < cfg.paths.size(); ++pi) {
    const TaughtPath& path = cfg.paths[pi];
    Simulator::Options sopt = cfg.simulator;
    sopt.seed = cfg.simulator.seed + 1000 * pi;
    Simulator sim(*cfg.world, cfg.rig, sopt);
    sim.reset(pathStartPose(path));
    ScriptedDriver::Options dopt = cfg.driver;
    dopt.seed = cfg.driver.seed + pi;
    ScriptedDriver driver(path, dopt);
    SimImageSource source(sim);
    SimDrive drive(sim);
    PathRecorder recorder(cfg.rig, cfg.teach, path.name);
    std::vector<StampedPose> traj;
    const double length = pathLength(path);
    bool done = false;
    while (!done) {
      std::optional<Frame> frame = source.next();
      if (!frame) break;
      traj.push_back({frame->timestamp, sim.wMr()});
      const Odometry odometry = drive.odometry();
      recorder.addFrame(*frame, odometry);
      if (cfg.on_frame) cfg.on_frame(pi, *frame, odometry, toPose2D(traj.back().wMr));
      const Pose2D wPr = sim.groundTruthPose();
      if (driver.finished(wPr)) {
        done = true;
        break;
      }
      if (sim.collided())
        throw InputError(path.name, "waypoints", "the scripted driver hit an obstacle at (" +
                                                    formatValue(wPr.x) + ", " + formatValue(wPr.y) + ")");
      if (frame->timestamp > cfg.max_path_time)
        throw InputError(path.name, "", "path not finished after " + formatValue(cfg.max_path_time) + " s");
      drive.send(driver.command(wPr, frame->timestamp));
      if (cfg.on_progress && frame->index % 15 == 0)
        cfg.on_progress(path.name, driver.progress() / std::max(length, 1e-9), recorder.keyImageCount());
    }
    drive.send({0, 0});
    result.recorded.push_back(recorder.finish());
    result.simulated_time_s += sim.time();
    dense.push_back(std::move(traj));
  }
  result.memory = buildMemory(cfg.rig, result.recorded, cfg.teach, &result.report);
  const std::string world = result.truth.world;
  const std::optional<TeachSensorRecord> sensor = result.truth.sensor;
  result.truth = teachGroundTruthOf(result.memory, result.recorded, dense);
  result.truth.world = world;
  result.truth.sensor = sensor;
  return result;
}

TeachGroundTruth teachGroundTruthOf(const VisualMemory& memory, const std::vector<RecordedPath>& recorded,
                                    const std::vector<std::vector<StampedPose>>& dense) {
  TeachGroundTruth truth;
  // The dense trajectories and the true pose of each key image.
  const auto& paths = memory.paths();
  for (std::size_t pi = 0; pi < paths.size() && pi < recorded.size() && pi < dense.size(); ++pi) {
    const VisualPath& vp = paths[pi];
    const auto& d = dense[pi];
    if (d.empty()) continue;
    truth.trajectories[vp.id] = d;
    for (std::size_t k = 0; k < vp.key_ids.size(); ++k) {
      const RecordedKeyImage& rk = recorded[pi].keys.at(k);
      KeyImageTruth t;
      t.key_id = vp.key_ids[k];
      t.path_id = vp.id;
      t.index = static_cast<int>(k);
      t.timestamp = rk.timestamp;
      // The frame's pose: the first pose at or after its time (one per frame in the simulator).
      auto it = std::lower_bound(d.begin(), d.end(), rk.timestamp - 1e-9,
                                 [](const StampedPose& p, double ts) { return p.timestamp < ts; });
      if (it == d.end()) it = std::prev(d.end());
      t.wPr = toPose2D(it->wMr);
      truth.key_images[t.key_id] = t;
    }
  }
  return truth;
}

bool writeTeachTopView(const std::string& dir, const World& world, const VisualMemory& memory,
                       const TeachGroundTruth& truth, std::string* error) {
  std::vector<PlotPolyline> taught;
  for (const VisualPath& p : memory.paths()) {
    auto it = truth.trajectories.find(p.id);
    if (it == truth.trajectories.end()) continue;
    PlotPolyline line;
    line.label = p.name + " (" + std::to_string(p.key_ids.size()) + " key images)";
    for (const StampedPose& s : it->second) line.points.push_back(toPose2D(s.wMr));
    taught.push_back(std::move(line));
  }
  std::vector<PlotKeyPose> keys;
  for (const auto& [id, k] : truth.key_images) keys.push_back({id, k.wPr});
  return writeTopView(dir, "topview", &world, taught, {}, keys,
                      "vmnav-teach: taught paths and key image poses (ground truth, top view)", error);
}

}  // namespace vmnav
