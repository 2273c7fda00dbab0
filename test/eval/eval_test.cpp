// Ground-truth files, the mission log, the evaluation figures and the trial
// ranges' validation, the teach's sensor record and the trials' sensor draws.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>
#include <visp3/core/vpRxyzVector.h>

#include "vmnav/core/error.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/junction_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/eval/mission_log.h"
#include "vmnav/eval/sim_teach.h"
#include "vmnav/eval/teach_sensor_record.h"
#include "vmnav/eval/trials.h"
#include "vmnav/eval/trials_report.h"
#include "vmnav/sim/world.h"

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

namespace {
/// A straight taught path along +x from (0, 0) to (10, 0): one visual path of two
/// key images (graph only, no pixels) and its ground truth.
struct StraightTaughtPath {
  VisualMemory memory;
  TeachGroundTruth truth;
  Route route;
  StraightTaughtPath() {
    memory.addPath("P0", std::vector<KeyImage>(2));
    const VisualPath& p = memory.paths().front();
    const int a = p.key_ids.at(0), b = p.key_ids.at(1);
    truth.key_images[a] = {a, p.id, 0, 0.0, {0, 0, 0}};
    truth.key_images[b] = {b, p.id, 1, 50.0, {10, 0, 0}};
    for (int i = 0; i <= 500; ++i)
      truth.trajectories[p.id].push_back({i * 0.1, toHomogeneous(Pose2D{i * 0.02, 0, 0})});
    route.found = true;
    route.steps = {{a, p.id, 0}, {b, p.id, 1}};
    RouteSegment seg;
    seg.path_id = p.id;
    seg.first_index = 0;
    seg.last_index = 1;
    seg.first_step = 0;
    route.segments = {seg};
  }
};

/// The lateral figures of a robot driven along x from 0 to `length` (m) at 0.2 m/s,
/// 30 frames/s, `offset(x)` to the left of the taught path.
LateralErrorFigures driveAlong(const StraightTaughtPath& taught, double length,
                               const std::function<double(double)>& offset) {
  MissionEvaluator ev(taught.memory, &taught.truth);
  ev.setRoute(taught.route);
  const double step = 0.2 / 30;
  NavigationStepReport report;
  for (int i = 0; i * step <= length + 1e-12; ++i) {
    const double x = i * step;
    report.frame_index = i;
    report.timestamp = i / 30.0;
    ev.add(report, Pose2D{x, offset(x), 0}, Odometry{report.timestamp, {x, offset(x), 0}});
  }
  return ev.lateralFigures();
}
}  // namespace

// max_lateral_error_m counts from the first frame within 5 cm of the taught path;
// max_held_lateral_offset_m reports an offset held over 1 m of travel from the start.
TEST(MissionEvaluator, HeldLateralOffset) {
  const StraightTaughtPath taught;
  {
    SCOPED_TRACE("holds 25 cm for 4 m, never within 5 cm");
    const LateralErrorFigures f = driveAlong(taught, 4.0, [](double) { return 0.25; });
    ASSERT_TRUE(f.known);
    EXPECT_NEAR(f.max_held_lateral_offset_m, 0.25, 1e-9);
    EXPECT_NEAR(f.max_lateral_error_m, 0.25, 1e-9);  // never converged: every frame
    EXPECT_NEAR(f.max_lateral_error_including_start_m, 0.25, 1e-9);
  }
  {
    SCOPED_TRACE("holds 25 cm for 4 m, then converges (a 4.9 cm peak later)");
    const auto offset = [](double x) {
      if (x < 4.0) return 0.25;
      if (x < 4.5) return 0.25 - (x - 4.0) / 0.5 * 0.23;  // down to 2 cm
      if (x >= 6.0 && x < 6.2) return 0.049;
      return 0.02;
    };
    const LateralErrorFigures f = driveAlong(taught, 8.0, offset);
    EXPECT_LT(f.max_lateral_error_m, MissionEvaluator::kConvergedLateral);  // the figure the issue found
    EXPECT_GE(f.max_lateral_error_m, 0.049 - 1e-9);
    EXPECT_NEAR(f.max_lateral_error_including_start_m, 0.25, 1e-9);
    EXPECT_NEAR(f.max_held_lateral_offset_m, 0.25, 1e-9);  // the held offset is reported
  }
  {
    SCOPED_TRACE("converges from a 25 cm start offset as the control law does (L = 0.3 m)");
    const double L = 0.3;
    const auto offset = [L](double x) { return 0.25 * (1 + x / L) * std::exp(-x / L); };
    const LateralErrorFigures f = driveAlong(taught, 8.0, offset);
    // The stretch from the start: its smallest error is the one after 1 m of travel
    // (a little less than 1 m along x: the sideways motion counts as travel too).
    EXPECT_GE(f.max_held_lateral_offset_m, offset(1.0) - 1e-9);
    EXPECT_LE(f.max_held_lateral_offset_m, offset(0.95));
    EXPECT_LT(f.max_held_lateral_offset_m, MissionEvaluator::kConvergedLateral);
    EXPECT_NEAR(f.max_lateral_error_including_start_m, 0.25, 1e-9);
    EXPECT_LT(f.max_lateral_error_m, MissionEvaluator::kConvergedLateral);
  }
  {
    SCOPED_TRACE("a brief 30 cm peak is not held");
    const LateralErrorFigures f =
        driveAlong(taught, 6.0, [](double x) { return x >= 3.0 && x < 3.3 ? 0.30 : 0.01; });
    EXPECT_NEAR(f.max_held_lateral_offset_m, 0.01, 1e-9);
    EXPECT_NEAR(f.max_lateral_error_m, 0.30, 1e-9);
  }
  {
    SCOPED_TRACE("a run shorter than 1 m holds nothing over 1 m");
    const LateralErrorFigures f = driveAlong(taught, 0.8, [](double) { return 0.25; });
    EXPECT_EQ(f.max_held_lateral_offset_m, 0.0);
    EXPECT_NEAR(f.max_lateral_error_m, 0.25, 1e-9);
  }
}

