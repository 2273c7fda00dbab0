// Same scene, seed and commands: bit-identical images and trajectories; another
// seed changes the noise.
#include <gtest/gtest.h>

#include <cstring>

#include "sim_test_util.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

struct RunRecord {
  std::vector<cv::Mat> images;
  std::vector<vpHomogeneousMatrix> poses;
  std::vector<Odometry> odometry;
};

RunRecord runSim(std::uint64_t seed, const char* camera) {
  World w = loadWorld("default");
  Simulator::Options o;
  o.seed = seed;
  o.effects.noise_sigma = 3.0;
  o.effects.drop_probability = 0.1;
  o.effects.gain_jitter = 0.05;
  o.effects.surface_gain_sigma = 0.1;
  Simulator sim(w, loadCameraRig(camera), o);
  RunRecord r;
  for (int i = 0; i < 20; ++i) {
    sim.setCommand({0.25, 0.3 * std::sin(i * 0.3)});
    sim.advance(1.0 / 30);
    r.images.push_back(sim.renderGray());
    r.poses.push_back(sim.wMr());
    r.odometry.push_back(sim.odometry());
  }
  return r;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(Determinism, SameSeedGivesBitIdenticalImagesAndTrajectories) {
  const RunRecord a = runSim(7, "perspective"), b = runSim(7, "perspective");
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_TRUE(same(a.images[i], b.images[i])) << "frame " << i;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_EQ(a.poses[i][r][c], b.poses[i][r][c]);
    EXPECT_EQ(std::memcmp(&a.odometry[i], &b.odometry[i], sizeof(Odometry)), 0);
  }
}

TEST(Determinism, CatadioptricToo) {
  const RunRecord a = runSim(3, "catadioptric"), b = runSim(3, "catadioptric");
  for (std::size_t i = 0; i < a.images.size(); i += 4) EXPECT_TRUE(same(a.images[i], b.images[i])) << i;
}

TEST(Determinism, AnotherSeedChangesTheNoiseNotTheMotion) {
  const RunRecord a = runSim(7, "perspective"), b = runSim(8, "perspective");
  int differing = 0, compared = 0;
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    if (a.images[i].empty() || b.images[i].empty()) continue;
    ++compared;
    differing += !same(a.images[i], b.images[i]);
  }
  EXPECT_GT(compared, 10);
  EXPECT_EQ(differing, compared);
  // Physics has no randomness: the trajectory is the same.
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(a.poses.back()[r][c], b.poses.back()[r][c]);
}

}  // namespace
}  // namespace vmnav
