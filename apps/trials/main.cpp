// vmnav-trials: randomized simulated missions (start offset, goal, calibration
// error, lighting, sensor model and noise, occluder, dropped frames, odometry
// errors), run in parallel; writes trials.csv, summary.json and final_errors.png
// (docs/design.md §8).
// Exit codes: 0 every trial ran (whatever its outcome), 1 a trial could not run
// (internal error), 2 bad input.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/app_util.h"
#include "common/method_options.h"
#include "common/world_option.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/virtual_memory.h"
#include "vmnav/core/output_dir.h"
#include "vmnav/eval/generated_world_trials.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/trial_shards.h"
#include "vmnav/eval/trials.h"
#include "vmnav/eval/trials_report.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

struct Args {
  std::string memory = "out/memory";
  app::WorldArgs world;
  std::string camera;       // empty: the memory's
  std::string groundtruth;  // empty: <memory>_groundtruth
  std::string out = "out/trials";
  std::string only;
  std::string sensor = "realistic";
  std::string shard;        // "K/N", empty: the whole run
  std::string worlds;       // "generated:STYLE", empty: the one world of --world and --memory
  std::string teach_sensor = "ideal";  // with --worlds: the teach's sensor
  std::string changes = "none";        // the world's change drawn per trial
  bool hand_eye_error = false;
  int trials = 50;
  int jobs = 1;
  bool pipelined = false;
  int max_route_keys = 0;
  std::uint64_t seed = 1;
  bool logs = false;
  app::MethodArgs method;
  // vmnav-trials merge DIR... --out DIR
  std::vector<std::string> merge_dirs;
  std::string merge_out = "out/trials";
};

