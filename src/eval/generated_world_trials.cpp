#include "vmnav/eval/generated_world_trials.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/eval/sim_teach.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

std::string trialDirName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "trial_%04d", index);
  return name;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError(file.string(), "", "cannot write");
}

/// The teach's figures that the acceptance of realistic worlds asks for.
TrialWorld teachFigures(const SimTeachResult& teach, const JunctionTruthOptions& junction_truth) {
  TrialWorld w;
  w.taught = true;
  int flagged = 0;
  for (const TeachReport::PathInfo& p : teach.report.paths) {
    w.key_images += p.key_images;
    w.taught_length_m += p.length_odometry_m;
    flagged += p.hypothesis2_violations;
  }
  w.verified_share = w.key_images > 0 ? 1.0 - static_cast<double>(flagged) / w.key_images : 0.0;
  const std::vector<JunctionTruth> checks = checkJunctions(teach.memory, teach.truth, junction_truth);
  w.junctions = static_cast<int>(checks.size());
  w.wrong_junctions = countWrongJunctions(checks);
  w.strongly_connected = teach.report.connectivity.strongly_connected;
  return w;
}

}  // namespace

void GeneratedWorldTrialsOptions::validate() const {
  internal::OptionErrors e("generated world trials options");
  e.nested("junction_truth", junction_truth);
  e.require(rig.camera.width() > 0 && rig.camera.height() > 0, "rig", rig.name, "a camera is required");
  e.throwIfAny();
}

std::uint64_t generatedWorldSeed(std::uint64_t seed, int index) {
  // Another stream than the trial's draw: the base seed is offset by a constant.
  return trialSeed(seed ^ 0x5DEECE66DULL, index);
}

std::string generatedWorldName(WorldStyle style, std::uint64_t world_seed) {
  return "generated:" + worldStyleName(style) + ":" + std::to_string(world_seed);
}

TrialResult runGeneratedWorldTrial(const GeneratedWorldTrialsOptions& world_options, const TrialsOptions& options,
                                   int index) {
  world_options.validate();
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  WorldGeneratorOptions gen;
  gen.style = world_options.style;
  gen.seed = generatedWorldSeed(options.seed, index);
  TrialWorld world_figures;
  world_figures.name = generatedWorldName(gen.style, gen.seed);
  auto failed = [&](const std::string& what) {
    TrialResult r;
    r.draw.index = index;
    r.draw.seed = trialSeed(options.seed, index);
    r.world = world_figures;
    r.markError(what);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  try {
    const GeneratedWorld generated = generateWorld(gen);
    fs::path dir;
    if (!world_options.world_dir_root.empty()) {
      dir = fs::path(world_options.world_dir_root) / trialDirName(index);
      fs::create_directories(dir);
      writeText(dir / "world.yaml", generated.world_yaml);
      writeText(dir / "paths.yaml", generated.paths_yaml);
    }
    // The teach of vmnav-teach's defaults (seed 1, 30 Hz, the path file's speed).
    SimTeachConfig teach;
    teach.world = &generated.world;
    teach.rig = world_options.rig;
    teach.paths = generated.paths;
    teach.teach.homography.seed = 1;
    teach.simulator.seed = 1;
    teach.simulator.effects.setSensorModel(world_options.teach_sensor);
    teach.driver.seed = 1;
    const auto t_teach = std::chrono::steady_clock::now();
    SimTeachResult taught = runSimTeach(teach);
    taught.truth.world = world_figures.name;
    world_figures = teachFigures(taught, world_options.junction_truth);
    world_figures.name = generatedWorldName(gen.style, gen.seed);
    world_figures.teach_wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_teach).count();
    if (!dir.empty()) writeText(dir / "teach.txt", taught.report.text());

    TrialInputs inputs;
    inputs.world = &generated.world;
    inputs.memory = &taught.memory;
    inputs.truth = &taught.truth;
    inputs.rig = world_options.rig;
    TrialDraw draw = drawTrial(options.ranges, taught.memory, taught.truth, world_options.rig, options.seed, index);
    drawTrialChange(draw, options.ranges, generated.world, taught.truth, options.seed);
    TrialResult r = runTrial(inputs, options, draw);
    r.world = world_figures;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  } catch (const std::exception& e) {
    return failed(e.what());
  }
}

std::vector<TrialResult> runGeneratedWorldTrials(const GeneratedWorldTrialsOptions& world_options,
                                                 const TrialsOptions& options,
                                                 const TrialProgressCallback& progress) {
  world_options.validate();
  options.validate();
  const std::vector<int> indices = selectedTrials(options);
  return runTrialsInParallel(indices.size(), options.jobs, [&](std::size_t i) {
    return runGeneratedWorldTrial(world_options, options, indices[i]);
  }, progress);
}

}  // namespace vmnav
