// Simulators in parallel threads: each owns its ODE world and its OSMesa context,
// and must give bit-identical poses and images to the same simulators run one
// after the other (what vmnav-trials relies on to run trials in a thread pool).

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace {

/// A digest of everything a short drive produces: poses, odometry and pixels.
struct DriveDigest {
  std::uint64_t images = 1469598103934665603ULL;  // FNV-1a over the pixels
  std::vector<double> poses;                      // x, y, yaw per frame, then odometry
  bool operator==(const DriveDigest& o) const { return images == o.images && poses == o.poses; }
};

void fnv(std::uint64_t& h, const cv::Mat& img) {
  for (int r = 0; r < img.rows; ++r) {
    const std::uint8_t* p = img.ptr<std::uint8_t>(r);
    for (int i = 0; i < img.cols * img.channels(); ++i) h = (h ^ p[i]) * 1099511628211ULL;
  }
  h = (h ^ static_cast<std::uint64_t>(img.rows * 7919 + img.cols)) * 1099511628211ULL;
}

/// Drives an arc for `frames` frames at 30 Hz with noise, drops and an occluder.
DriveDigest drive(const World& world, const CameraRig& rig, std::uint64_t seed, int frames) {
  Simulator::Options opt;
  opt.seed = seed;
  opt.effects.noise_sigma = 2.0;
  opt.effects.gain = 0.8 + 0.05 * static_cast<double>(seed % 5);
  opt.effects.surface_gain_sigma = 0.1;
  opt.effects.drop_probability = 0.05;
  Occluder occ;
  occ.t_start = 0.3;
  occ.t_end = 1.4;
  opt.effects.occluders.push_back(occ);
  opt.robot.wheel_slip = 0.002;
  Simulator sim(world, rig, opt);
  DriveDigest d;
  for (int i = 0; i < frames; ++i) {
    sim.setCommand({0.2, 0.15 * ((seed % 2) ? 1.0 : -1.0)});
    sim.advance(1.0 / 30);
    fnv(d.images, sim.renderGray());
    const Pose2D p = sim.groundTruthPose();
    d.poses.insert(d.poses.end(), {p.x, p.y, p.yaw});
  }
  const Odometry o = sim.odometry();
  d.poses.insert(d.poses.end(), {o.oPr.x, o.oPr.y, o.oPr.yaw});
  return d;
}

TEST(SimThreads, ParallelSimulatorsMatchSequentialRuns) {
  const World world = loadWorld(resolveDataFile("default", "worlds", ".yaml"));
  const std::vector<CameraRig> rigs = {loadCameraRig("perspective"), loadCameraRig("catadioptric")};
  const int kRuns = 4, kFrames = 45;
  std::vector<DriveDigest> sequential;
  for (int k = 0; k < kRuns; ++k) sequential.push_back(drive(world, rigs[k % 2], 11 + k, kFrames));
  // Twice, so that contexts are created and destroyed while others render.
  for (int round = 0; round < 2; ++round) {
    std::vector<DriveDigest> parallel(kRuns);
    std::vector<std::thread> threads;
    for (int k = 0; k < kRuns; ++k)
      threads.emplace_back([&, k] { parallel[k] = drive(world, rigs[k % 2], 11 + k, kFrames - 0); });
    for (auto& t : threads) t.join();
    for (int k = 0; k < kRuns; ++k) EXPECT_TRUE(parallel[k] == sequential[k]) << "round " << round << ", run " << k;
  }
}

}  // namespace
}  // namespace vmnav
