// The robot interface: recorded image sequences as an ImageSource, the
// recording Drive of offline replays.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "vmnav/core/error.h"
#include "vmnav/robot/image_sequence.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "robot_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(ImageSequence, ReadsInOrderWithTimes) {
  const fs::path dir = scratch("seq");
  for (int i = 0; i < 3; ++i) {
    cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10 * i, 20 * i, 30 * i));
    cv::imwrite((dir / ("frame_" + std::to_string(i) + ".png")).string(), img);
  }
  std::ofstream(dir / "times.txt") << "0.0\n0.5\n1.25\n";
  ImageSequenceOptions o;
  o.expected_width = 64;
  o.expected_height = 48;
  ImageSequenceSource src(dir.string(), o);
  ASSERT_EQ(src.files().size(), 3u);
  double times[3] = {0.0, 0.5, 1.25};
  for (int i = 0; i < 3; ++i) {
    auto f = src.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->timestamp, times[i]);
    EXPECT_EQ(f->image.type(), CV_8UC1);
  }
  EXPECT_FALSE(src.next());
}

TEST(ImageSequence, BadInputsNameTheFile) {
  const fs::path dir = scratch("badseq");
  EXPECT_THROW(ImageSequenceSource((dir / "missing").string()), InputError);
  EXPECT_THROW(ImageSequenceSource(dir.string()), InputError);  // empty
  cv::imwrite((dir / "a.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(1)));
  std::ofstream(dir / "b.png") << "not a png";
  ImageSequenceOptions o;
  o.expected_width = 10;
  o.expected_height = 10;
  ImageSequenceSource src(dir.string(), o);
  EXPECT_TRUE(src.next());
  try {
    src.next();
    FAIL() << "corrupt image accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.png"), std::string::npos) << e.what();
  }
  o.expected_width = 20;
  ImageSequenceSource wrong(dir.string(), o);
  EXPECT_THROW(wrong.next(), InputError);
  std::ofstream(dir / "times.txt") << "0\n";
  EXPECT_THROW(ImageSequenceSource(dir.string(), o), InputError);  // 1 time for 2 images
}

TEST(RecordingDrive, RecordsEveryCommandAndReportsZeroOdometry) {
  RecordingDrive drive;
  drive.send({0.2, -0.1});
  drive.send({0.0, 0.0});
  ASSERT_EQ(drive.commands().size(), 2u);
  EXPECT_EQ(drive.commands()[0].v, 0.2);
  EXPECT_EQ(drive.commands()[0].omega, -0.1);
  const Odometry o = drive.odometry();
  EXPECT_EQ(o.timestamp, 0.0);
  EXPECT_EQ(o.oPr.x, 0.0);
  EXPECT_EQ(o.oPr.y, 0.0);
  EXPECT_EQ(o.oPr.yaw, 0.0);
}
