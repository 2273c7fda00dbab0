// Goal retry: the robot starts 0.3 m before the goal key image, 12 cm to its
// side. Law (4) cannot remove that offset over 0.3 m (on the goal L = 0.15 m:
// (1 + 2) exp(-2) = 40 % of it is left), so the first
// stop on the goal is outside the goal tolerances: the navigator must back up
// along the taught path (V < 0), approach again, and only then report the goal,
// where the truth must agree. The memory comes from the ctest fixture
// closed_loop_teach_perspective (vmnav-teach on the default world).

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

TEST(GoalRetry, BacksUpAndApproachesAgainWhenStoppedOffTheGoal) {
  ASSERT_TRUE(fs::exists(kMemory)) << "run the fixture closed_loop_teach_perspective first";
  const test::Taught taught = test::loadTaught(kMemory);
  const VisualMemory& memory = taught.memory;
  const TeachGroundTruth& truth = taught.truth;
  const World& world = taught.world;

  const int goal = resolveGoal(memory, "P0:16");  // on the straight stretch of P0
  SimMissionConfig cfg = test::taughtMission(world, memory, truth);
  const Pose2D k = truth.key_images.at(goal).wPr;
  const double back = 0.3, side = 0.12;  // (m)
  cfg.start = {k.x - back * std::cos(k.yaw) - side * std::sin(k.yaw),
               k.y - back * std::sin(k.yaw) + side * std::cos(k.yaw), k.yaw};
  cfg.goal_key = goal;
  cfg.navigator.mission_timeout = 120.0;
  cfg.simulator.seed = 5;
  int retreats = 0, reverse_frames = 0;
  std::vector<std::string> events;
  cfg.on_frame = [&](const NavigationStepReport& r) {
    if (r.event.find("backing up") != std::string::npos) ++retreats;
    if (r.command.v < 0) ++reverse_frames;
    if (!r.event.empty() && r.event.find("rejected") == std::string::npos &&
        r.event.find("aligning") == std::string::npos)
      events.push_back(std::to_string(r.timestamp) + " " + r.event);
  };
  const SimMissionResult res = runSimMission(cfg);
  for (const std::string& e : events) std::cout << "[events] " << e << "\n";
  std::cout << "[figures] goal retry: " << toString(res.stop_reason) << " after " << retreats
            << " retreat(s), " << reverse_frames << " frames backwards; final "
            << res.summary.final_position_error_m * 100 << " cm, " << res.summary.final_heading_error_deg
            << " deg" << std::endl;

  EXPECT_GE(retreats, 1) << "stopped off the goal without backing up";
  EXPECT_LE(retreats, cfg.navigator.goal.retries);
  EXPECT_GT(reverse_frames, 0);
  EXPECT_EQ(res.stop_reason, StopReason::kGoalReached) << toString(res.stop_reason);
  EXPECT_FALSE(res.collided);
  EXPECT_LE(res.summary.final_position_error_m, 0.03);
  EXPECT_LE(res.summary.final_heading_error_deg, 1.5);
}

}  // namespace
}  // namespace vmnav
