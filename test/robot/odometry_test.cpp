// Recorded odometry: the TUM file reader and the odometry at an image's time.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/robot/tum_odometry.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(VMNAV_TEST_BINARY_DIR) / "odometry_scratch";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

/// Loads `text` as a TUM file and checks the InputError names the file, the line and every needle.
void expectTumError(const std::string& name, const std::string& text, int line,
                    const std::vector<std::string>& needles) {
  const std::string path = writeFile(name, text);
  try {
    loadTumOdometry(path);
    ADD_FAILURE() << name << ": no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string where = line > 0 ? path + ":" + std::to_string(line) : path;
    EXPECT_NE(msg.find(where), std::string::npos) << "'" << where << "' not in: " << msg;
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

Odometry sample(double t, double x, double y, double yaw) { return Odometry{t, {x, y, yaw}}; }

}  // namespace

TEST(TumOdometry, ReadsPlanarPosesAndYaw) {
  const double h = std::sqrt(0.5);
  const std::string path = writeFile("good.txt",
                                     "# timestamp x y z qx qy qz qw\n"
                                     "\n"
                                     "10.0 0 0 0 0 0 0 1\n"
                                     "10.5 1.5 -0.25 0.1 0 0 " + std::to_string(h) + " " + std::to_string(h) + "\n"
                                     "  11.25\t2 1 0 0 0 1 0  \n"          // yaw pi
                                     "12 3 2 0 0 0 -0.5 0.8660254037844386\n");  // yaw -60 deg
  const std::vector<Odometry> o = loadTumOdometry(path);
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].timestamp, 10.0);
  EXPECT_EQ(o[0].oPr.x, 0.0);
  EXPECT_EQ(o[0].oPr.yaw, 0.0);
  EXPECT_EQ(o[1].timestamp, 10.5);
  EXPECT_EQ(o[1].oPr.x, 1.5);
  EXPECT_EQ(o[1].oPr.y, -0.25);
  EXPECT_NEAR(o[1].oPr.yaw, M_PI / 2, 1e-6);
  EXPECT_EQ(o[2].timestamp, 11.25);
  EXPECT_NEAR(o[2].oPr.yaw, M_PI, 1e-12);
  EXPECT_NEAR(o[3].oPr.yaw, -M_PI / 3, 1e-12);
}

TEST(TumOdometry, BadInputsNameTheFileLineAndField) {
  const std::string ok = "0 0 0 0 0 0 0 1\n";
  const std::string missing = writeFile("missing.txt", "") + ".not_there";
  try {
    loadTumOdometry(missing);
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot open"), std::string::npos) << e.what();
  }
  expectTumError("empty.txt", "# only a comment\n\n", 0, {"no odometry sample"});
  expectTumError("fields.txt", ok + "1 0 0 0 0 0 1\n", 2, {"expected 8 fields", "got 7"});
  expectTumError("extra.txt", ok + "1 0 0 0 0 0 0 1 9\n", 2, {"expected 8 fields", "got 9"});
  expectTumError("word.txt", ok + "1 0 abc 0 0 0 0 1\n", 2, {"field 'y'", "'abc'"});
  expectTumError("nan.txt", ok + "1 nan 0 0 0 0 0 1\n", 2, {"field 'x'", "nan"});
  expectTumError("inf.txt", ok + "1 0 0 0 0 0 0 inf\n", 2, {"field 'qw'", "inf"});
  expectTumError("nan_time.txt", "nan 0 0 0 0 0 0 1\n", 1, {"field 'timestamp'", "nan"});
  expectTumError("same_time.txt", ok + "# comment\n0 1 0 0 0 0 0 1\n", 3,
                 {"field 'timestamp'", "must increase", "line 1"});
  expectTumError("back_time.txt", ok + "1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n", 3, {"field 'timestamp'", "0.5"});
  expectTumError("quat.txt", ok + "1 0 0 0 0 0 0.5 1\n", 2, {"qx qy qz qw", "not a unit quaternion", "1.118"});
  expectTumError("zero_quat.txt", "0 0 0 0 0 0 0 0\n", 1, {"not a unit quaternion", "norm 0"});
  TumOdometryOptions bad;
  bad.quaternion_tolerance = -1;
  EXPECT_THROW(loadTumOdometry(writeFile("opt.txt", ok), bad), InputError);
}

