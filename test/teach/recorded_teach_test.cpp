// vmnav-teach --images DIR --odometry odom.txt on a recorded run rendered by the
// simulator (long corridor, perspective camera): the key images carry the
// odometry written between them and metric plane distances; then
// vmnav-navigate --images replays it with no --goal.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/robot/drive.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

const fs::path kWork = fs::path(VMNAV_TEST_BINARY_DIR) / "recorded_teach";
constexpr int kFrames = 75;         // images of the run
constexpr double kStep = 0.04;      // path length between images (m)
constexpr double kPeriod = 0.2;     // time between images (s)
constexpr double kStart = 100.0;    // time of the first image (s)
constexpr double kCurvature = 0.15; // of the second half of the run (1/m)

struct AppRun {
  int exit_code = -1;
  std::string out, err;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `bin args`, with its stdout and stderr kept in `log`.out/.err.
AppRun run(const std::string& bin, const std::string& args, const std::string& log) {
  const fs::path o = kWork / (log + ".out"), e = kWork / (log + ".err");
  const std::string cmd = bin + " " + args + " > '" + o.string() + "' 2> '" + e.string() + "'";
  const int rc = std::system(cmd.c_str());
  AppRun r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = readAll(o);
  r.err = readAll(e);
  std::printf("$ %s\n%s%s", cmd.c_str(), r.out.c_str(), r.err.c_str());
  return r;
}

/// The robot in the world at path length s (m): 1.5 m straight along the corridor's
/// middle line, then a left arc of kCurvature.
PlanarPose wPrAt(double s) {
  const double straight = 1.5;
  PlanarPose p{1.5 + std::min(s, straight), 1.1, 0.0};
  if (s <= straight) return p;
  const double yaw = kCurvature * (s - straight);
  p.x += std::sin(yaw) / kCurvature;
  p.y += (1 - std::cos(yaw)) / kCurvature;
  p.yaw = yaw;
  return p;
}

/// One TUM line of the odometry pose `oPr` at time t (s).
std::string tumLine(double t, const PlanarPose& oPr) {
  std::ostringstream os;
  os << std::setprecision(17) << t << ' ' << oPr.x << ' ' << oPr.y << " 0 0 0 " << std::sin(oPr.yaw / 2) << ' '
     << std::cos(oPr.yaw / 2) << '\n';
  return os.str();
}

/// The run, written once: rec/A and rec/B (the same images, two paths), with
/// times.txt, and odom.txt (odometry from image 1 on, at every image time and
/// half-way between, in the odometry frame where image 1 is the origin). Image 0
/// precedes the odometry. Returns the odometry at each image (image 0: unused).
std::vector<PlanarPose> writeRun() {
  fs::remove_all(kWork);
  const World world = loadWorld(std::string(VMNAV_TEST_SHARE_DIR) + "/worlds/long_corridor.yaml");
  const CameraRig rig = loadCameraRig("perspective");
  Renderer renderer(world, rig.camera);
  const PlanarPose wPo = wPrAt(kStep);  // the odometry frame: where image 1 was taken
  std::vector<PlanarPose> oPr(kFrames);
  for (const char* path : {"A", "B"}) fs::create_directories(kWork / "rec" / path);
  std::ofstream odom(kWork / "odom.txt");
  std::ostringstream times;
  times << std::setprecision(17);
  odom << "# timestamp x y z qx qy qz qw\n";
  for (int i = 0; i < kFrames; ++i) {
    const double s = kStep * i, t = kStart + kPeriod * i;
    const PlanarPose wPr = wPrAt(s);
    const vpHomogeneousMatrix wMr(wPr.x, wPr.y, 0.0, 0.0, 0.0, wPr.yaw);
    const cv::Mat img = renderer.renderGray(wMr * rig.rMc);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", i);
    for (const char* path : {"A", "B"}) cv::imwrite((kWork / "rec" / path / name).string(), img);
    times << t << '\n';
    oPr[i] = between(wPo, wPr);
    if (i >= 1) odom << tumLine(t, oPr[i]);
    if (i >= 1 && i + 1 < kFrames) odom << tumLine(t + kPeriod / 2, between(wPo, wPrAt(s + kStep / 2)));
  }
  for (const char* path : {"A", "B"}) std::ofstream(kWork / "rec" / path / "times.txt") << times.str();
  return oPr;
}

}  // namespace