std::vector<int> parseIndices(const std::string& text) {
  std::vector<int> out;
  for (double v : app::parseNumbers(text, "--only", static_cast<std::size_t>(std::count(text.begin(), text.end(), ',') + 1))) {
    if (v != std::floor(v) || v < 0 || v > 1e9)
      throw InputError("--only", "", "expected comma-separated trial indices, got '" + text + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::string progressLine(const TrialResult& r, int finished, int total) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "trial " << r.draw.index << " [" << finished << "/" << total << "] ";
  if (!r.world.name.empty())
    os << r.world.name << " (" << r.world.key_images << " key images, " << std::setprecision(2)
       << r.world.verified_share * 100 << std::setprecision(1) << " % verified, " << r.world.junctions
       << " junctions, " << r.world.wrong_junctions << " wrong"
       << (r.world.taught ? (r.world.strongly_connected ? ", strongly connected" : ", NOT strongly connected") : "")
       << ") ";
  os << r.draw.anchor_label << " -> " << r.draw.goal_label << ": ";
  if (!r.ran) {
    os << "ERROR " << r.error;
    return os.str();
  }
  os << (r.success ? "success" : "FAILED (" + r.failure_reason + ")") << ", final " << std::setprecision(2)
     << r.summary.final_position_error_m * 100 << " cm " << r.summary.final_heading_error_deg << " deg, "
     << std::setprecision(1) << r.summary.distance_m << " m in " << r.summary.mission_time_s << " s, "
     << r.relocalizations << " reloc, wall " << r.wall_time_s << " s";
  return os.str();
}

void printSummary(const TrialsSummary& s, const std::string& out) {
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "trials: " << s.successes << "/" << s.trials << " succeeded (" << s.success_rate * 100
            << " %; bounds " << std::setprecision(2) << s.position_tolerance_m * 100 << " cm, "
            << s.heading_tolerance_deg << " deg), " << s.ran << " ran, " << s.safe_stops << " ended on a stop; "
            << s.sensor << " sensor";
  if (s.sensor == "realistic") {
    if (s.vignetting_strength > 0) std::cout << ", the teach's vignetting " << s.vignetting_strength;
    else std::cout << ", no vignetting";
  }
  std::cout << "\n";
  auto pct = [](const Percentiles& p, double scale, const char* unit) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "p50 " << p.p50 * scale << " / p90 " << p.p90 * scale << " / max "
       << p.max * scale << " " << unit;
    return os.str();
  };
  std::cout << "  final position error: " << pct(s.final_position_error_m, 100, "cm") << "\n"
            << "  final heading error:  " << pct(s.final_heading_error_deg, 1, "deg") << "\n"
            << "  frame time:           " << pct(s.frame_ms, 1, "ms") << "\n";
  if (!s.failure_reasons.empty()) {
    std::cout << "  failures:";
    for (const auto& [reason, n] : s.failure_reasons) std::cout << " " << reason << " " << n;
    std::cout << "\n";
  }
  std::cout << std::setprecision(1) << "  commands: " << s.non_finite_commands << " non-finite, "
            << s.commands_over_limits << " over the limits; " << s.collisions << " collisions\n"
            << "  wall time " << s.wall_time_s << " s with " << s.jobs << " jobs\n"
            << "  outputs: " << out << "/{trials.csv,summary.json,final_errors.png}\n";
}

/// Writes trials.csv, summary.json, the run record and the plot into `out`, commits it, prints the summary.
void writeOutputs(OutputDir& out, const std::vector<std::string>& rows, const std::vector<TrialResult>& results,
                  const TrialsSummary& summary, const TrialsOptions& opt, const TrialRunInfo& info,
                  const std::string& final_dir) {
  writeTrialsCsvRows(out.file("trials.csv"), rows);
  {
    std::ofstream js(out.file("summary.json"));
    js << summary.toJson() << "\n";
    if (!js) throw InputError(out.file("summary.json"), "", "write error");
  }
  writeTrialRunRecord(out.file("shard.json"), info, results);
  std::string plot_error;
  std::ostringstream title;
  title << std::fixed << std::setprecision(0) << "vmnav-trials: " << summary.successes << "/" << summary.trials
        << " within " << opt.position_tolerance * 100 << " cm and " << std::setprecision(1)
        << opt.heading_tolerance * 180 / M_PI << " deg (" << summary.camera << ", seed " << opt.seed << ", "
        << toString(opt.ranges.sensor) << " sensor"
        << (info.shard.count > 1 ? ", shard " + info.shard.toString() : std::string()) << ")";
  const bool plotted = writeFinalErrorsPlot(out.path(), results, opt, title.str(), &plot_error);
  out.commit();
  printSummary(summary, final_dir);
  if (!plotted) std::cerr << "vmnav-trials: warning: " << plot_error << "\n";
}

/// vmnav-trials merge: the run records of the shards -> the outputs of one run.
int runMerge(const Args& a) {
  const MergedTrials m = mergeTrialRuns(a.merge_dirs);
  OutputDir out(a.merge_out);
  writeOutputs(out, m.csv_rows, m.results, m.summary, m.options, m.info, a.merge_out);
  std::cerr << "vmnav-trials: merged " << a.merge_dirs.size() << " shard(s), " << m.results.size() << " trials\n";
  return m.summary.ran == m.summary.trials ? 0 : 1;
}

int run(int argc, char** argv) {
  Args a;
  CLI::App cli{"vmnav-trials: randomized navigation missions in the simulator (start offsets, goals, camera\n"
               "calibration error, lighting, noise, occluders, dropped frames, wheel slip), run in parallel.",
               "vmnav-trials"};
  cli.add_option("--memory", a.memory, "visual memory directory (written by vmnav-teach)")->capture_default_str();
  cli.add_option("--trials", a.trials, "number of trials")->capture_default_str();
  cli.add_option("--jobs", a.jobs, "trials run in parallel (threads)")->capture_default_str();
  cli.add_option("--out", a.out, "output directory: trials.csv, summary.json, final_errors.png")
      ->capture_default_str();
  cli.add_option("--seed", a.seed, "base seed; trial i draws from (seed, i) alone")->capture_default_str();
  cli.add_option("--camera", a.camera,
                 "the true camera (preset perspective, catadioptric, or a file); the navigator gets it with the "
                 "drawn calibration error; default: the memory's. Another camera than the memory's (model, size, "
                 "field of view, place on the robot) is joined to it through virtual views (docs/design.md §2.11)");
  a.world.add(cli);
  a.world.addChange(cli);
  cli.add_option("--groundtruth", a.groundtruth,
                 "teach ground truth directory, used to place the robot and judge the outcome only; "
                 "default: <memory>_groundtruth");
  cli.add_option("--only", a.only, "run only these trial indices (comma-separated), e.g. to replay one");
  cli.add_option("--max-route-keys", a.max_route_keys,
                 "draw only goals whose route has at most this many key images (0: any)")
      ->capture_default_str();
  cli.add_flag("--pipelined", a.pipelined,
               "simulate the next frame while the navigator works: each command acts one camera period "
               "later (a robot's processing latency); default: every command acts at once");
  cli.add_option("--sensor", a.sensor,
                 "camera sensor model (docs/design.md §7.1): realistic (the teach's lens, i.e. the vignetting "
                 "recorded in <groundtruth>/sensor.yaml, none when the memory was taught with the ideal sensor; "
                 "shot and read noise and auto-exposure drawn per trial) or ideal (a constant Gaussian noise "
                 "only, as before the model)")
      ->capture_default_str();
  a.method.add(cli);
  cli.add_flag("--logs", a.logs, "also write each trial's log.csv and summary.json to <out>/trials/trial_NNNN");
  cli.add_option("--shard", a.shard,
                 "run only shard K of N: the trials i with i mod N == K (of all, or of --only); merge the N "
                 "outputs with 'vmnav-trials merge' (docs/trials.md, \"Shards and clusters\")");
  cli.add_option("--worlds", a.worlds,
                 "generated:STYLE (office, corridor, lab, flat): every trial generates its own world of that style "
                 "(vmnav-worldgen), teaches it with --camera (default perspective) and navigates it; --memory, "
                 "--world and --groundtruth are then not used (docs/trials.md, \"Generated worlds\")");
  cli.add_option("--teach-sensor", a.teach_sensor,
                 "with --worlds: the sensor of each trial's teach, ideal or realistic (the trials' realistic "
                 "sensor repeats the teach's lens)")
      ->capture_default_str();
  cli.add_option("--changes", a.changes,
                 "how much the world changed since the teach, drawn per trial: none, mild, moderate, strong "
                 "(posters down and swapped, boxes moved, lights off and dimmed, ambient lowered; README, \"A "
                 "changed building\")")
      ->capture_default_str();
  cli.add_flag("--hand-eye-error", a.hand_eye_error,
               "also draw the navigator's hand-eye error per trial: camera height +-1 cm, tilt and yaw +-1 deg "
               "(default: its rMc exact)");
  CLI::App* merge = cli.add_subcommand(
      "merge", "merge the outputs of the shards of one run (--shard K/N) into the outputs of a single run");
  merge->add_option("dirs", a.merge_dirs, "the shards' output directories (each holds shard.json)")
      ->required()
      ->expected(-1);
  merge->add_option("--out", a.merge_out, "output directory: trials.csv, summary.json, final_errors.png")
      ->capture_default_str();
  cli.require_subcommand(0, 1);
  if (int rc = app::parseOptions(cli, argc, argv); rc >= 0) return rc;
  if (merge->parsed()) return runMerge(a);

  // Load and check every input before anything is written.
  TrialsOptions opt;
  opt.trials = a.trials;
  opt.jobs = a.jobs;
  opt.pipelined = a.pipelined;
  opt.seed = a.seed;
  opt.ranges.max_route_keys = a.max_route_keys;
  opt.ranges.sensor = parseSensorModel(a.sensor, "--sensor");
  opt.ranges.setHandEyeError(a.hand_eye_error);
  opt.ranges.changes = parseChangeLevel(a.changes, "--changes");
  opt.navigator = a.method.options();
  if (!a.only.empty()) opt.only = parseIndices(a.only);
  opt.validate();
  TrialRunInfo info;
  info.trials = opt.trials;
  info.only = opt.only;
  if (!a.shard.empty()) {
    info.shard = parseTrialShard(a.shard, "--shard");
    opt.only = shardTrialIndices(opt, info.shard);
  }
  auto progress = [](const TrialResult& r, int finished, int total) {
    std::cerr << progressLine(r, finished, total) << std::endl;
  };
  std::vector<TrialResult> results;
  CameraRig rig;
  std::optional<OutputDir> out;
  const auto t0 = std::chrono::steady_clock::now();
  if (!a.worlds.empty()) {
    const std::string prefix = "generated:";
    if (a.worlds.rfind(prefix, 0) != 0)
      throw InputError("--worlds", "", "expected generated:STYLE (office, corridor, lab, flat), got '" + a.worlds + "'");
    GeneratedWorldTrialsOptions wopt;
    wopt.style = parseWorldStyle(a.worlds.substr(prefix.size()), "--worlds");
    wopt.rig = rig = loadCameraRig(a.camera.empty() ? "perspective" : a.camera);
    wopt.teach_sensor = parseSensorModel(a.teach_sensor, "--teach-sensor");
    wopt.validate();
    info.world = "generated:" + worldStyleName(wopt.style);
    out.emplace(a.out);
    if (a.logs) opt.trial_dir_root = wopt.world_dir_root = out->file("trials");
    results = runGeneratedWorldTrials(wopt, opt, progress);
  } else {
    VisualMemory memory = loadMemory(a.memory);
    rig = a.camera.empty() ? memory.rig : loadCameraRig(a.camera);
    // Another camera than the memory's is seen through virtual views, per
    // trial (docs/design.md §2.11); a calibration of it must have its size.
    const bool mixed = needsVirtualViews(memory, rig);
    if (!mixed &&
        (rig.camera.width() != memory.rig.camera.width() || rig.camera.height() != memory.rig.camera.height()))
      throw InputError(a.camera, "", "camera image size differs from the memory's key images");
    if (mixed)
      std::cout << "mixed cameras: memory '" << memory.rig.name << "', robot '" << rig.name
                << "': joined in each trial through the robot's camera as the trial calibrates it\n";
    const World world = a.world.load();
    const std::string gt = a.groundtruth.empty() ? groundTruthDirFor(a.memory) : a.groundtruth;
    if (!fs::exists(gt))
      throw InputError(gt, "", "ground truth directory not found (the trials need it to place the robot and judge "
                               "the outcome)");
    const TeachGroundTruth truth = loadTeachGroundTruth(gt);
    if (opt.ranges.sensor == SensorModel::kRealistic && !(truth.sensor && truth.sensor->vignetting.enabled))
      std::cerr << "vmnav-trials: note: "
                << (truth.sensor ? "the memory was taught with the ideal sensor"
                                 : "no sensor record in " + gt + " (taught before the record existed)")
                << ": no vignetting, the lens being the teach's (docs/design.md §7.1)\n";
    TrialInputs in;
    in.world = &world;
    in.memory = &memory;
    in.truth = &truth;
    in.rig = rig;
    info.world = world.name.empty() ? world.source : world.name;
    // runTrials() draws every trial before running any: bad inputs throw before a
    // result is written, and OutputDir leaves an existing <out> untouched.
    out.emplace(a.out);
    if (a.logs) opt.trial_dir_root = out->file("trials");
    results = runTrials(in, opt, progress);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  TrialsSummary summary = summarizeTrials(results, opt, wall);
  summary.camera = rig.name;
  summary.method = opt.navigator.method;
  info.seed = opt.seed;
  info.camera = summary.camera;
  info.method = summary.method;
  info.sensor = toString(opt.ranges.sensor);
  info.changes = toString(opt.ranges.changes);
  info.pipelined = opt.pipelined;
  info.position_tolerance = opt.position_tolerance;
  info.heading_tolerance = opt.heading_tolerance;
  info.jobs = opt.jobs;
  info.wall_time_s = wall;
  std::vector<std::string> rows;
  for (const TrialResult& r : results) rows.push_back(trialsCsvRow(r));
  writeOutputs(*out, rows, results, summary, opt, info, a.out);
  return summary.ran == summary.trials ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return app::guardedMain("vmnav-trials", [&] { return run(argc, argv); }); }
