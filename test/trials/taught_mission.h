#pragma once
// Test helper of the trials tests: a simulated mission on the default world in a
// taught memory, with the memory's own camera for simulation and navigation.

#include <string>

#include "vmnav/core/data_dir.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/sim/world.h"

namespace vmnav::test {

/// A memory taught on the default world, its teach ground truth and that world.
struct Taught {
  VisualMemory memory;
  TeachGroundTruth truth;
  World world;
};

/// Loads the memory in `memory_dir` (from a teach fixture), the ground truth
/// beside it and the default world.
inline Taught loadTaught(const std::string& memory_dir) {
  return Taught{loadMemory(memory_dir), loadTeachGroundTruth(groundTruthDirFor(memory_dir)),
                loadWorld(resolveDataFile("default", "worlds", ".yaml"))};
}

/// The mission configuration in `world` with `memory` and its teach `truth`
/// (all kept by pointer: they must outlive the configuration); start, goal and
/// options are the caller's.
inline SimMissionConfig taughtMission(const World& world, const VisualMemory& memory, const TeachGroundTruth& truth) {
  SimMissionConfig cfg;
  cfg.world = &world;
  cfg.memory = &memory;
  cfg.truth = &truth;
  cfg.sim_rig = memory.rig;
  cfg.nav_rig = memory.rig;
  return cfg;
}

}  // namespace vmnav::test
