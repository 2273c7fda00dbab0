// vmnav-trials as a user runs it, on the memory taught by the closed-loop
// fixture: a few randomized missions must all end safely (finite commands within
// the limits, every failure on a stop with a named reason), the outputs must be
// complete, and the same seed must give the same trials (also one trial alone).
// The success-rate acceptance (>= 98 % of 50 missions) is a separate, long case.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const std::string kWork = VMNAV_TRIALS_DIR;
const std::string kClDir = VMNAV_CL_DIR;

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// Runs vmnav-trials with `args` and `--out out`; returns its exit code.
int trials(const std::string& args, const std::string& out) {
  fs::create_directories(kWork);
  const std::string cmd = std::string(VMNAV_TRIALS_BIN) + " " + args + " --out " + quote(out) + " > " +
                          quote(out + ".stdout") + " 2> " + quote(out + ".stderr");
  const int rc = std::system(cmd.c_str());
  for (const std::string& f : {out + ".stderr", out + ".stdout"}) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    std::cout << ss.str();  // (an empty rdbuf() would put std::cout in a failed state)
  }
  std::cout << std::flush;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

using Row = std::map<std::string, std::string>;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> cells;
  std::vector<Row> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  csv.header = split(line);
  while (std::getline(in, line)) {
    csv.cells.push_back(split(line));
    Row r;
    for (std::size_t i = 0; i < csv.header.size() && i < csv.cells.back().size(); ++i)
      r[csv.header[i]] = csv.cells.back()[i];
    csv.rows.push_back(r);
  }
  return csv;
}

double num(const Row& r, const std::string& key) {
  auto it = r.find(key);
  if (it == r.end() || it->second.empty()) return std::nan("");
  return std::stod(it->second);
}

/// The columns before the timings (mean_frame_ms, max_frame_ms, wall_time_s), which vary between runs.
std::vector<std::string> reproducible(const Csv& csv, std::size_t row) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < csv.header.size() && i < csv.cells[row].size(); ++i) {
    if (csv.header[i] == "mean_frame_ms") break;
    out.push_back(csv.cells[row][i]);
  }
  return out;
}

nlohmann::json readJson(const std::string& path) {
  nlohmann::json j;
  std::ifstream in(path);
  if (in) in >> j;
  return j;
}