TEST(MissionLog, RowsHaveEveryColumn) {
  const fs::path f = scratch("log.csv");
  MissionLogWriter log(f.string());
  NavigationStepReport r;
  r.timestamp = 1.5;
  r.event = "a, b";  // commas never break the columns
  r.decided_by = "gate; floor_check_deferred";
  r.plane = "key";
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
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 25) << line;
    // The last two columns name which check decided and the estimate's plane
    // (appended after the truth).
    const std::size_t plane_comma = line.rfind(',');
    const std::size_t decided_comma = line.rfind(',', plane_comma - 1);
    EXPECT_EQ(line.substr(decided_comma + 1, plane_comma - decided_comma - 1),
              rows == 0 ? "decided_by" : "gate; floor_check_deferred")
        << line;
    EXPECT_EQ(line.substr(plane_comma + 1), rows == 0 ? "plane" : "key") << line;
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
                        "final_heading_error_deg", "max_lateral_error_m", "rms_lateral_error_m",
                        "max_lateral_error_including_start_m", "max_held_lateral_offset_m", "mean_frame_ms",
                        "max_frame_ms"})
    EXPECT_TRUE(j.contains(k)) << k;
  MissionSummary blind;
  const auto jb = nlohmann::json::parse(blind.toJson());
  EXPECT_TRUE(jb["final_position_error_m"].is_null());
  EXPECT_TRUE(jb["max_held_lateral_offset_m"].is_null());
}

