// Tracking loss (docs/design.md §2.5): the camera's view is fully blocked for 3 s
// in the middle of a straight route. From the navigator's step reports the robot
// must stop (V = 0) while it is blind, relocalize against the memory once it sees
// again, replan, resume, and reach the goal. The memory comes from the ctest
// fixture closed_loop_teach_perspective (vmnav-teach on the default world).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "taught_mission.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/navigate/goal.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

const std::string kMemory = std::string(VMNAV_CL_DIR) + "/memory_perspective";

/// A black box just in front of the lens, as wide as a wall: nothing else is seen.
Occluder blackout(double t_start, double t_end, const CameraRig& rig) {
  Occluder o;
  o.t_start = t_start;
  o.t_end = t_end;
  o.slide_time = 0.0;  // at once
  const double x = rig.rMc[0][3] + 0.08, z = rig.rMc[2][3];  // 8 cm ahead of the camera centre (m)
  o.rP_in = {x, 0.0, z};
  o.rP_out = {x, 0.0, z};  // never drawn outside [t_start, t_end]
  o.size = {0.04, 4.0, 4.0};
  o.gray = 0.0;
  return o;
}

struct StepRecord {
  double t;
  NavigationPhase phase;
  double v, omega;
  bool estimate_ok;
  std::string event;
};

TEST(TrackingLoss, StopsWhileBlindRelocalizesAndReachesTheGoal) {
  ASSERT_TRUE(fs::exists(kMemory)) << "run the fixture closed_loop_teach_perspective first";
  const test::Taught taught = test::loadTaught(kMemory);
  const VisualMemory& memory = taught.memory;
  const TeachGroundTruth& truth = taught.truth;
  const World& world = taught.world;

  // A straight stretch of P0 (key images 9 to 16, about 4.2 m along x).
  const int start_key = resolveGoal(memory, "P0:9"), goal = resolveGoal(memory, "P0:16");
  const double t_block = 6.0, t_unblock = 9.0;  // 3 s blind, about 1.2 m into the route (s)
  SimMissionConfig cfg = test::taughtMission(world, memory, truth);
  const Pose2D k = truth.key_images.at(start_key).wPr;
  cfg.start = {k.x - 0.05 * std::sin(k.yaw), k.y + 0.05 * std::cos(k.yaw), k.yaw + 0.05};
  cfg.goal_key = goal;
  cfg.navigator.mission_timeout = 120.0;
  cfg.simulator.seed = 3;
  cfg.simulator.effects.occluders.push_back(blackout(t_block, t_unblock, memory.rig));
  std::vector<StepRecord> frames;
  cfg.on_frame = [&](const NavigationStepReport& r) {
    frames.push_back({r.timestamp, r.phase, r.command.v, r.command.omega, r.estimate_ok, r.event});
  };
  const SimMissionResult res = runSimMission(cfg);

  // The whole stream, condensed: phase changes and events.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const StepRecord& f = frames[i];
    const bool change = i == 0 || f.phase != frames[i - 1].phase ||
                        (f.event != frames[i - 1].event && f.event.find("rejected") == std::string::npos);
    if (change && (f.t > t_block - 0.5 && f.t < t_unblock + 3.0))
      std::cout << "[stream] t=" << f.t << " " << toString(f.phase) << " V=" << f.v << " omega=" << f.omega
                << " estimate=" << f.estimate_ok << " " << f.event << "\n";
  }

  // 1. While blind, the robot comes to a stop and stays stopped until it sees again.
  int first_stop = -1;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].t >= t_block && frames[i].t < t_unblock && frames[i].v == 0.0) {
      first_stop = static_cast<int>(i);
      break;
    }
  EXPECT_GE(first_stop, 0) << "V never went to 0 during the " << t_unblock - t_block << " s blackout";
  if (first_stop >= 0) {
    std::cout << "[figures] stopped " << frames[first_stop].t - t_block << " s after the view was blocked\n";
    for (std::size_t i = first_stop; i < frames.size() && frames[i].t < t_unblock; ++i)
      EXPECT_EQ(frames[i].v, 0.0) << "moving blind at t=" << frames[i].t;
  }
  double blind_distance = 0.0;  // driven while blind, from the commands (m)
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const StepRecord& f = frames[i];
    if (f.t < t_block || f.t >= t_unblock) continue;
    EXPECT_FALSE(f.estimate_ok) << "an estimate while blind at t=" << f.t;
    blind_distance += frames[i - 1].v * (f.t - frames[i - 1].t);
  }
  std::cout << "[figures] commanded distance while blind: " << blind_distance << " m\n";

  // 2. It relocalizes: the relocalizing phase, then a replanned route.
  bool relocalizing = false;
  double replanned_at = -1;
  for (const StepRecord& f : frames) {
    if (f.t >= t_block && f.phase == NavigationPhase::kRelocalizing) relocalizing = true;
    if (relocalizing && f.event.rfind("replanned", 0) == 0) {
      replanned_at = f.t;
      break;
    }
  }
  EXPECT_TRUE(relocalizing) << "no relocalizing phase after the view was blocked";
  ASSERT_GE(replanned_at, 0) << "no replanned route after the relocalization";
  EXPECT_GE(replanned_at, t_unblock) << "replanned while still blind";
  std::cout << "[figures] replanned " << replanned_at - t_unblock << " s after the view came back\n";

  // 3. It resumes: following and moving again after the replan.
  bool resumed = false;
  for (const StepRecord& f : frames)
    if (f.t > replanned_at && f.phase == NavigationPhase::kFollowing && f.v > 0.0) resumed = true;
  EXPECT_TRUE(resumed) << "the robot did not move again after the replan";

  // 4. It reaches the goal, where the truth says it is.
  EXPECT_EQ(res.stop_reason, StopReason::kGoalReached) << toString(res.stop_reason);
  EXPECT_FALSE(res.collided);
  EXPECT_LE(res.summary.final_position_error_m, 0.05);
  std::cout << "[figures] tracking loss: " << toString(res.stop_reason) << ", final "
            << res.summary.final_position_error_m * 100 << " cm, " << res.summary.final_heading_error_deg
            << " deg, " << res.summary.relocalizations << " relocalizations, " << res.summary.distance_m
            << " m in " << res.summary.mission_time_s << " s" << std::endl;
}

}  // namespace
}  // namespace vmnav