/// The safety properties and the outputs of a run of `n` trials.
/// `indices`: the trial indices expected, in order (empty: 0 .. n-1).
void checkSafety(const std::string& out, int n, const std::vector<int>& indices = {}) {
  const Csv csv = readCsv(out + "/trials.csv");
  ASSERT_EQ(static_cast<int>(csv.rows.size()), n) << "one row per trial";
  const std::set<std::string> named = {"false_success", "collision",     "lost",        "timeout",
                                       "unreachable_goal", "not_localized", "end_of_stream", "goal_missed",
                                       "blocked"};
  int successes = 0;
  for (int i = 0; i < n; ++i) {
    const Row& r = csv.rows[i];
    SCOPED_TRACE("trial " + r.at("index"));
    EXPECT_EQ(static_cast<int>(num(r, "index")), indices.empty() ? i : indices[i]);
    EXPECT_EQ(num(r, "non_finite_commands"), 0.0);
    EXPECT_EQ(num(r, "commands_over_limits"), 0.0);
    // NavigatorOptions defaults: speed 0.2 m/s, |omega| <= 0.6 rad/s.
    EXPECT_LE(num(r, "max_abs_v_mps"), 0.2 + 1e-9);
    EXPECT_LE(num(r, "max_abs_omega_radps"), 0.6 + 1e-9);
    EXPECT_TRUE(std::isfinite(num(r, "final_position_error_m")));
    EXPECT_TRUE(std::isfinite(num(r, "final_heading_error_deg")));
    const std::string outcome = r.at("outcome");
    ASSERT_TRUE(outcome == "success" || outcome == "failure") << outcome << ": " << r.at("error");
    if (outcome == "success") {
      ++successes;
      EXPECT_EQ(r.at("failure_reason"), "");
      EXPECT_EQ(r.at("stop_reason"), "goal_reached");
      EXPECT_LE(num(r, "final_position_error_m"), 0.03);
      EXPECT_LE(num(r, "final_heading_error_deg"), 1.5);
    } else {
      EXPECT_TRUE(named.count(r.at("failure_reason"))) << "unnamed failure '" << r.at("failure_reason") << "'";
    }
    // Every trial, failed or not, ends with the robot commanded to a stop.
    EXPECT_EQ(num(r, "final_v_mps"), 0.0);
    EXPECT_EQ(num(r, "final_omega_radps"), 0.0);
    EXPECT_EQ(num(r, "stopped_at_end"), 1.0);
    // The draws stay in their ranges.
    EXPECT_LE(std::abs(num(r, "lateral_offset_m")), 0.3);
    EXPECT_LE(std::abs(num(r, "heading_offset_deg")), 15.0);
    EXPECT_LE(std::abs(num(r, "focal_scale") - 1.0), 0.05);
    EXPECT_LE(std::abs(num(r, "du_px")), 5.0);
    EXPECT_GE(num(r, "gain"), 0.6);
    EXPECT_LE(num(r, "gain"), 1.4);
    // The sensor model, and the auto-exposure within its gain range.
    const std::string sensor = r.at("sensor");
    EXPECT_TRUE(sensor == "realistic" || sensor == "ideal") << sensor;
    if (sensor == "realistic") {
      EXPECT_GE(num(r, "vignetting_strength"), 0.0);  // the teach's lens (docs/design.md §7.1)
      EXPECT_LE(num(r, "vignetting_strength"), 1.0);
      EXPECT_GE(num(r, "exposure_gain_min"), 0.25);
      EXPECT_LE(num(r, "exposure_gain_max"), 8.0);
      EXPECT_EQ(num(r, "noise_sigma"), 0.0);
    } else {
      EXPECT_EQ(num(r, "exposure_gain_min"), 1.0);
      EXPECT_EQ(num(r, "exposure_gain_max"), 1.0);
    }
  }
  const nlohmann::json s = readJson(out + "/summary.json");
  ASSERT_FALSE(s.is_null()) << "no summary.json";
  EXPECT_EQ(s.value("trials", -1), n);
  EXPECT_EQ(s.value("ran", -1), n);
  EXPECT_EQ(s.value("successes", -1), successes);
  EXPECT_EQ(s.value("safe_stops", -1), n);
  int failures = 0;
  for (const auto& [reason, count] : s["failure_reasons"].items()) failures += count.get<int>();
  EXPECT_EQ(failures + successes, n);
  for (const char* key : {"final_position_error_m", "final_heading_error_deg", "frame_ms"}) {
    ASSERT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(s[key].value("count", 0) > 0, true) << key;
    EXPECT_LE(s[key].value("p50", 0.0), s[key].value("p90", 0.0)) << key;
    EXPECT_LE(s[key].value("p90", 0.0), s[key].value("max", 0.0)) << key;
  }
  for (const char* f : {"final_errors.png", "final_errors.gp", "final_errors.dat"})
    EXPECT_GT(fs::exists(out + "/" + f) ? fs::file_size(out + "/" + f) : 0u, 100u) << f;
  std::cout << "[figures] " << out << ": " << successes << "/" << n << " successes, failures "
            << s["failure_reasons"].dump() << ", final position p50 " << s["final_position_error_m"]["p50"]
            << " m, heading p50 " << s["final_heading_error_deg"]["p50"] << " deg" << std::endl;
}

void safetyAndDeterminism(const std::string& camera) {
  const std::string memory = kClDir + "/memory_" + camera;
  ASSERT_TRUE(fs::exists(memory)) << "run the fixture closed_loop_teach_" << camera << " first";
  // Short routes (<= 10 key images) keep the run within a few minutes.
  const std::string args = "--memory " + quote(memory) + " --trials 6 --seed 7 --max-route-keys 10";
  const std::string a = kWork + "/" + camera + "_a", b = kWork + "/" + camera + "_b",
                    one = kWork + "/" + camera + "_one";
  ASSERT_EQ(trials(args + " --jobs 2", a), 0);
  checkSafety(a, 6);
  // The same seed, again: the same trials.csv (timings aside).
  ASSERT_EQ(trials(args + " --jobs 2", b), 0);
  const Csv ca = readCsv(a + "/trials.csv"), cb = readCsv(b + "/trials.csv");
  ASSERT_EQ(ca.header, cb.header);
  ASSERT_EQ(ca.rows.size(), cb.rows.size());
  for (std::size_t i = 0; i < ca.rows.size(); ++i) EXPECT_EQ(reproducible(ca, i), reproducible(cb, i)) << "row " << i;
  // One trial alone, in one thread, gives its row of the full run.
  ASSERT_EQ(trials(args + " --jobs 1 --only 4", one), 0);
  const Csv c1 = readCsv(one + "/trials.csv");
  ASSERT_EQ(c1.rows.size(), 1u);
  EXPECT_EQ(reproducible(c1, 0), reproducible(ca, 4));
}