TEST(TrialRanges, ValidateNamesEveryBadFieldInDeclarationOrder) {
  EXPECT_NO_THROW(TrialRanges{}.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrialRanges r;
  r.max_lateral_offset = nan;
  r.max_heading_offset = 2.0;
  r.max_focal_error = -0.1;
  r.max_principal_point_error = 101;
  r.max_xi_error = 0.6;
  r.gain = {2, 1};
  r.surface_gain_sigma = {0, 1};
  r.noise_sigma = {-1, 3};
  r.drop_probability = 1.5;
  r.occluder_probability = nan;
  r.occluder_start = {0, 2e6};
  r.occluder_duration = {0, 1};
  r.occluder_distance = {nan, 1};
  r.max_occluder_lateral = 6;
  r.max_odometry_scale_error = 0.3;
  r.max_odometry_wheel_asymmetry = -1;
  r.max_odometry_track_error = 0.5;
  r.wheel_slip = {0, 1.5};
  r.min_route_keys = 0;
  r.max_route_keys = -1;
  try {
    r.validate();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "trial ranges: max_lateral_offset = nan (must be within [0, 2]); max_heading_offset = 2 (must be "
              "within [0, 1.570796327]); max_focal_error = -0.1 (must be within [0, 0.5]); "
              "max_principal_point_error = 101 (must be within [0, 100]); max_xi_error = 0.6 (must be within [0, "
              "0.5]); gain = [2, 1] (must be within [0, 10], min <= max); surface_gain_sigma = [0, 1] (must be "
              "within [0, 0.99], min <= max); noise_sigma = [-1, 3] (must be within [0, 100], min <= max); "
              "drop_probability = 1.5 (must be within [0, 1]); occluder_probability = nan (must be within [0, 1]); "
              "occluder_start = [0, 2000000] (must be within [0, 1000000], min <= max); occluder_duration = [0, 1] "
              "(must be within [0.001, 1000000], min <= max); occluder_distance = [nan, 1] (must be within [0, "
              "20], min <= max); max_occluder_lateral = 6 (must be within [0, 5]); max_odometry_scale_error = 0.3 "
              "(must be within [0, 0.2]); max_odometry_wheel_asymmetry = -1 (must be within [0, 0.2]); "
              "max_odometry_track_error = 0.5 (must be within [0, 0.4]); wheel_slip = [0, 1.5] (must be within "
              "[0, 1], min <= max); min_route_keys = 0 (must be >= 1); max_route_keys = -1 (must be 0 or >= "
              "min_route_keys)");
  }
  TrialRanges one;
  one.wheel_slip = {0.5, 0.4};
  try {
    one.validate();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "trial ranges: wheel_slip = [0.5, 0.4] (must be within [0, 1], min <= max)");
  }
}

namespace {
/// Two visual paths of four key images (graph only), P0's last joined to P1's
/// first, with a true pose for every key image.
struct TwoPaths {
  VisualMemory memory;
  TeachGroundTruth truth;
  TwoPaths() {
    memory.addPath("P0", std::vector<KeyImage>(4));
    memory.addPath("P1", std::vector<KeyImage>(4));
    const VisualPath& p0 = memory.paths().at(0);
    const VisualPath& p1 = memory.paths().at(1);
    memory.addJunction(p0.key_ids.back(), p1.key_ids.front());
    for (const VisualPath& p : memory.paths())
      for (std::size_t i = 0; i < p.key_ids.size(); ++i) {
        const int id = p.key_ids[i];
        truth.key_images[id] = {id, p.id, static_cast<int>(i), 0.0, {0.5 * i, p.id * 2.0, 0.0}};
      }
  }
};

/// A lens other than the defaults, as a teach's record would hold it.
TeachSensorRecord realisticRecord() {
  ImageEffects fx;
  fx.setSensorModel(SensorModel::kRealistic);
  fx.vignetting.strength = 0.45;
  fx.vignetting.rim_field_angle = 0.4;
  fx.sensor_noise.read_sigma = 1.25;
  fx.auto_exposure.target = 105.5;
  return TeachSensorRecord::of(fx);
}

/// `d` with its sensor model (vignetting, sensor_noise, auto_exposure and the
/// noise they take over) replaced by `ref`'s: the trials.csv row of every
/// other draw.
std::string rowWithoutSensor(TrialDraw d, const TrialDraw& ref) {
  d.effects.vignetting = ref.effects.vignetting;
  d.effects.sensor_noise = ref.effects.sensor_noise;
  d.effects.auto_exposure = ref.effects.auto_exposure;
  d.effects.noise_sigma = ref.effects.noise_sigma;
  TrialResult res;
  res.draw = d;
  return trialsCsvRow(res);
}
}  // namespace

