// The goal of a replay of recorded images when --goal is not given: the end of
// the path being replayed, or an InputError asking for --goal that lists the
// memory's paths.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/navigate/goal.h"

using namespace vmnav;

namespace {

std::string errorOf(const VisualMemory& memory, const std::string& dir) {
  try {
    defaultReplayGoal(memory, dir);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << dir << ": no InputError";
  return "";
}

}  // namespace

TEST(ReplayGoal, EndOfThePathNamedLikeTheDirectory) {
  VisualMemory memory;
  const auto a = memory.path(memory.addPath("corridor", std::vector<KeyImage>(7))).key_ids;
  const auto b = memory.path(memory.addPath("kitchen", std::vector<KeyImage>(4))).key_ids;
  EXPECT_EQ(defaultReplayGoal(memory, "/data/run/kitchen"), b.back());
  EXPECT_EQ(defaultReplayGoal(memory, "/data/run/kitchen/"), b.back());
  EXPECT_EQ(defaultReplayGoal(memory, "corridor"), a.back());
}

TEST(ReplayGoal, EndOfTheOnlyPath) {
  VisualMemory memory;
  const auto a = memory.path(memory.addPath("recording", std::vector<KeyImage>(5))).key_ids;
  EXPECT_EQ(defaultReplayGoal(memory, "/data/replay_2"), a.back());
}

TEST(ReplayGoal, OtherwiseAsksForTheGoalAndListsThePaths) {
  VisualMemory memory;
  memory.addPath("P0", std::vector<KeyImage>(12));
  memory.addPath("P3", std::vector<KeyImage>(9));
  const std::string msg = errorOf(memory, "/data/replay_2");
  EXPECT_EQ(msg.rfind("--goal: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("'replay_2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("PATH:INDEX"), std::string::npos) << msg;
  EXPECT_NE(msg.find("P0 (12 key images), P3 (9 key images)"), std::string::npos) << msg;
  EXPECT_NE(errorOf(VisualMemory(), "/data/x").find("paths: none"), std::string::npos);
}
