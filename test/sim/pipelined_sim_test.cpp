// The pipelined simulator stream against the sequential one: the same frames,
// odometry and poses when the sequential one receives every command one frame
// later; the stream hands the simulator back after finish().
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_test_util.h"
#include "vmnav/sim/pipelined_sim.h"
#include "vmnav/sim/sim_image_source.h"

namespace vmnav {
namespace {

struct Step {
  Frame frame;
  Odometry odometry;
  Pose2D wPr;
};

Simulator::Options effects() {
  Simulator::Options o;
  o.seed = 11;
  o.effects.noise_sigma = 2.0;
  o.effects.drop_probability = 0.2;
  o.effects.gain_jitter = 0.05;
  return o;
}

/// The command computed after frame k (any deterministic schedule that turns).
VelocityCommand commandAfter(int k) { return {0.05 + 0.01 * (k % 7), 0.4 * std::sin(0.37 * k)}; }

bool same(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

void expectEquivalent(const char* camera, int frames) {
  const World w = loadWorld("default");
  const CameraRig rig = loadCameraRig(camera);
  std::vector<Step> piped, seq;
  {
    Simulator sim(w, rig, effects());
    PipelinedSimStream stream(sim);
    for (int k = 0; k < frames; ++k) {
      std::optional<Frame> f = stream.next();
      ASSERT_TRUE(f);
      piped.push_back({*f, stream.odometry(), stream.state().wPr});
      stream.send(commandAfter(k));
    }
  }
  {
    Simulator sim(w, rig, effects());
    SimImageSource source(sim);
    SimDrive drive(sim);
    for (int k = 0; k < frames; ++k) {
      std::optional<Frame> f = source.next();
      ASSERT_TRUE(f);
      seq.push_back({*f, drive.odometry(), sim.groundTruthPose()});
      // One frame of latency: the command of the previous frame.
      drive.send(k == 0 ? VelocityCommand{} : commandAfter(k - 1));
    }
  }
  int dropped = 0;
  for (int k = 0; k < frames; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(piped[k].frame.index, k);
    EXPECT_EQ(piped[k].frame.timestamp, seq[k].frame.timestamp);
    EXPECT_TRUE(same(piped[k].frame.image, seq[k].frame.image));
    dropped += piped[k].frame.image.empty();
    EXPECT_EQ(piped[k].odometry.oPr.x, seq[k].odometry.oPr.x);
    EXPECT_EQ(piped[k].odometry.oPr.y, seq[k].odometry.oPr.y);
    EXPECT_EQ(piped[k].odometry.oPr.yaw, seq[k].odometry.oPr.yaw);
    EXPECT_EQ(piped[k].wPr.x, seq[k].wPr.x);
    EXPECT_EQ(piped[k].wPr.y, seq[k].wPr.y);
    EXPECT_EQ(piped[k].wPr.yaw, seq[k].wPr.yaw);
  }
  // The schedule moved the robot and some frames were dropped: the comparison
  // covered motion, turns and drops.
  EXPECT_GT(std::hypot(seq.back().wPr.x - seq.front().wPr.x, seq.back().wPr.y - seq.front().wPr.y), 0.02);
  EXPECT_GT(dropped, 0);
  EXPECT_LT(dropped, frames);
}

TEST(PipelinedSim, SameAsSequentialWithOneFrameOfLatencyPerspective) { expectEquivalent("perspective", 40); }

TEST(PipelinedSim, SameAsSequentialWithOneFrameOfLatencyCatadioptric) { expectEquivalent("catadioptric", 15); }

TEST(PipelinedSim, CommandActsOneFrameLater) {
  const World w = loadWorld("default");
  Simulator sim(w, loadCameraRig("perspective"));
  PipelinedSimStream stream(sim);
  ASSERT_TRUE(stream.next());
  const Pose2D p0 = stream.state().wPr;
  stream.send({0.2, 0.0});
  // Frame 1 was simulated before the command arrived: the robot has not moved.
  ASSERT_TRUE(stream.next());
  EXPECT_NEAR(stream.state().wPr.x, p0.x, 1e-6);
  EXPECT_NEAR(stream.state().wPr.y, p0.y, 1e-6);
  // From frame 2 on it moves.
  ASSERT_TRUE(stream.next());
  EXPECT_GT(std::hypot(stream.state().wPr.x - p0.x, stream.state().wPr.y - p0.y), 1e-3);
}

TEST(PipelinedSim, FinishGivesTheSimulatorBack) {
  const World w = loadWorld("default");
  Simulator sim(w, loadCameraRig("perspective"));
  PipelinedSimStream stream(sim);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(stream.next());
    stream.send({0.2, 0.1});
  }
  const double t_last = stream.state().odometry.timestamp;
  stream.finish();
  stream.finish();  // idempotent
  EXPECT_FALSE(stream.next());
  // The frame being simulated was completed: one more camera period (to the physics step).
  EXPECT_NEAR(sim.time(), t_last + 1.0 / sim.options().camera_rate, 1.01 * sim.options().physics_step);
  // The simulator renders again in this thread.
  sim.advance(1.0 / 30);
  const cv::Mat img = sim.renderGray();
  ASSERT_FALSE(img.empty());
  EXPECT_GT(cv::mean(img)[0], 5.0);
}

TEST(PipelinedSim, DestroyedWithoutFinish) {
  const World w = loadWorld("default");
  Simulator sim(w, loadCameraRig("perspective"));
  {
    PipelinedSimStream stream(sim);
    ASSERT_TRUE(stream.next());
  }  // joins the worker
  sim.advance(1.0 / 30);
  EXPECT_FALSE(sim.renderGray().empty());
}

}  // namespace
}  // namespace vmnav
