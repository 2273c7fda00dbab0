#pragma once
/// @file
/// Randomized trials in generated worlds (docs/design.md §8, "Generated
/// worlds"): each trial draws its own world of one style (world_generator.h,
/// seeded from the run's seed and the trial's index), teaches it in the
/// simulator, checks the memory against the ground truth (key images per metre,
/// verified share, wrong junctions, connectivity), then runs one randomized
/// mission in it (trials.h) and judges it. A teach that fails is the trial's
/// error; the navigator never sees the ground truth.

#include <cstdint>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/eval/junction_truth.h"
#include "vmnav/eval/trials.h"
#include "vmnav/sim/image_effects.h"
#include "vmnav/sim/world_generator.h"

namespace vmnav {

/// What the trials in generated worlds run on, besides TrialsOptions.
struct GeneratedWorldTrialsOptions {
  WorldStyle style = WorldStyle::kOffice;  ///< every trial's world is of this style
  CameraRig rig;                           ///< the true camera, of the teach and of the missions
  /// The teach's camera sensor (docs/design.md §7.1): the trials' realistic
  /// sensor repeats the teach's lens, as with a memory taught by vmnav-teach.
  SensorModel teach_sensor = SensorModel::kIdeal;
  JunctionTruthOptions junction_truth;     ///< when a junction counts as wrong
  /// When not empty, each trial writes its world (`world.yaml`, `paths.yaml`)
  /// and teach report (`teach.txt`) to `<world_dir_root>/trial_<index>`.
  std::string world_dir_root;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The generator seed of trial `index`'s world in a run with base seed `seed`
/// (distinct from the trial's own draw seed, trialSeed()).
std::uint64_t generatedWorldSeed(std::uint64_t seed, int index);

/// "generated:STYLE:SEED".
std::string generatedWorldName(WorldStyle style, std::uint64_t world_seed);

/// Generates, teaches and navigates trial `index` (TrialsOptions gives the
/// seed, the ranges, the navigator and the tolerances). Never throws for a
/// failure of the trial (in the result: `ran` false with `error` for a world
/// that could not be generated or taught); throws InputError on bad options.
TrialResult runGeneratedWorldTrial(const GeneratedWorldTrialsOptions& world_options, const TrialsOptions& options,
                                   int index);

/// Every trial of `options` (all, or `options.only`) in its own world, on
/// `options.jobs` threads; results in index order. Throws InputError on bad
/// options before any trial runs.
std::vector<TrialResult> runGeneratedWorldTrials(const GeneratedWorldTrialsOptions& world_options,
                                                 const TrialsOptions& options,
                                                 const TrialProgressCallback& progress = {});

}  // namespace vmnav