TEST(RecordedTeach, KeyImagesCarryTheRecordedOdometryAndMetricDk) {
  const std::vector<PlanarPose> oPr = writeRun();
  const std::string memory_dir = (kWork / "memory").string();
  const AppRun teach = run(VMNAV_TEACH_BIN,
                        "--images '" + (kWork / "rec").string() + "' --odometry '" + (kWork / "odom.txt").string() +
                            "' --camera perspective --out '" + memory_dir + "'",
                        "teach");
  ASSERT_EQ(teach.exit_code, 0);
  EXPECT_NE(teach.err.find("A: skipped 1 of 75 images outside the odometry's time span"), std::string::npos);
  const VisualMemory memory = loadMemory(memory_dir);
  ASSERT_EQ(memory.paths().size(), 2u);
  for (const VisualPath& path : memory.paths()) {
    SCOPED_TRACE(path.name);
    ASSERT_GE(path.key_ids.size(), 3u);
    // Each key image's odometry from the previous one is the odometry written
    // between two images of the run, the first key image being image 1 and the
    // last the run's last image.
    int previous = 1;
    int estimated = 0;
    std::printf("%s:", path.name.c_str());
    for (std::size_t k = 0; k < path.key_ids.size(); ++k) {
      const KeyImage& key = memory.keyImage(path.key_ids[k]);
      if (key.dk_estimated) {
        ++estimated;
        EXPECT_NE(key.dk, 2.0);
        EXPECT_GT(key.dk, 0.3);
        EXPECT_LT(key.dk, 30.0);
      }
      std::printf(" [%zu] odo (%.3f m, %.3f m, %.2f deg) dk %.2f m%s", k, key.odo_from_previous.x(),
                  key.odo_from_previous.y(), key.odo_from_previous.z() * 180 / M_PI, key.dk,
                  key.dk_estimated ? "" : " (nominal)");
      if (k == 0) {
        EXPECT_EQ(key.odo_from_previous.norm(), 0.0);
        continue;
      }
      int found = -1;
      for (int j = previous + 1; j < kFrames && found < 0; ++j) {
        const PlanarPose d = between(oPr[previous], oPr[j]);
        if (std::abs(d.x - key.odo_from_previous.x()) < 1e-6 && std::abs(d.y - key.odo_from_previous.y()) < 1e-6 &&
            std::abs(d.yaw - key.odo_from_previous.z()) < 1e-6)
          found = j;
      }
      ASSERT_GE(found, 0) << "key image " << k << ": its odometry is not the motion from image " << previous
                          << " to a later image";
      previous = found;
    }
    std::printf("\n");
    EXPECT_EQ(previous, kFrames - 1);
    EXPECT_GE(estimated, 1) << "no plane distance estimated from the odometry";
  }

  // Replays without --goal: the end of the path named like the directory...
  const VisualPath& b = memory.paths()[1];
  const AppRun replay = run(VMNAV_NAVIGATE_BIN,
                         "--images '" + (kWork / "rec" / "B").string() + "' --memory '" + memory_dir + "' --out '" +
                             (kWork / "replay").string() + "'",
                         "replay");
  EXPECT_NE(replay.exit_code, 2) << replay.err;
  EXPECT_EQ(replay.out.find("Found camera"), std::string::npos);
  std::ifstream js(kWork / "replay" / "summary.json");
  ASSERT_TRUE(js);
  nlohmann::json summary;
  js >> summary;
  EXPECT_EQ(summary.value("goal_key", -1), b.key_ids.back());
  // ... else the request for --goal, listing the paths.
  fs::create_directories(kWork / "elsewhere");
  fs::copy(kWork / "rec" / "A", kWork / "elsewhere" / "replay_1");
  const AppRun unnamed = run(VMNAV_NAVIGATE_BIN,
                          "--images '" + (kWork / "elsewhere" / "replay_1").string() + "' --memory '" + memory_dir +
                              "' --out '" + (kWork / "replay_1").string() + "'",
                          "unnamed");
  EXPECT_EQ(unnamed.exit_code, 2);
  const std::string listed = "A (" + std::to_string(memory.paths()[0].key_ids.size()) + " key images), B (" +
                             std::to_string(b.key_ids.size()) + " key images)";
  EXPECT_NE(unnamed.err.find("--goal: not given"), std::string::npos) << unnamed.err;
  EXPECT_NE(unnamed.err.find(listed), std::string::npos) << unnamed.err;
  EXPECT_FALSE(fs::exists(kWork / "replay_1"));
}

TEST(RecordedTeach, BadOdometryExitsWith2NamingTheLine) {
  fs::create_directories(kWork / "bad");
  const fs::path images = kWork / "bad" / "images";
  fs::create_directories(images);
  cv::imwrite((images / "a.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(100)));
  std::ofstream(kWork / "bad" / "odom.txt") << "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0\n";
  const AppRun bad = run(VMNAV_TEACH_BIN,
                      "--images '" + images.string() + "' --odometry '" + (kWork / "bad" / "odom.txt").string() +
                          "' --camera perspective --out '" + (kWork / "bad" / "memory").string() + "'",
                      "bad_odometry");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("odom.txt:2: expected 8 fields"), std::string::npos) << bad.err;
  const AppRun alone = run(VMNAV_TEACH_BIN, "--odometry '" + (kWork / "bad" / "odom.txt").string() + "'", "alone");
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("--odometry"), std::string::npos) << alone.err;
}
