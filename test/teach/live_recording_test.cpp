// LiveRecording against recordStream(): the same images and odometry, given in
// any interleaving, give the same path (include/vmnav/teach/live_recording.h).

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/teach/live_recording.h"
#include "vmnav/teach/stream_recording.h"

using namespace vmnav;

namespace {

/// Frames of a list, in order.
class ListSource : public ImageSource {
 public:
  explicit ListSource(const std::vector<Frame>& frames) : frames_(frames) {}
  std::optional<Frame> next() override {
    if (i_ >= frames_.size()) return std::nullopt;
    return frames_[i_++];
  }

 private:
  const std::vector<Frame>& frames_;
  std::size_t i_ = 0;
};

/// A drive forward: a textured image zoomed in a little more at each frame
/// (30 Hz), the odometry at 50 Hz from 0.1 s to 1.9 s, so that the first and
/// last images lie outside it.
struct RecordedDrive {
  CameraRig rig = loadCameraRig("perspective");
  std::vector<Frame> frames;
  std::vector<Odometry> odometry;
  RecordedDrive() {
    cv::Mat texture(rig.camera.height(), rig.camera.width(), CV_8UC1);
    cv::RNG rng(7);
    rng.fill(texture, cv::RNG::UNIFORM, 0, 255);
    cv::GaussianBlur(texture, texture, cv::Size(7, 7), 2.0);
    const cv::Point2f centre(texture.cols / 2.0f, texture.rows / 2.0f);
    for (int i = 0; i < 60; ++i) {
      Frame f;
      f.index = i;
      f.timestamp = i / 30.0;
      cv::warpAffine(texture, f.image, cv::getRotationMatrix2D(centre, 0.0, 1.0 + 0.01 * i), texture.size());
      frames.push_back(f);
    }
    for (int k = 5; k <= 95; ++k) {
      const double t = k / 50.0;
      odometry.push_back({t, {0.2 * t, 0.01 * t * t, 0.05 * t}});
    }
  }
};

void expectSamePath(const RecordedPath& a, const RecordedPath& b) {
  ASSERT_EQ(a.keys.size(), b.keys.size());
  EXPECT_EQ(a.frames, b.frames);
  for (std::size_t i = 0; i < a.keys.size(); ++i) {
    EXPECT_EQ(a.keys[i].frame_index, b.keys[i].frame_index) << "key " << i;
    EXPECT_EQ(a.keys[i].odometry.timestamp, b.keys[i].odometry.timestamp) << "key " << i;
    EXPECT_EQ(a.keys[i].odometry.oPr.x, b.keys[i].odometry.oPr.x) << "key " << i;
    EXPECT_EQ(a.keys[i].odometry.oPr.y, b.keys[i].odometry.oPr.y) << "key " << i;
    EXPECT_EQ(a.keys[i].odometry.oPr.yaw, b.keys[i].odometry.oPr.yaw) << "key " << i;
  }
}

}  // namespace

TEST(LiveRecording, AnyInterleavingGivesTheStreamRecordingsPath) {
  const RecordedDrive d;
  TeachOptions topt;
  const OdometryTrack track(d.odometry);
  ListSource source(d.frames);
  StreamRecordingStats ref_stats;
  const RecordedPath ref = recordStream(source, &track, d.rig, topt, "P", &ref_stats);
  ASSERT_GT(ref_stats.outside_odometry, 0);
  ASSERT_GE(ref.keys.size(), 2u);

  // Odometry first, images first, and the odometry lagging the images by 0.1 s.
  for (int order = 0; order < 3; ++order) {
    LiveRecording live(d.rig, topt, "P");
    std::size_t o = 0;
    if (order == 0)
      for (; o < d.odometry.size(); ++o) live.addOdometry(d.odometry[o]);
    for (const Frame& f : d.frames) {
      if (order == 2)
        for (; o < d.odometry.size() && d.odometry[o].timestamp <= f.timestamp - 0.1; ++o)
          live.addOdometry(d.odometry[o]);
      live.addFrame(f);
    }
    for (; o < d.odometry.size(); ++o) live.addOdometry(d.odometry[o]);
    const RecordedPath got = live.finish();
    EXPECT_EQ(live.stats().frames, ref_stats.frames) << "order " << order;
    EXPECT_EQ(live.stats().outside_odometry, ref_stats.outside_odometry) << "order " << order;
    expectSamePath(ref, got);
  }
}

TEST(LiveRecording, OdometryNotAfterThePreviousSampleIsRefused) {
  const RecordedDrive d;
  LiveRecording live(d.rig, TeachOptions{}, "P");
  live.addOdometry(d.odometry[1]);
  EXPECT_THROW(live.addOdometry(d.odometry[0]), InputError);
  EXPECT_THROW(live.addOdometry(d.odometry[1]), InputError);
  EXPECT_THROW(live.addOdometry({5.0, {std::nan(""), 0, 0}}), InputError);
}