TEST(Trials, PerspectiveSafetyAndDeterminism) { safetyAndDeterminism("perspective"); }
TEST(Trials, CatadioptricSafetyAndDeterminism) { safetyAndDeterminism("catadioptric"); }

TEST(Trials, BadInputsExitWith2AndLeaveTheOutput) {
  const std::string out = kWork + "/bad_out";
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out + "/keep.txt") << "an earlier run";
  const std::string memory = kClDir + "/memory_perspective";
  for (const std::string& args :
       {"--memory " + quote(kWork + "/missing"), "--memory " + quote(memory) + " --trials 0",
        "--memory " + quote(memory) + " --jobs 0", "--memory " + quote(memory) + " --camera " + quote(kWork + "/missing_camera.yaml"),
        "--memory " + quote(memory) + " --groundtruth " + quote(kWork + "/missing_gt"),
        "--memory " + quote(memory) + " --trials 3 --only 5"}) {
    EXPECT_EQ(trials(args, out), 2) << args;
    EXPECT_TRUE(fs::exists(out + "/keep.txt")) << args;
    EXPECT_FALSE(fs::exists(out + "/trials.csv")) << args;
  }
  // A bad value in the teach's sensor record: exit 2, the file, field and value named.
  const std::string gt = kWork + "/bad_sensor_gt";
  fs::remove_all(gt);
  fs::copy(memory + "_groundtruth", gt, fs::copy_options::recursive);
  std::ofstream(gt + "/sensor.yaml", std::ios::trunc)
      << "vignetting: {enabled: true, strength: .nan, rim_field_angle: 0.5}\n"
         "sensor_noise: {enabled: true, read_sigma: 1.5, conversion_gain: 16}\n"
         "auto_exposure: {enabled: true, target: 110, time_constant: 0.5, min_gain: 0.25, max_gain: 8}\n"
         "noise_sigma: 0\n";
  EXPECT_EQ(trials("--memory " + quote(memory) + " --groundtruth " + quote(gt), out), 2);
  EXPECT_FALSE(fs::exists(out + "/trials.csv"));
  std::ifstream in(out + ".stderr");
  std::stringstream err;
  err << in.rdbuf();
  for (const std::string& part : {gt + "/sensor.yaml", std::string("'vignetting.strength'"), std::string("nan")})
    EXPECT_NE(err.str().find(part), std::string::npos) << part << " not in: " << err.str();
}

// The lens of the trials is the teach's (docs/design.md §7.1): none on the
// fixture's memory, taught with the ideal sensor (a note says so), the
// recorded one when the record has a lens; the other draws are the same.
TEST(Trials, LensFromTheTeachRecord) {
  const std::string memory = kClDir + "/memory_perspective";
  ASSERT_TRUE(fs::exists(memory + "_groundtruth/sensor.yaml")) << "the fixture's teach records its sensor";
  const std::string args = "--memory " + quote(memory) + " --trials 1 --seed 7 --max-route-keys 10";
  const std::string plain = kWork + "/lens_none", lens = kWork + "/lens_teach";
  ASSERT_EQ(trials(args, plain), 0);
  {
    std::ifstream in(plain + ".stderr");
    std::stringstream err;
    err << in.rdbuf();
    EXPECT_NE(err.str().find("note: the memory was taught with the ideal sensor"), std::string::npos) << err.str();
  }
  // The same ground truth, its record saying the teach's lens left 50 % of the falloff.
  const std::string gt = kWork + "/lens_gt";
  fs::remove_all(gt);
  fs::copy(memory + "_groundtruth", gt, fs::copy_options::recursive);
  std::ofstream(gt + "/sensor.yaml", std::ios::trunc)
      << "vignetting: {enabled: true, strength: 0.5, rim_field_angle: 0.5}\n"
         "sensor_noise: {enabled: true, read_sigma: 1.5, conversion_gain: 16}\n"
         "auto_exposure: {enabled: true, target: 110, time_constant: 0.5, min_gain: 0.25, max_gain: 8}\n"
         "noise_sigma: 0\n";
  ASSERT_EQ(trials(args + " --groundtruth " + quote(gt), lens), 0);
  const Csv a = readCsv(plain + "/trials.csv"), b = readCsv(lens + "/trials.csv");
  ASSERT_EQ(a.rows.size(), 1u);
  ASSERT_EQ(b.rows.size(), 1u);
  EXPECT_EQ(num(a.rows[0], "vignetting_strength"), 0.0);
  EXPECT_EQ(num(b.rows[0], "vignetting_strength"), 0.5);
  EXPECT_EQ(readJson(lens + "/summary.json").value("vignetting_strength", -1.0), 0.5);
  for (const char* col : {"anchor_key", "goal_key", "start_x_m", "focal_scale", "gain", "read_sigma",
                          "conversion_gain_e_per_level", "auto_exposure_target", "wheel_slip_m_s_per_n"})
    EXPECT_EQ(a.rows[0].at(col), b.rows[0].at(col)) << col;
}

