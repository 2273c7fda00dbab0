// Blocked robot: a low box, unknown to the memory, stands on the taught path.
// The robot drives into it and pushes; the commands ask for motion, the view of
// the target key image does not change. The navigator must stop (V = 0) with
// StopReason::kBlocked within a few seconds of the contact, instead of pushing
// until the mission timeout. The memory comes from the ctest fixture
// closed_loop_teach_perspective (vmnav-teach on the default world).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "taught_mission.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/navigate/goal.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

const std::string kMemory = std::string(VMNAV_CL_DIR) + "/memory_perspective";

TEST(Blocked, StopsWhenTheCommandsMoveTheRobotAndTheViewDoesNot) {
  ASSERT_TRUE(fs::exists(kMemory)) << "run the fixture closed_loop_teach_perspective first";
  test::Taught taught = test::loadTaught(kMemory);
  const VisualMemory& memory = taught.memory;
  const TeachGroundTruth& truth = taught.truth;
  World& world = taught.world;

  const int goal = resolveGoal(memory, "P0:16");  // on the straight stretch of P0
  const int start_key = resolveGoal(memory, "P0:13");
  const Pose2D s = truth.key_images.at(start_key).wPr;
  const Pose2D k = truth.key_images.at(goal).wPr;
  // A box across the path, halfway from the start to the goal.
  Box box;
  box.center = {0.5 * (s.x + k.x), 0.5 * (s.y + k.y)};
  box.size = {0.2, 0.8, 0.25};
  box.yaw = k.yaw;
  box.material = world.walls.front().material;
  world.boxes.push_back(box);

  SimMissionConfig cfg = test::taughtMission(world, memory, truth);
  cfg.start = {s.x, s.y, s.yaw};
  cfg.goal_key = goal;
  cfg.navigator.mission_timeout = 120.0;
  cfg.simulator.seed = 3;
  double last_time = 0.0;
  bool stopped_at_end = false;
  cfg.on_frame = [&](const NavigationStepReport& r) {
    last_time = r.timestamp;
    if (std::getenv("VMNAV_TEST_VERBOSE") && r.frame_index % 15 == 0)
      std::cout << "  " << r.timestamp << " key " << r.target_key << " ok " << r.estimate_ok << " s " << r.state.s
                << " y " << r.state.y << " v " << r.command.v << "\n";
    stopped_at_end = r.command.v == 0.0 && r.command.omega == 0.0;
    if (!r.event.empty() && r.event.find("rejected") == std::string::npos)
      std::cout << "[events] " << r.timestamp << " " << r.event << "\n";
  };
  const SimMissionResult res = runSimMission(cfg);
  std::cout << "[figures] blocked: " << toString(res.stop_reason) << " at " << last_time << " s, "
            << res.summary.distance_m << " m travelled, collided " << res.collided << std::endl;
  EXPECT_TRUE(res.collided) << "the robot should have reached the box";
  EXPECT_EQ(res.stop_reason, StopReason::kBlocked) << toString(res.stop_reason);
  EXPECT_TRUE(stopped_at_end);
  // About 1 m to the box at 0.2 m/s, then blocked_time (5 s) of pushing.
  EXPECT_LT(last_time, 25.0);
}

}  // namespace
}  // namespace vmnav
