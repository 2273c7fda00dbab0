// Ground-truth files, the mission log and the evaluation figures.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vmnav/core/error.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/eval/mission_log.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "eval_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}
}  // namespace

TEST(GroundTruth, TumRoundTripIsLossless) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    StampedPose p;
    p.timestamp = i * 0.033;
    p.wMr = toHomogeneous(Pose2D{u(rng), u(rng), u(rng) / 2});
    poses.push_back(p);
  }
  const fs::path f = scratch("traj.tum");
  writeTum(f.string(), poses);
  const auto back = readTum(f.string());
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose2D a = toPose2D(poses[i].wMr), b = toPose2D(back[i].wMr);
    EXPECT_NEAR(a.x, b.x, 1e-6);
    EXPECT_NEAR(a.y, b.y, 1e-6);
    EXPECT_NEAR(std::remainder(a.yaw - b.yaw, 2 * M_PI), 0.0, 1e-5);
    EXPECT_NEAR(back[i].timestamp, poses[i].timestamp, 1e-6);
  }
}

TEST(GroundTruth, BadTumFileNamesTheLine) {
  const fs::path f = scratch("bad.tum");
  std::ofstream(f) << "# header\n0 1 2 3 0 0 0 1\n1 2 nan 3 0 0 0 1\n";
  try {
    readTum(f.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readTum(scratch("missing.tum").string()), InputError);
}

TEST(GroundTruth, TeachGroundTruthRoundTrip) {
  TeachGroundTruth t;
  t.world = "default.yaml";
  t.trajectories[0] = {{0.0, toHomogeneous({0, 0, 0})}, {1.0, toHomogeneous({1, 0, 0.1})}};
  t.key_images[0] = {0, 0, 0, 0.0, {0, 0, 0}};
  t.key_images[1] = {1, 0, 1, 1.0, {1, 0, 0.1}};
  const fs::path d = scratch("gt");
  saveTeachGroundTruth(t, d.string());
  const TeachGroundTruth b = loadTeachGroundTruth(d.string());
  EXPECT_EQ(b.world, "default.yaml");
  ASSERT_EQ(b.key_images.size(), 2u);
  EXPECT_NEAR(b.key_images.at(1).wPr.yaw, 0.1, 1e-9);
  ASSERT_EQ(b.trajectories.at(0).size(), 2u);
  EXPECT_EQ(groundTruthDirFor("out/memory/"), "out/memory_groundtruth");
}

TEST(MissionEvaluator, TrueStateIsTheRobotInTheKeyFrame) {
  VisualMemory memory;
  TeachGroundTruth truth;
  truth.key_images[7] = {7, 0, 0, 0.0, {2.0, 1.0, M_PI / 2}};
  MissionEvaluator ev(memory, &truth);
  // 0.5 m behind the key pose (key heads +y), 0.1 m to its left (-x), turned 10 deg left.
  const auto s = ev.trueState(7, {1.9, 0.5, M_PI / 2 + 10 * M_PI / 180});
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->s, -0.5, 1e-12);
  EXPECT_NEAR(s->y, 0.1, 1e-12);
  EXPECT_NEAR(s->theta, 10 * M_PI / 180, 1e-12);
  EXPECT_FALSE(ev.trueState(8, {0, 0, 0}));
  MissionEvaluator blind(memory, nullptr);
  EXPECT_FALSE(blind.trueState(7, {0, 0, 0}));
  EXPECT_FALSE(blind.lateralError({0, 0, 0}));
}

TEST(MissionLog, RowsHaveEveryColumn) {
  const fs::path f = scratch("log.csv");
  MissionLogWriter log(f.string());
  NavigationStepReport r;
  r.timestamp = 1.5;
  r.event = "a, b";  // commas never break the columns
  r.estimate_ok = true;
  r.state = {-0.4, 0.02, 0.01};
  log.write(r, {});
  LogTruth t;
  t.state = PlanarState{-0.41, 0.021, 0.011};
  t.wPr = Pose2D{1, 2, 3};
  t.lateral = 0.02;
  log.write(r, t);
  log.close();
  std::ifstream in(f);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 23) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
}

TEST(MissionSummary, JsonHasTheContractFields) {
  MissionSummary s;
  s.success = true;
  s.has_ground_truth = true;
  s.route_keyimages = {1, 2, 3};
  const auto j = nlohmann::json::parse(s.toJson());
  for (const char* k : {"success", "route_keyimages", "distance_m", "final_position_error_m",
                        "final_heading_error_deg", "max_lateral_error_m", "rms_lateral_error_m", "mean_frame_ms",
                        "max_frame_ms"})
    EXPECT_TRUE(j.contains(k)) << k;
  MissionSummary blind;
  const auto jb = nlohmann::json::parse(blind.toJson());
  EXPECT_TRUE(jb["final_position_error_m"].is_null());
}
