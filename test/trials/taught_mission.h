#pragma once
// Test helper of the trials tests: a simulated mission on the default world in a
// taught memory, with the memory's own camera for simulation and navigation.

#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/sim/world.h"

namespace vmnav::test {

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