// The trials draw the sensor model last: switching it on or off, and the teach's
// lens, change no other draw; in a realistic trial the drawn noise is the read
// noise, and trials.csv reports the drawn values.
TEST(Trials, SensorModelDrawnLastAndReported) {
  TwoPaths m;
  CameraRig rig;
  rig.camera = CentralCamera::pinhole(640, 480, 421.5);
  TrialRanges realistic;  // the default: realistic
  TrialRanges ideal;
  ideal.sensor = SensorModel::kIdeal;
  EXPECT_EQ(realistic.sensor, SensorModel::kRealistic);
  TeachGroundTruth with_lens = m.truth;
  with_lens.sensor = realisticRecord();
  for (int index = 0; index < 5; ++index) {
    SCOPED_TRACE("trial " + std::to_string(index));
    const TrialDraw r = drawTrial(realistic, m.memory, m.truth, rig, 2, index);
    const TrialDraw i = drawTrial(ideal, m.memory, m.truth, rig, 2, index);
    const TrialDraw rl = drawTrial(realistic, m.memory, with_lens, rig, 2, index);
    const TrialDraw il = drawTrial(ideal, m.memory, with_lens, rig, 2, index);
    // Every other draw, i.e. every other column of trials.csv, is the same.
    EXPECT_EQ(rowWithoutSensor(r, i), rowWithoutSensor(i, i));
    EXPECT_EQ(rowWithoutSensor(rl, i), rowWithoutSensor(i, i));
    EXPECT_EQ(rowWithoutSensor(il, i), rowWithoutSensor(i, i));
    EXPECT_EQ(r.effects.occluders.size(), i.effects.occluders.size());
    EXPECT_FALSE(i.effects.hasSensorModel());
    EXPECT_FALSE(il.effects.hasSensorModel());  // ideal: as before, whatever the teach
    EXPECT_EQ(il.effects.noise_sigma, i.effects.noise_sigma);
    // Realistic: the noise and the auto-exposure drawn, the lens the teach's
    // (none here: no record).
    EXPECT_TRUE(r.effects.sensor_noise.enabled && r.effects.auto_exposure.enabled);
    EXPECT_FALSE(r.effects.vignetting.enabled);
    EXPECT_EQ(r.effects.noise_sigma, 0.0);
    EXPECT_EQ(r.effects.sensor_noise.read_sigma, i.effects.noise_sigma);
    EXPECT_GE(r.effects.sensor_noise.conversion_gain, 8.0);
    EXPECT_LE(r.effects.sensor_noise.conversion_gain, 32.0);
    EXPECT_GE(r.effects.auto_exposure.target, 100.0);
    EXPECT_LE(r.effects.auto_exposure.target, 120.0);
    // The lens does not change the per-trial sensor draws either.
    EXPECT_EQ(rl.effects.sensor_noise.conversion_gain, r.effects.sensor_noise.conversion_gain);
    EXPECT_EQ(rl.effects.sensor_noise.read_sigma, r.effects.sensor_noise.read_sigma);
    EXPECT_EQ(rl.effects.auto_exposure.target, r.effects.auto_exposure.target);
    r.effects.validate();
    rl.effects.validate();

    TrialResult res;
    res.draw = r;
    const std::string header = trialsCsvHeader(), row = trialsCsvRow(res);
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
    for (const char* col : {",sensor,", ",vignetting_strength,", ",read_sigma,", ",conversion_gain_e_per_level,",
                            ",auto_exposure_target,", ",exposure_gain_min,", ",exposure_gain_max,"})
      EXPECT_NE(header.find(col), std::string::npos) << col;
    EXPECT_NE(row.find(",realistic,0,"), std::string::npos) << row;  // no vignetting
    res.draw = rl;
    EXPECT_NE(trialsCsvRow(res).find(",realistic,0.45,"), std::string::npos) << trialsCsvRow(res);
    res.draw = i;
    EXPECT_NE(trialsCsvRow(res).find(",ideal,"), std::string::npos);
  }
  TrialRanges bad;
  bad.conversion_gain = {-0.1, 0.5};
  try {
    bad.validate();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conversion_gain = [-0.1, 0.5]"), std::string::npos) << e.what();
  }
}

// A trial's lens is the teach's (docs/design.md §7.1): the vignetting of the
// record, every field, in every realistic trial; none when the teach was ideal.
TEST(Trials, TrialLensIsTheTeachs) {
  TwoPaths m;
  CameraRig rig;
  rig.camera = CentralCamera::pinhole(640, 480, 421.5);
  const TrialRanges realistic;
  m.truth.sensor = realisticRecord();
  const VignettingOptions& taught = m.truth.sensor->vignetting;
  for (int index = 0; index < 5; ++index) {
    const TrialDraw d = drawTrial(realistic, m.memory, m.truth, rig, 7, index);
    EXPECT_TRUE(d.effects.vignetting.enabled) << index;
    EXPECT_EQ(d.effects.vignetting.strength, taught.strength) << index;
    EXPECT_EQ(d.effects.vignetting.rim_field_angle, taught.rim_field_angle) << index;
  }
  // Taught with the ideal sensor: no lens in the trials.
  m.truth.sensor = TeachSensorRecord::of(ImageEffects{});
  EXPECT_FALSE(drawTrial(realistic, m.memory, m.truth, rig, 7, 0).effects.vignetting.enabled);
  // And through the ground truth files: the record read back gives the same lens.
  m.truth.sensor = realisticRecord();
  m.truth.world = "default.yaml";
  const fs::path d = scratch("gt_lens");
  saveTeachGroundTruth(m.truth, d.string());
  const TeachGroundTruth back = loadTeachGroundTruth(d.string());
  ASSERT_TRUE(back.sensor);
  const TrialDraw a = drawTrial(realistic, m.memory, m.truth, rig, 7, 3);
  const TrialDraw b = drawTrial(realistic, m.memory, back, rig, 7, 3);
  EXPECT_EQ(rowWithoutSensor(a, a), rowWithoutSensor(b, a));
  EXPECT_EQ(b.effects.vignetting.strength, taught.strength);
  EXPECT_EQ(b.effects.vignetting.rim_field_angle, taught.rim_field_angle);
}