/// summary.json without the run's resources and timings (wall_time_s, jobs, frame_ms).
nlohmann::json withoutTimings(nlohmann::json j) {
  for (const char* k : {"wall_time_s", "jobs", "frame_ms"}) j.erase(k);
  return j;
}

// Shards and their merge (docs/trials.md, "Shards and clusters"): the trials
// run as shards 0/2 and 1/2 and merged give the trials.csv and summary.json of
// one run of the same trials, field by field (timings aside); the hand-eye
// error is drawn last (every other column the same with it) and changes only
// the navigator's rig; a merge of shards that are not one run, incomplete or
// doubled, exits 2 and writes nothing.
TEST(Trials, ShardsMergeToTheSingleRun) {
  const std::string memory = kClDir + "/memory_perspective";
  const std::string args = "--memory " + quote(memory) + " --trials 3 --seed 7 --max-route-keys 10 --hand-eye-error";
  const std::string whole = kWork + "/shard_whole", s0 = kWork + "/shard_0", s1 = kWork + "/shard_1",
                    merged = kWork + "/shard_merged";
  ASSERT_EQ(trials(args + " --jobs 2", whole), 0);
  ASSERT_EQ(trials(args + " --shard 0/2", s0), 0);
  ASSERT_EQ(trials(args + " --shard 1/2", s1), 0);
  checkSafety(s0, 2, {0, 2});
  checkSafety(s1, 1, {1});
  fs::remove_all(merged);
  const std::string merge = std::string(VMNAV_TRIALS_BIN) + " merge ";
  auto run = [](const std::string& cmd) {
    const int rc = std::system((cmd + " > /dev/null 2> " + quote(kWork + "/merge.stderr")).c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  ASSERT_EQ(run(merge + quote(s1) + " " + quote(s0) + " --out " + quote(merged)), 0);
  const Csv cw = readCsv(whole + "/trials.csv"), cm = readCsv(merged + "/trials.csv");
  ASSERT_EQ(cw.header, cm.header);
  ASSERT_EQ(cm.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(reproducible(cw, i), reproducible(cm, i)) << "row " << i;
  const nlohmann::json jw = readJson(whole + "/summary.json"), jm = readJson(merged + "/summary.json");
  EXPECT_EQ(withoutTimings(jw), withoutTimings(jm)) << jw.dump(1) << "\n" << jm.dump(1);
  EXPECT_EQ(jm["frame_ms"]["count"], jw["frame_ms"]["count"]) << "every frame of every shard";
  for (const char* f : {"final_errors.png", "shard.json"}) EXPECT_TRUE(fs::exists(merged + "/" + f)) << f;
  // The hand-eye error: drawn within its bounds, and last.
  bool any = false;
  for (const Row& r : cw.rows) {
    EXPECT_LE(std::abs(num(r, "camera_height_error_m")), 0.01);
    EXPECT_LE(std::abs(num(r, "camera_tilt_error_deg")), 1.0);
    EXPECT_LE(std::abs(num(r, "camera_yaw_error_deg")), 1.0);
    any = any || num(r, "camera_height_error_m") != 0.0;
  }
  EXPECT_TRUE(any);
  std::cout << "[figures] merged " << jm["successes"] << "/" << jm["trials"] << ", shards' frames "
            << jm["frame_ms"]["count"] << std::endl;

  // Merges that must be refused, the output left as it was.
  const std::string other = kWork + "/shard_other";
  ASSERT_EQ(trials("--memory " + quote(memory) + " --trials 3 --seed 8 --max-route-keys 10 --shard 1/2", other), 0);
  for (const std::string& dirs : {quote(s0),                                      // shard 1/2 missing
                                  quote(s0) + " " + quote(s0),                    // shard 0/2 twice
                                  quote(s0) + " " + quote(other),                 // another seed
                                  quote(s0) + " " + quote(kWork + "/missing")}) { // no record
    EXPECT_EQ(run(merge + dirs + " --out " + quote(merged)), 2) << dirs;
    EXPECT_TRUE(fs::exists(merged + "/trials.csv")) << dirs;
    std::ifstream in(kWork + "/merge.stderr");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string err = ss.str();
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  // A shard with nothing to run, and a malformed shard.
  EXPECT_EQ(trials("--memory " + quote(memory) + " --trials 2 --shard 2/3", kWork + "/shard_empty"), 2);
  EXPECT_EQ(trials("--memory " + quote(memory) + " --trials 2 --shard 3/3", kWork + "/shard_bad"), 2);
  EXPECT_EQ(trials("--memory " + quote(memory) + " --trials 2 --shard x", kWork + "/shard_bad"), 2);
}

// A generated world per trial (docs/trials.md, "Generated worlds"): the trial
// generates a flat from its own seed, teaches it with the catadioptric camera,
// checks the memory against the ground truth and runs one mission in it. The
// memory must be strongly connected, with no wrong junction and at most 10 key
// images per metre; the mission must end safely (checkSafety). Its outcome is
// printed, not asserted: the acceptance over many worlds is a campaign (README,
// "Realistic interiors"). The same command twice gives the same world and row.
TEST(Trials, GeneratedWorldTaughtAndNavigated) {
  const std::string out = kWork + "/generated_flat";
  const std::string args = "--worlds generated:flat --camera catadioptric --trials 1 --seed 2 --logs";
  ASSERT_EQ(trials(args, out), 0);
  checkSafety(out, 1);
  const Csv csv = readCsv(out + "/trials.csv");
  ASSERT_EQ(csv.rows.size(), 1u);
  const Row& r = csv.rows[0];
  EXPECT_EQ(r.at("world").rfind("generated:flat:", 0), 0u) << r.at("world");
  EXPECT_EQ(num(r, "world_strongly_connected"), 1.0);
  EXPECT_EQ(num(r, "world_wrong_junctions"), 0.0);
  EXPECT_GE(num(r, "world_junctions"), 3.0);  // a closed chain of 4 or 5 paths
  EXPECT_GT(num(r, "world_key_images_per_m"), 0.0);
  EXPECT_LE(num(r, "world_key_images_per_m"), 10.0);
  for (const char* f : {"world.yaml", "paths.yaml", "teach.txt", "log.csv"})
    EXPECT_TRUE(fs::exists(out + "/trials/trial_0000/" + f)) << f;
  std::cout << "[figures] " << r.at("world") << ": " << r.at("world_key_images") << " key images ("
            << r.at("world_key_images_per_m") << " per m), verified share " << r.at("world_verified_share")
            << ", junctions " << r.at("world_junctions") << " (wrong " << r.at("world_wrong_junctions")
            << "); mission " << r.at("anchor") << " -> " << r.at("goal") << ": " << r.at("outcome") << " "
            << r.at("failure_reason") << ", final " << num(r, "final_position_error_m") * 100 << " cm "
            << r.at("final_heading_error_deg") << " deg" << std::endl;
  // A style that does not exist, and a spec that is not generated:STYLE.
  EXPECT_EQ(trials("--worlds generated:castle --trials 1", kWork + "/generated_bad"), 2);
  EXPECT_EQ(trials("--worlds office --trials 1", kWork + "/generated_bad"), 2);
}

// A crash is reported, not hidden: a fatal signal prints the app's name, the
// signal and a call stack with function names on stderr, and the exit status
// still tells the signal (128 + 11 from the shell).
TEST(Trials, FatalSignalPrintsTheCallStack) {
  const std::string out = kWork + "/fatal_signal";
  fs::remove_all(out);
  const std::string memory = kClDir + "/memory_perspective";
  const std::string cmd = "sh -c " + quote(std::string(VMNAV_TRIALS_BIN) + " --memory \"" + memory +
                                           "\" --trials 1 --out \"" + out + "\" 2> \"" + out +
                                           ".stderr\" > /dev/null & p=$!; sleep 3; kill -SEGV $p; wait $p");
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 128 + 11);
  std::ifstream in(out + ".stderr");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string err = ss.str();
  std::cout << err.substr(0, 2000);
  EXPECT_NE(err.find("vmnav-trials: fatal signal 11 (Segmentation fault); call stack:"), std::string::npos);
  EXPECT_NE(err.find("onFatalSignal"), std::string::npos) << "no function names in the call stack";
  fs::remove_all(out + ".partial");  // what the killed run left (its output is never half-written)
}

// The acceptance of the reliability issue: >= 98 % of the missions within 3 cm
// and 1.5 deg. The first VMNAV_ACCEPTANCE_TRIALS trials of seed 1 (default 8,
// about 3 min with 2 jobs: every one must succeed); the full run of the issue is
// VMNAV_ACCEPTANCE_TRIALS=50 (about 25 min), trial i being the same in both.
// Measured with the ideal sensor (the set of the README), as are the
// regressions below: they replay missions of that set.
TEST(Trials, PerspectiveSuccessRate) {
  const std::string memory = kClDir + "/memory_perspective";
  ASSERT_TRUE(fs::exists(memory));
  const char* env = std::getenv("VMNAV_ACCEPTANCE_TRIALS");
  const int n = env ? std::atoi(env) : 8;
  ASSERT_GE(n, 1) << "VMNAV_ACCEPTANCE_TRIALS=" << env;
  const std::string out = kWork + "/acceptance_perspective";
  ASSERT_EQ(trials("--memory " + quote(memory) + " --trials " + std::to_string(n) +
                       " --jobs 2 --seed 1 --sensor ideal",
                   out),
            0);
  checkSafety(out, n);
  const nlohmann::json s = readJson(out + "/summary.json");
  EXPECT_GE(s.value("success_rate", 0.0), 0.98) << n << " trials";
}

// Catadioptric trials of seed 1 that failed before, each on a wrong estimate
// that the gates let through, must now succeed:
//  8 (P0:1 -> P1:7) passed three key images of a turn in one frame and stopped
//    blocked 79 cm off (the progress check could not refuse close key images);
// 16 (P0:3 -> P1:7) stopped goal_missed 12 cm off on an estimate locked 10 cm
//    off, deciding before the in-place turn, when the floor check cannot run;
// 22 (P0:2 -> P2:4) took a consistent wrong plane 0.9 m from the prediction,
//    dead-reckoned across a junction and stopped goal_missed 1.6 m off;
// 48 (P0:20 -> P1:11) was localized at P1:12, the same place taught in the
//    opposite direction (30 inliers against P0:20's 73, the global score of a
//    brighter view preferring it), and timed out on the route round the memory.
TEST(Trials, CatadioptricRegressions) {
  const std::string memory = kClDir + "/memory_catadioptric";
  ASSERT_TRUE(fs::exists(memory));
  const std::string out = kWork + "/regressions_catadioptric";
  ASSERT_EQ(
      trials("--memory " + quote(memory) + " --trials 50 --only 8,16,22,48 --jobs 2 --seed 1 --sensor ideal", out),
      0);
  checkSafety(out, 4, {8, 16, 22, 48});
  const nlohmann::json s = readJson(out + "/summary.json");
  EXPECT_EQ(s.value("successes", -1), 4);
}

// Perspective trials of seed 1 that failed before must now succeed:
// 24 (P0:22 -> P1:13): while an occluder crossed the view, its features matched
//    the key image and gave estimates agreeing with each other 2.5 m behind and
//    2.0 m beside the reference; they overrode the gates, the robot turned away
//    and was lost (now: farther than max_override_offset, they never override);
// 27 (P0:24 -> P1:9): the estimates on the goal key image scatter from frame to
//    frame and the right family was evicted among the 4 kept before it reached
//    the 5 members that override the gates; it stopped 27 cm short.
TEST(Trials, PerspectiveRegressions) {
  const std::string memory = kClDir + "/memory_perspective";
  ASSERT_TRUE(fs::exists(memory));
  const std::string out = kWork + "/regressions_perspective";
  ASSERT_EQ(trials("--memory " + quote(memory) + " --trials 50 --only 24,27 --jobs 2 --seed 1 --sensor ideal", out),
            0);
  checkSafety(out, 2, {24, 27});
  const nlohmann::json s = readJson(out + "/summary.json");
  EXPECT_EQ(s.value("successes", -1), 2);
}

}  // namespace