TEST(OdometryTrack, ExactAtSamplesLinearBetween) {
  const OdometryTrack track({sample(1.0, 0.0, 0.0, 0.1), sample(2.0, 1.0, -2.0, 0.5), sample(4.0, 3.0, 0.0, -0.3)});
  EXPECT_EQ(track.start(), 1.0);
  EXPECT_EQ(track.end(), 4.0);
  for (const Odometry& s : track.samples()) {
    const auto o = track.at(s.timestamp);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->timestamp, s.timestamp);
    EXPECT_EQ(o->oPr.x, s.oPr.x);
    EXPECT_EQ(o->oPr.y, s.oPr.y);
    EXPECT_EQ(o->oPr.yaw, s.oPr.yaw);
  }
  const auto m = track.at(1.25);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->timestamp, 1.25);
  EXPECT_DOUBLE_EQ(m->oPr.x, 0.25);
  EXPECT_DOUBLE_EQ(m->oPr.y, -0.5);
  EXPECT_DOUBLE_EQ(m->oPr.yaw, 0.2);
  const auto n = track.at(3.5);
  ASSERT_TRUE(n);
  EXPECT_DOUBLE_EQ(n->oPr.x, 2.5);
  EXPECT_DOUBLE_EQ(n->oPr.y, -0.5);
  EXPECT_NEAR(n->oPr.yaw, -0.1, 1e-15);
  // Outside the span, or not a time: nothing.
  EXPECT_FALSE(track.at(0.999));
  EXPECT_FALSE(track.at(4.001));
  EXPECT_FALSE(track.at(std::nan("")));
}

TEST(OdometryTrack, YawTurnsTheShorterWayAcrossPi) {
  // From +170 deg to -170 deg is a 20 deg turn through 180 deg, not 340 deg back.
  const double a = 170 * M_PI / 180;
  const OdometryTrack left({sample(0.0, 0, 0, a), sample(1.0, 0, 0, -a)});
  EXPECT_NEAR(left.at(0.25)->oPr.yaw, 175 * M_PI / 180, 1e-12);
  EXPECT_NEAR(left.at(0.5)->oPr.yaw, M_PI, 1e-12);
  EXPECT_NEAR(left.at(0.75)->oPr.yaw, -175 * M_PI / 180, 1e-12);
  const OdometryTrack right({sample(0.0, 0, 0, -a), sample(1.0, 0, 0, a)});
  EXPECT_NEAR(right.at(0.25)->oPr.yaw, -175 * M_PI / 180, 1e-12);
  EXPECT_NEAR(right.at(0.75)->oPr.yaw, 175 * M_PI / 180, 1e-12);
  for (double t = 0; t <= 1.0; t += 0.125) {
    const double yaw = left.at(t)->oPr.yaw;
    EXPECT_GT(yaw, -M_PI);
    EXPECT_LE(yaw, M_PI);
    EXPECT_GE(std::abs(yaw), a - 1e-12);  // never through 0
  }
}

TEST(OdometryTrack, RejectsBadSamples) {
  EXPECT_THROW(OdometryTrack({}), InputError);
  try {
    OdometryTrack({sample(0, 0, 0, 0), sample(1, 0, 0, 0), sample(1, 1, 0, 0)}, "run.txt");
    ADD_FAILURE() << "equal timestamps accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("run.txt"), std::string::npos) << msg;
    EXPECT_NE(msg.find("sample 2"), std::string::npos) << msg;
  }
  EXPECT_THROW(OdometryTrack({sample(0, std::nan(""), 0, 0)}), InputError);
}