namespace {
void expectSameRecord(const TeachSensorRecord& a, const TeachSensorRecord& b) {
  EXPECT_EQ(a.vignetting.enabled, b.vignetting.enabled);
  EXPECT_EQ(a.vignetting.strength, b.vignetting.strength);
  EXPECT_EQ(a.vignetting.rim_field_angle, b.vignetting.rim_field_angle);
  EXPECT_EQ(a.sensor_noise.enabled, b.sensor_noise.enabled);
  EXPECT_EQ(a.sensor_noise.read_sigma, b.sensor_noise.read_sigma);
  EXPECT_EQ(a.sensor_noise.conversion_gain, b.sensor_noise.conversion_gain);
  EXPECT_EQ(a.auto_exposure.enabled, b.auto_exposure.enabled);
  EXPECT_EQ(a.auto_exposure.target, b.auto_exposure.target);
  EXPECT_EQ(a.auto_exposure.time_constant, b.auto_exposure.time_constant);
  EXPECT_EQ(a.auto_exposure.min_gain, b.auto_exposure.min_gain);
  EXPECT_EQ(a.auto_exposure.max_gain, b.auto_exposure.max_gain);
  EXPECT_EQ(a.noise_sigma, b.noise_sigma);
}
}  // namespace

// The teach's sensor record reads back exactly, alone and inside the ground
// truth; a ground truth without it (written before the record) reads as none.
TEST(TeachSensorRecord, RoundTrip) {
  TeachSensorRecord r = realisticRecord();
  r.vignetting.strength = 0.1 + 0.2;  // not a short decimal
  r.noise_sigma = 2.0 / 3.0;
  const fs::path f = scratch("sensor.yaml");
  saveTeachSensorRecord(r, f.string());
  expectSameRecord(loadTeachSensorRecord(f.string()), r);
  const TeachSensorRecord ideal = TeachSensorRecord::of(ImageEffects{});
  saveTeachSensorRecord(ideal, f.string());
  expectSameRecord(loadTeachSensorRecord(f.string()), ideal);
  EXPECT_FALSE(loadTeachSensorRecord(f.string()).vignetting.enabled);

  TeachGroundTruth t;
  t.key_images[0] = {0, 0, 0, 0.0, {0, 0, 0}};
  const fs::path d = scratch("gt_sensor");
  saveTeachGroundTruth(t, d.string());
  EXPECT_FALSE(fs::exists(d / kTeachSensorFile));
  EXPECT_FALSE(loadTeachGroundTruth(d.string()).sensor);
  t.sensor = r;
  saveTeachGroundTruth(t, d.string());
  ASSERT_TRUE(fs::exists(d / kTeachSensorFile));
  const TeachGroundTruth b = loadTeachGroundTruth(d.string());
  ASSERT_TRUE(b.sensor);
  expectSameRecord(*b.sensor, r);
  EXPECT_EQ(b.key_images.size(), 1u);

  TeachSensorRecord bad = r;
  bad.vignetting.strength = 2.0;
  EXPECT_THROW(saveTeachSensorRecord(bad, f.string()), InputError);
}

