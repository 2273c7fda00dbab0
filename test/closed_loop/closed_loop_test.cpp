// Closed-loop acceptance scenarios: the apps as a user runs them, against the
// ground truth of the simulator. The memories come from the ctest fixtures
// closed_loop_teach_<camera> (vmnav-teach on the default world).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vmnav/camera/camera_rig.h"

namespace fs = std::filesystem;

namespace {

const std::string kWork = VMNAV_CL_DIR;

struct RunResult {
  int exit_code = -1;
  std::string stderr_text;
  nlohmann::json summary;
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Runs vmnav-navigate with `args`, returns its exit code, stderr and summary.json.
RunResult navigate(const std::string& args, const std::string& out) {
  const std::string err = out + ".stderr";
  const std::string cmd = std::string(VMNAV_NAVIGATE_BIN) + " " + args + " --out " + quote(out) + " > " +
                          quote(out + ".stdout") + " 2> " + quote(err);
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream e(err);
  std::stringstream ss;
  ss << e.rdbuf();
  r.stderr_text = ss.str();
  std::ifstream js(out + "/summary.json");
  if (js) js >> r.summary;
  std::ifstream so(out + ".stdout");
  std::cout << so.rdbuf();
  return r;
}

std::string memory(const std::string& camera) { return kWork + "/memory_" + camera; }

void printFigures(const std::string& name, const nlohmann::json& s) {
  std::cout << "[figures] " << name << ": success=" << s.value("success", false)
            << " final_position_error_m=" << s.value("final_position_error_m", -1.0)
            << " final_heading_error_deg=" << s.value("final_heading_error_deg", -1.0)
            << " max_lateral_error_m=" << s.value("max_lateral_error_m", -1.0)
            << " rms_lateral_error_m=" << s.value("rms_lateral_error_m", -1.0)
            << " distance_m=" << s.value("distance_m", -1.0) << " route_paths=" << s.value("route_paths", -1)
            << " mean_frame_ms=" << s.value("mean_frame_ms", -1.0)
            << " real_time_factor=" << s.value("real_time_factor", -1.0) << std::endl;
}

/// The default mission and its bounds.
void checkMission(const nlohmann::json& s, double max_pos_m, double max_heading_deg, double max_lateral_m) {
  ASSERT_FALSE(s.is_null()) << "no summary.json";
  EXPECT_TRUE(s.value("success", false)) << s.value("stop_reason", std::string());
  EXPECT_GE(s.value("distance_m", 0.0), 10.0) << "the default mission must be at least 10 m";
  EXPECT_GE(s.value("route_paths", 0), 2) << "the default mission must cross at least two visual paths";
  EXPECT_LE(s.value("final_position_error_m", 1e9), max_pos_m);
  EXPECT_LE(s.value("final_heading_error_deg", 1e9), max_heading_deg);
  if (max_lateral_m > 0) {
    EXPECT_LE(s.value("max_lateral_error_m", 1e9), max_lateral_m);
  }
  EXPECT_TRUE(s.value("commands_finite", false));
}

/// A camera file with calibration errors: focal x `f`, principal point + (du, dv), xi x `x`.
std::string miscalibratedCamera(const std::string& preset, double f, double x, const std::string& path) {
  vmnav::CameraRig rig = vmnav::loadCameraRig(std::string(VMNAV_TEST_SHARE_DIR) + "/cameras/" + preset + ".yaml");
  rig.camera = rig.camera.perturbed(f, f, 0.0, 0.0, x);
  rig.name = preset + "_miscalibrated";
  vmnav::saveCameraRig(rig, path);
  return path;
}

TEST(ClosedLoop, PerspectiveDefaultMission) {
  RunResult r = navigate("--memory " + quote(memory("perspective")), kWork + "/run_perspective");
  printFigures("perspective", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.02, 1.0, 0.10);
}

TEST(ClosedLoop, CatadioptricDefaultMission) {
  RunResult r = navigate("--memory " + quote(memory("catadioptric")), kWork + "/run_catadioptric");
  printFigures("catadioptric", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.02, 1.0, 0.10);
}

TEST(ClosedLoop, PerspectiveCalibrationError) {
  const std::string cam = miscalibratedCamera("perspective", 1.05, 1.0, kWork + "/perspective_f105.yaml");
  RunResult r = navigate("--memory " + quote(memory("perspective")) + " --camera " + quote(cam),
                         kWork + "/run_perspective_calib");
  printFigures("perspective, focal +5%", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.03, 1.5, 0.0);
}

TEST(ClosedLoop, CatadioptricCalibrationError) {
  const std::string cam = miscalibratedCamera("catadioptric", 1.05, 1.10, kWork + "/catadioptric_f105_xi110.yaml");
  RunResult r = navigate("--memory " + quote(memory("catadioptric")) + " --camera " + quote(cam),
                         kWork + "/run_catadioptric_calib");
  printFigures("catadioptric, focal +5%, xi +10%", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.03, 1.5, 0.0);
}

// One camera period of command latency (the next frame simulated while the
// navigator works, as a robot that sends its command after processing the
// image): the same bounds as without.
/// The perspective preset moved to `centre` on the robot (m), its orientation kept.
std::string perspectiveAt(const std::vector<double>& centre, const std::string& path) {
  vmnav::CameraRig rig = vmnav::loadCameraRig(std::string(VMNAV_TEST_SHARE_DIR) + "/cameras/perspective.yaml");
  for (int i = 0; i < 3; ++i) rig.rMc[i][3] = centre[i];
  rig.name = "perspective_moved";
  vmnav::saveCameraRig(rig, path);
  return path;
}

/// A mixed-camera mission (docs/design.md §2.11): the memory of `memory_camera`
/// repeated with `args` (--camera ...), its figures printed under `label`.
RunResult mixedMission(const std::string& memory_camera, const std::string& args, const std::string& run,
                       const std::string& label) {
  RunResult r = navigate("--memory " + quote(memory(memory_camera)) + " " + args, kWork + "/" + run);
  printFigures(label, r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return r;
}

// The catadioptric memory repeated by a perspective robot whose camera is at
// the mirror's centre; the default mission.
TEST(ClosedLoop, MixedCamerasSameCentre) {
  const std::string cam = perspectiveAt({0.0, 0.0, 0.45}, kWork + "/perspective_at_mirror.yaml");
  const RunResult r = mixedMission("catadioptric", "--camera " + quote(cam), "run_mixed_same_centre",
                                   "catadioptric memory, perspective robot at the mirror's centre");
  checkMission(r.summary, 0.03, 1.5, 0.10);
}

// The same memory repeated by the shipped perspective camera, 0.15 m lower and
// 0.10 m ahead of the mirror: the key rig (NavigatorOptions::key_rMc) carries
// the offset. To the end of the first path (the default goal, after the second
// path's turn, is not reached yet: README, "Mixed cameras").
TEST(ClosedLoop, MixedCamerasLowerCamera) {
  const RunResult r = mixedMission("catadioptric", "--camera perspective --goal P0:-1", "run_mixed_lower",
                                   "catadioptric memory, perspective robot 0.15 m lower, goal P0:-1");
  ASSERT_FALSE(r.summary.is_null());
  EXPECT_TRUE(r.summary.value("success", false)) << r.summary.value("stop_reason", std::string());
  EXPECT_GE(r.summary.value("distance_m", 0.0), 10.0);
  EXPECT_LE(r.summary.value("final_position_error_m", 1e9), 0.03);
  EXPECT_LE(r.summary.value("final_heading_error_deg", 1e9), 1.5);
  EXPECT_LE(r.summary.value("max_lateral_error_m", 1e9), 0.10);
}

// The perspective memory repeated by the shipped catadioptric robot (0.15 m
// higher, 0.10 m behind): its frames are seen through the memory's camera.
TEST(ClosedLoop, MixedCamerasPerspectiveMemory) {
  const RunResult r = mixedMission("perspective", "--camera catadioptric", "run_mixed_perspective_memory",
                                   "perspective memory, catadioptric robot");
  EXPECT_EQ(r.summary.value("mixed_cameras", std::string()), "current views");
  EXPECT_EQ(r.summary.value("memory_camera", std::string()), "perspective");
  EXPECT_EQ(r.summary.value("robot_camera", std::string()), "catadioptric");
  checkMission(r.summary, 0.03, 1.5, 0.10);
}

// Two perspective cameras: the memory's 87 deg diagonal at 640x480, the robot's
// 60 deg at 1280x720, 0.10 m higher.
TEST(ClosedLoop, MixedCamerasTwoPerspectiveCameras) {
  vmnav::CameraRig rig = vmnav::loadCameraRig(std::string(VMNAV_TEST_SHARE_DIR) + "/cameras/perspective.yaml");
  const double half_diagonal = 0.5 * std::hypot(1280.0, 720.0);  // px
  rig.camera = vmnav::CentralCamera::pinhole(1280, 720, half_diagonal / std::tan(30.0 * M_PI / 180.0));
  rig.rMc[2][3] = 0.40;
  rig.name = "perspective_60deg_720p";
  const std::string cam = kWork + "/perspective_60deg_720p.yaml";
  vmnav::saveCameraRig(rig, cam);
  const RunResult r =
      mixedMission("perspective", "--camera " + quote(cam), "run_mixed_two_perspective",
                   "perspective memory (87 deg, 640x480), perspective robot (60 deg, 1280x720, 0.10 m higher)");
  EXPECT_EQ(r.summary.value("mixed_cameras", std::string()), "key views");
  checkMission(r.summary, 0.03, 1.5, 0.10);
}

TEST(ClosedLoop, CommandLatency) {
  RunResult r = navigate("--memory " + quote(memory("perspective")) + " --pipelined",
                         kWork + "/run_perspective_latency");
  printFigures("perspective, one frame of command latency", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NEAR(r.summary.value("command_latency_s", -1.0), 1.0 / 30, 1e-9);
  checkMission(r.summary, 0.02, 1.0, 0.10);
}

TEST(ClosedLoop, PatternTracker) {
  RunResult r = navigate("--memory " + quote(memory("perspective")) + " --tracker pattern",
                         kWork + "/run_pattern");
  printFigures("perspective, condensation pattern tracker", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.05, 3.0, 0.0);
}

/// The paper's method as written (--method paper: law (4) on the straight line
/// through each key pose, a key image reached when the whole state is small, a
/// rough stop with V = 0 on the goal key image, none of vmnav's additions). The
/// default mission's goal is 0.47 m after the last key image of a left turn,
/// where the robot arrives about 30 deg off the goal's axis and 18 cm aside:
/// law (4) on the goal's line (L = 0.3 m) leaves 4-8 cm and 8-12 deg at the
/// stop, more than the paper's own 5 cm and 3 deg (README, "Closed loop").
void checkPaperMission(const std::string& camera, double max_pos_m, double max_heading_deg) {
  RunResult r = navigate("--memory " + quote(memory(camera)) + " --method paper", kWork + "/run_paper_" + camera);
  printFigures("the paper's method, " + camera, r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  ASSERT_FALSE(r.summary.is_null());
  EXPECT_EQ(r.summary.value("method", std::string()), "paper");
  checkMission(r.summary, max_pos_m, max_heading_deg, 0.0);
  EXPECT_EQ(r.summary.value("relocalizations", -1), 0);
  EXPECT_TRUE(fs::exists(kWork + "/run_paper_" + camera + "/errors.png"));  // the paper's Fig. 14
}

TEST(ClosedLoop, PaperMethodPerspective) { checkPaperMission("perspective", 0.06, 10.0); }
TEST(ClosedLoop, PaperMethodCatadioptric) { checkPaperMission("catadioptric", 0.10, 15.0); }

/// A memory whose key images the condensation pattern tracker chose (the
/// paper's Hypothesis 2: a new key image when too few patterns stay tracked),
/// repeated with the same tracker.
TEST(ClosedLoop, PatternTaughtMemory) {
  RunResult r = navigate("--memory " + quote(memory("pattern")) + " --tracker pattern", kWork + "/run_pattern_memory");
  printFigures("perspective, memory taught and repeated with the pattern tracker", r.summary);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  checkMission(r.summary, 0.05, 3.0, 0.0);
}

/// The columns of log.csv that the navigator computes (1-16), without the step time and the truth.
std::vector<std::string> navigatorColumns(const std::string& log) {
  std::ifstream in(log);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell, row;
    for (int c = 1; c <= 16 && std::getline(ss, cell, ','); ++c) row += cell + ",";
    rows.push_back(row);
  }
  return rows;
}

TEST(ClosedLoop, GroundTruthIndependence) {
  // A copy of the memory without its ground-truth directory beside it.
  const std::string bare = kWork + "/bare/memory";
  fs::remove_all(kWork + "/bare");
  fs::create_directories(kWork + "/bare");
  fs::copy(memory("perspective"), bare, fs::copy_options::recursive);
  ASSERT_FALSE(fs::exists(bare + "_groundtruth"));
  const std::string goal = " --goal P0:2";
  RunResult with = navigate("--memory " + quote(memory("perspective")) + goal, kWork + "/run_gt_with");
  RunResult without = navigate("--memory " + quote(bare) + goal, kWork + "/run_gt_without");
  EXPECT_EQ(with.exit_code, 0) << with.stderr_text;
  EXPECT_EQ(without.exit_code, 0) << without.stderr_text;
  EXPECT_TRUE(with.summary.value("has_ground_truth", false));
  EXPECT_FALSE(without.summary.value("has_ground_truth", true));
  const auto a = navigatorColumns(kWork + "/run_gt_with/log.csv");
  const auto b = navigatorColumns(kWork + "/run_gt_without/log.csv");
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "log.csv row " << i;
  std::cout << "[figures] ground truth independence: " << a.size() << " identical rows" << std::endl;
}

// The bearing-only baseline on the default mission (ours: PerspectiveDefaultMission).
TEST(ClosedLoop, BearingBaseline) {
  RunResult base = navigate("--memory " + quote(memory("perspective")) + " --controller bearing",
                            kWork + "/run_baseline_bearing");
  printFigures("bearing-only baseline", base.summary);
  // The baseline may fail; it must still stop cleanly and say why.
  ASSERT_FALSE(base.summary.is_null());
  EXPECT_TRUE(base.exit_code == 0 || base.exit_code == 1);
  EXPECT_TRUE(base.summary.value("commands_finite", false));
  EXPECT_FALSE(base.summary.value("stop_reason", std::string()).empty());
}

/// Files and their contents under a directory.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    m[e.path().string()] = ss.str();
  }
  return m;
}

TEST(ClosedLoop, BadInputs) {
  const std::string dir = kWork + "/bad";
  fs::remove_all(dir);
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/out/keep.txt") << "an earlier run";
  const auto before = snapshot(dir + "/out");
  // A corrupt memory index.
  fs::copy(memory("perspective"), dir + "/memory", fs::copy_options::recursive);
  {
    std::ofstream(dir + "/memory/memory.yaml", std::ios::trunc) << "vmnav_memory: [unterminated\n";
  }
  // A bad world and a bad camera.
  std::ofstream(dir + "/world.yaml") << "walls: 3\n";
  std::ofstream(dir + "/camera.yaml") << "vmnav_camera: 1\nintrinsics:\n  image_width: 640\n  image_height: 480\n"
                                         "  gx: .nan\n  gy: 400\n  u0: 319.5\n  v0: 239.5\n";
  const std::vector<std::string> cases = {
      "--memory " + quote(dir + "/memory"),
      "--memory " + quote(memory("perspective")) + " --world " + quote(dir + "/world.yaml"),
      "--memory " + quote(memory("perspective")) + " --camera " + quote(dir + "/camera.yaml"),
      "--memory " + quote(memory("perspective")) + " --goal 999999",
      "--memory " + quote(memory("perspective")) + " --start 1,2",
      "--memory " + quote(dir + "/missing"),
      "--memory " + quote(memory("perspective")) + " --method thesis",
      "--memory " + quote(memory("perspective")) + " --without gates,magic",
  };
  for (const std::string& args : cases) {
    RunResult r = navigate(args, dir + "/out");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stderr_text;
    // One line, naming what is wrong.
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find("error"), std::string::npos) << r.stderr_text;
    std::cout << "[bad input] " << args << " -> " << r.stderr_text;
    EXPECT_EQ(snapshot(dir + "/out"), before) << "the existing output was touched by: " << args;
  }
}

}  // namespace