// A bad value in the record names the file, the field and the value.
TEST(TeachSensorRecord, BadValuesNameFileFieldAndValue) {
  const fs::path f = scratch("bad_sensor.yaml");
  saveTeachSensorRecord(realisticRecord(), f.string());
  std::string good;
  {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    good = ss.str();
  }
  struct Case {
    std::string from, to;  ///< replace the line(s) beginning with `from` by `to`
    std::string field, value;
  };
  const std::vector<Case> cases = {
      {"  strength: 0.45", "  strength: .nan", "vignetting.strength", "nan"},
      {"  strength: 0.45", "  strength: 1.5", "vignetting.strength", "1.5"},
      {"  strength: 0.45", "  strength: strong", "vignetting.strength", "strong"},
      {"  strength: 0.45", "  strength: [0.4]", "vignetting.strength", "expected a number"},
      {"  strength: 0.45", "", "vignetting.strength", "missing"},
      {"vignetting:\n  enabled: true", "vignetting:\n  enabled: 3", "vignetting.enabled", "3"},
      {"  rim_field_angle: 0.4", "  rim_field_angle: -.inf", "vignetting.rim_field_angle", "-inf"},
      {"  conversion_gain: 16", "  conversion_gain: 0", "sensor_noise.conversion_gain", "0"},
      {"  read_sigma: 1.25", "  read_sigma: -1", "sensor_noise.read_sigma", "-1"},
      {"  target: 105.5", "  target: 300", "auto_exposure.target", "300"},
      {"  max_gain: 8", "  max_gain: 0.2", "auto_exposure.max_gain", "0.2"},
      // Each value valid alone, not together: the block is named.
      {"  min_gain: 0.25\n  max_gain", "  min_gain: 6\n  max_gain: 5", "auto_exposure", "max_gain = 5"},
      {"noise_sigma: 0", "noise_sigma: -2", "noise_sigma", "-2"},
      {"noise_sigma: 0", "noise_sigma: 0\nlens: 1", "lens", "unknown field"},
      {"  read_sigma: 1.25", "  read_sigma: 1.25\n  gain: 2", "sensor_noise.gain", "unknown field"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::size_t at = good.find("\n" + c.from);
    ASSERT_NE(at, std::string::npos) << c.from << " not in\n" << good;
    const std::size_t end = good.find('\n', at + 1 + c.from.size());
    std::string text = good;
    text.replace(at + 1, end - at, c.to.empty() ? "" : c.to + "\n");
    std::ofstream(f, std::ios::trunc) << text;
    try {
      loadTeachSensorRecord(f.string());
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), f.string());
      EXPECT_EQ(e.field(), c.field) << what;
      EXPECT_NE(what.find(f.string()), std::string::npos) << what;
      EXPECT_NE(what.find(c.value), std::string::npos) << what;
    }
  }
  // In a ground-truth directory, the same error.
  const fs::path d = scratch("gt_bad_sensor");
  TeachGroundTruth t;
  t.key_images[0] = {0, 0, 0, 0.0, {0, 0, 0}};
  saveTeachGroundTruth(t, d.string());
  std::ofstream(d / kTeachSensorFile) << "vignetting: 1\n";
  EXPECT_THROW(loadTeachGroundTruth(d.string()), InputError);
}

// A simulated teach records the sensor it rendered with in its ground truth.
TEST(TeachSensorRecord, SimulatedTeachRecordsItsSensor) {
  const World world = loadWorld("default");
  SimTeachConfig cfg;
  cfg.world = &world;
  cfg.rig = loadCameraRig("perspective");
  cfg.paths = {TaughtPath{"P0", {{2.0, 1.3}, {2.5, 1.3}}}};
  cfg.simulator.camera_rate = 5.0;
  cfg.simulator.effects.setSensorModel(SensorModel::kRealistic);
  cfg.simulator.effects.vignetting.strength = 0.35;
  const SimTeachResult res = runSimTeach(cfg);
  ASSERT_TRUE(res.truth.sensor);
  expectSameRecord(*res.truth.sensor, TeachSensorRecord::of(cfg.simulator.effects));
  EXPECT_TRUE(res.truth.sensor->vignetting.enabled);
  cfg.simulator.effects = ImageEffects{};
  const SimTeachResult ideal = runSimTeach(cfg);
  ASSERT_TRUE(ideal.truth.sensor);
  EXPECT_FALSE(ideal.truth.sensor->vignetting.enabled);
}

// The hand-eye error (docs/design.md §8): drawn last, within its bounds, and
// applied to the navigator's rig only as a height change of the camera centre
// and a rotation about the robot's y and z axes through it.
TEST(Trials, HandEyeErrorDrawnLastAndAppliedAboutTheCameraCentre) {
  TwoPaths m;
  CameraRig rig = loadCameraRig("perspective");
  TrialRanges off, on;
  on.setHandEyeError(true);
  EXPECT_EQ(on.max_camera_height_error, 0.01);
  EXPECT_NEAR(on.max_camera_tilt_error, M_PI / 180, 1e-15);
  bool moved = false;
  for (int index = 0; index < 20; ++index) {
    SCOPED_TRACE("trial " + std::to_string(index));
    const TrialDraw a = drawTrial(off, m.memory, m.truth, rig, 3, index);
    TrialDraw b = drawTrial(on, m.memory, m.truth, rig, 3, index);
    EXPECT_EQ(a.camera_height_error_m, 0.0);
    EXPECT_LE(std::abs(b.camera_height_error_m), 0.01);
    EXPECT_LE(std::abs(b.camera_tilt_error_rad), M_PI / 180);
    EXPECT_LE(std::abs(b.camera_yaw_error_rad), M_PI / 180);
    moved = moved || b.camera_height_error_m != 0.0;
    const CameraRig ra = perturbedRig(rig, a), rb = perturbedRig(rig, b);
    // Without it the mounting is exact.
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_EQ(ra.rMc[r][c], rig.rMc[r][c]);
    // With it: the centre moved up or down only, the axes turned by the drawn angles.
    EXPECT_NEAR(rb.rMc[0][3], rig.rMc[0][3], 1e-12);
    EXPECT_NEAR(rb.rMc[1][3], rig.rMc[1][3], 1e-12);
    EXPECT_NEAR(rb.rMc[2][3], rig.rMc[2][3] + b.camera_height_error_m, 1e-12);
    const vpRotationMatrix turn = rb.rMc.getRotationMatrix() * rig.rMc.getRotationMatrix().inverse();
    const vpRxyzVector xyz(turn);
    EXPECT_NEAR(xyz[0], 0.0, 1e-12);
    EXPECT_NEAR(xyz[1], b.camera_tilt_error_rad, 1e-12);
    EXPECT_NEAR(xyz[2], b.camera_yaw_error_rad, 1e-12);
    // Every other draw is the same with it and without it.
    b.camera_height_error_m = b.camera_tilt_error_rad = b.camera_yaw_error_rad = 0.0;
    TrialResult x, y;
    x.draw = a;
    y.draw = b;
    EXPECT_EQ(trialsCsvRow(x), trialsCsvRow(y));
  }
  EXPECT_TRUE(moved);
}

// Junctions against the truth (docs/design.md §8): over seeded random key
// poses, a junction is wrong exactly when its key images were taught farther
// apart than 3 m or more than 60 deg apart in heading; the true pose of `from`
// in `to`'s frame maps back to the world offset.
TEST(JunctionTruth, WrongExactlyBeyondTheBoundsAndTruePoseInTheTargetFrame) {
  std::mt19937_64 rng(17);
  auto u = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int trial = 0; trial < 200; ++trial) {
    VisualMemory memory;
    memory.addPath("P0", std::vector<KeyImage>(2));
    memory.addPath("P1", std::vector<KeyImage>(2));
    const int from = memory.paths()[0].key_ids[1], to = memory.paths()[1].key_ids[0];
    memory.addJunction(from, to);
    TeachGroundTruth truth;
    const Pose2D g{u(-10, 10), u(-10, 10), u(-M_PI, M_PI)};
    const double d = u(0.0, 6.0), dir = u(-M_PI, M_PI), dh = u(-2.0, 2.0);
    const Pose2D f{g.x + d * std::cos(dir), g.y + d * std::sin(dir), std::remainder(g.yaw + dh, 2 * M_PI)};
    truth.key_images[from] = {from, 0, 1, 0.0, f};
    truth.key_images[to] = {to, 1, 0, 0.0, g};
    const std::vector<JunctionTruth> c = checkJunctions(memory, truth);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_TRUE(c[0].known);
    EXPECT_EQ(c[0].label, "P0[1] -> P1[0]");
    EXPECT_NEAR(c[0].distance_m, d, 1e-9);
    EXPECT_NEAR(c[0].heading_rad, dh, 1e-9);
    EXPECT_EQ(c[0].wrong, d > 3.0 || std::abs(dh) > M_PI / 3) << d << " " << dh;
    EXPECT_NEAR(g.x + std::cos(g.yaw) * c[0].true_s - std::sin(g.yaw) * c[0].true_y, f.x, 1e-9);
    EXPECT_NEAR(g.y + std::sin(g.yaw) * c[0].true_s + std::cos(g.yaw) * c[0].true_y, f.y, 1e-9);
    EXPECT_EQ(countWrongJunctions(c), c[0].wrong ? 1 : 0);
    truth.key_images.erase(to);  // an end without a true pose: unknown, not wrong
    const std::vector<JunctionTruth> unknown = checkJunctions(memory, truth);
    EXPECT_FALSE(unknown[0].known);
    EXPECT_FALSE(unknown[0].wrong);
  }
  JunctionTruthOptions bad;
  bad.max_distance = 0.0;
  bad.max_heading = 4.0;
  try {
    bad.validate();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_distance = 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_heading = 4"), std::string::npos) << e.what();
  }
}

// Changes drawn per trial (docs/design.md §8, "Changed worlds"): each level
// changes what its numbers say, moved boxes keep clear of the taught paths,
// the same seed and index give the same change, and kNone gives none.
TEST(TrialWorldChange, EachLevelChangesWhatItsNumbersSay) {
  const World w = loadWorld("default");
  // Taught paths along y = 4 through both rooms, and along y = 1.45, 0.55 m
  // from the boxes at y = 0.6: moves towards it must be refused.
  TeachGroundTruth truth;
  const double lines[] = {4.0, 1.45};
  for (int k = 0; k < 2; ++k)
    for (double x = 0.5; x <= 11.5; x += 0.05) {
      StampedPose p;
      p.wMr.buildFrom(x, lines[k], 0.0, 0.0, 0.0, 0.0);
      truth.trajectories[k].push_back(p);
    }
  for (ChangeLevel level : {ChangeLevel::kMild, ChangeLevel::kModerate, ChangeLevel::kStrong}) {
    const ChangeLevelSpec s = ChangeLevelSpec::of(level);
    for (int index = 0; index < 10; ++index) {
      SCOPED_TRACE(toString(level) + " trial " + std::to_string(index));
      std::mt19937_64 a(changeSeed(2, index)), b(changeSeed(2, index));
      const WorldChange c = drawWorldChange(w, truth, level, a);
      const WorldChange again = drawWorldChange(w, truth, level, b);
      EXPECT_EQ(c.remove_posters, again.remove_posters);
      EXPECT_EQ(c.swap_posters, again.swap_posters);
      ASSERT_EQ(c.move_boxes.size(), again.move_boxes.size());
      EXPECT_EQ(c.remove_posters.size(), static_cast<std::size_t>(std::lround(s.posters_removed * w.posters.size())));
      EXPECT_EQ(c.swap_posters.size(), static_cast<std::size_t>(s.poster_swaps));
      EXPECT_LE(c.move_boxes.size(), static_cast<std::size_t>(std::lround(s.boxes_moved * w.boxes.size())));
      EXPECT_EQ(c.lights_off.size(), static_cast<std::size_t>(s.lights_off));
      EXPECT_EQ(c.dim_lights.size(), static_cast<std::size_t>(s.lights_dimmed));
      ASSERT_TRUE(c.ambient.has_value());
      EXPECT_DOUBLE_EQ(*c.ambient, w.ambient * s.ambient_factor);
      for (const BoxMove& m : c.move_boxes) {
        EXPECT_LE(m.by.norm(), s.max_box_shift + 1e-12);
        EXPECT_LE(std::abs(m.turn), s.max_box_turn + 1e-12);
      }
      const World v = applyWorldChange(w, c);
      for (const Box& box : v.boxes) {  // every footprint keeps 0.45 m from both paths (x 0.5-11.5)
        const double half_y = 0.5 * (std::abs(box.size.x() * std::sin(box.yaw)) +
                                     std::abs(box.size.y() * std::cos(box.yaw)));
        for (double y : lines) EXPECT_GE(std::abs(box.center.y() - y) - half_y, 0.45 - 0.05 - 1e-9);
      }
      EXPECT_EQ(v.posters.size(), w.posters.size() - c.remove_posters.size());
    }
  }
  std::mt19937_64 rng(1);
  EXPECT_TRUE(drawWorldChange(w, truth, ChangeLevel::kNone, rng).empty());
  EXPECT_EQ(parseChangeLevel("moderate"), ChangeLevel::kModerate);
  EXPECT_THROW(parseChangeLevel("huge"), InputError);
  // Another index, another change.
  std::mt19937_64 r0(changeSeed(2, 0)), r1(changeSeed(2, 1));
  EXPECT_NE(drawWorldChange(w, truth, ChangeLevel::kStrong, r0).remove_posters,
            drawWorldChange(w, truth, ChangeLevel::kStrong, r1).remove_posters);
}
