#include "vmnav/eval/trial_shards.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

constexpr const char* kFormat = "vmnav-trials-run 1";
constexpr const char* kRecordName = "shard.json";

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int i : v) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s;
}

/// `j[key]` converted to T, or InputError naming the record and the field.
template <class T>
T field(const nlohmann::json& j, const char* key, const std::string& file, const std::string& prefix = "") {
  const std::string name = prefix + key;
  if (!j.is_object() || !j.contains(key)) throw InputError(file, name, "missing");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file, name, "wrong type: " + j.at(key).dump());
  }
}

nlohmann::json infoJson(const TrialRunInfo& info) {
  return {{"shard", info.shard.toString()},
          {"trials", info.trials},
          {"only", info.only},
          {"seed", info.seed},
          {"world", info.world},
          {"camera", info.camera},
          {"method", info.method},
          {"sensor", info.sensor},
          {"changes", info.changes},
          {"pipelined", info.pipelined},
          {"position_tolerance_m", info.position_tolerance},
          {"heading_tolerance_rad", info.heading_tolerance},
          {"jobs", info.jobs},
          {"wall_time_s", info.wall_time_s}};
}

TrialRunInfo infoFromJson(const nlohmann::json& j, const std::string& file) {
  TrialRunInfo info;
  info.shard = parseTrialShard(field<std::string>(j, "shard", file), file + ": shard");
  info.trials = field<int>(j, "trials", file);
  info.only = field<std::vector<int>>(j, "only", file);
  info.seed = field<std::uint64_t>(j, "seed", file);
  info.world = field<std::string>(j, "world", file);
  info.camera = field<std::string>(j, "camera", file);
  info.method = field<std::string>(j, "method", file);
  info.sensor = field<std::string>(j, "sensor", file);
  info.changes = field<std::string>(j, "changes", file);
  info.pipelined = field<bool>(j, "pipelined", file);
  info.position_tolerance = field<double>(j, "position_tolerance_m", file);
  info.heading_tolerance = field<double>(j, "heading_tolerance_rad", file);
  info.jobs = field<int>(j, "jobs", file);
  info.wall_time_s = field<double>(j, "wall_time_s", file);
  if (info.trials < 1) throw InputError(file, "trials", formatValue(info.trials) + " (must be >= 1)");
  for (int i : info.only)
    if (i < 0 || i >= info.trials)
      throw InputError(file, "only", std::to_string(i) + " (must be in [0, " + std::to_string(info.trials) + "))");
  return info;
}

/// The fields summarizeTrials() and writeFinalErrorsPlot() read (keep in step
/// with them: the merge test compares a merged run with a single one).
nlohmann::json trialJson(const TrialResult& r) {
  nlohmann::json frames = nlohmann::json::array();
  for (float f : r.frame_ms) frames.push_back(f);
  return {{"index", r.draw.index},
          {"row", trialsCsvRow(r)},
          {"ran", r.ran},
          {"success", r.success},
          {"failure_reason", r.failure_reason},
          {"stop_reason", r.stop_reason},
          {"stopped_at_end", r.stopped_at_end},
          {"collided", r.collided},
          {"non_finite_commands", r.non_finite_commands},
          {"commands_over_limits", r.commands_over_limits},
          {"camera", r.summary.camera},
          {"vignetting", r.draw.effects.vignetting.enabled},
          {"vignetting_strength", r.draw.effects.vignetting.strength},
          {"has_ground_truth", r.summary.has_ground_truth},
          {"final_position_error_m", r.summary.final_position_error_m},
          {"final_heading_error_deg", r.summary.final_heading_error_deg},
          {"frame_ms", frames}};
}

TrialResult trialFromJson(const nlohmann::json& j, const std::string& file, std::string* row) {
  TrialResult r;
  const std::string p = "trials[" + (j.is_object() && j.contains("index") ? j["index"].dump() : "?") + "].";
  r.draw.index = field<int>(j, "index", file, p);
  *row = field<std::string>(j, "row", file, p);
  r.ran = field<bool>(j, "ran", file, p);
  r.success = field<bool>(j, "success", file, p);
  r.failure_reason = field<std::string>(j, "failure_reason", file, p);
  r.stop_reason = field<std::string>(j, "stop_reason", file, p);
  r.stopped_at_end = field<bool>(j, "stopped_at_end", file, p);
  r.collided = field<bool>(j, "collided", file, p);
  r.non_finite_commands = field<int>(j, "non_finite_commands", file, p);
  r.commands_over_limits = field<int>(j, "commands_over_limits", file, p);
  r.summary.camera = field<std::string>(j, "camera", file, p);
  r.draw.effects.vignetting.enabled = field<bool>(j, "vignetting", file, p);
  r.draw.effects.vignetting.strength = field<double>(j, "vignetting_strength", file, p);
  r.summary.has_ground_truth = field<bool>(j, "has_ground_truth", file, p);
  // JSON has no NaN: an error that could not be measured is written as null.
  auto error = [&](const char* key) {
    if (!j.contains(key)) throw InputError(file, p + key, "missing");
    const nlohmann::json& v = j.at(key);
    if (!v.is_null() && !v.is_number()) throw InputError(file, p + key, "wrong type: " + v.dump());
    return v.is_null() ? std::nan("") : v.get<double>();
  };
  r.summary.final_position_error_m = error("final_position_error_m");
  r.summary.final_heading_error_deg = error("final_heading_error_deg");
  for (double f : field<std::vector<double>>(j, "frame_ms", file, p)) r.frame_ms.push_back(static_cast<float>(f));
  r.frames = static_cast<int>(r.frame_ms.size());
  return r;
}

/// The first field in which two records of one run differ ("" when none).
std::string differingField(const TrialRunInfo& a, const TrialRunInfo& b) {
  if (a.shard.count != b.shard.count) return "shard";
  if (a.trials != b.trials) return "trials";
  if (a.only != b.only) return "only";
  if (a.seed != b.seed) return "seed";
  if (a.world != b.world) return "world";
  if (a.camera != b.camera) return "camera";
  if (a.method != b.method) return "method";
  if (a.sensor != b.sensor) return "sensor";
  if (a.changes != b.changes) return "changes";
  if (a.pipelined != b.pipelined) return "pipelined";
  if (a.position_tolerance != b.position_tolerance) return "position_tolerance_m";
  if (a.heading_tolerance != b.heading_tolerance) return "heading_tolerance_rad";
  return "";
}

}  // namespace

std::string TrialShard::toString() const { return std::to_string(index) + "/" + std::to_string(count); }

void TrialShard::validate() const {
  if (count < 1) throw InputError("shard", "count", std::to_string(count) + " (must be >= 1)");
  if (index < 0 || index >= count)
    throw InputError("shard", "index", std::to_string(index) + " (must be in [0, " + std::to_string(count) + "))");
}

TrialShard parseTrialShard(const std::string& text, const std::string& field_name) {
  const std::string expected = "expected K/N with integers 0 <= K < N, got '" + text + "'";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw InputError(field_name, "", expected);
  auto integer = [&](const std::string& s) {
    if (s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) throw InputError(field_name, "", expected);
    return std::stoi(s);
  };
  TrialShard shard{integer(text.substr(0, slash)), integer(text.substr(slash + 1))};
  if (shard.count < 1 || shard.index >= shard.count) throw InputError(field_name, "", expected);
  return shard;
}

std::vector<int> shardTrialIndices(const TrialsOptions& options, const TrialShard& shard) {
  shard.validate();
  const std::vector<int> selected = selectedTrials(options);
  std::vector<int> out;
  for (int i : selected)
    if (shard.contains(i)) out.push_back(i);
  if (out.empty())
    throw InputError("--shard", "", shard.toString() + " holds none of the " + std::to_string(selected.size()) +
                                        " trials selected (use at most as many shards as trials)");
  return out;
}

void writeTrialRunRecord(const std::string& path, const TrialRunInfo& info,
                         const std::vector<TrialResult>& results) {
  nlohmann::json j = {{"format", kFormat}, {"run", infoJson(info)}, {"csv_header", trialsCsvHeader()}};
  j["trials"] = nlohmann::json::array();
  for (const TrialResult& r : results) j["trials"].push_back(trialJson(r));
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write");
  out << j.dump(1) << '\n';
  out.close();
  if (!out) throw InputError(path, "", "write error");
}

MergedTrials mergeTrialRuns(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge", "", "no run directory given");
  MergedTrials m;
  std::map<int, std::string> shard_files;        // shard index -> its record
  std::map<int, std::pair<TrialResult, std::string>> trials;  // trial index -> result, row
  std::map<int, std::string> trial_files;        // trial index -> the record that holds it
  std::string first_file;
  for (const std::string& dir : dirs) {
    const std::string file = (fs::path(dir) / kRecordName).string();
    if (!fs::is_regular_file(file))
      throw InputError(file, "", "not found: is " + dir + " the output of vmnav-trials (--shard K/N)?");
    nlohmann::json j;
    {
      std::ifstream in(file);
      try {
        in >> j;
      } catch (const nlohmann::json::exception& e) {
        throw InputError(file, "", std::string("not valid JSON: ") + e.what());
      }
    }
    const std::string format = field<std::string>(j, "format", file);
    if (format != kFormat) throw InputError(file, "format", "'" + format + "' (expected '" + kFormat + "')");
    if (field<std::string>(j, "csv_header", file) != trialsCsvHeader())
      throw InputError(file, "csv_header", "differs from this build's trials.csv columns (another vmnav version?)");
    const TrialRunInfo info = infoFromJson(field<nlohmann::json>(j, "run", file), file);
    if (first_file.empty()) {
      first_file = file;
      m.info = info;
      m.info.jobs = 0;
      m.info.wall_time_s = 0.0;
    } else if (const std::string f = differingField(m.info, info); !f.empty()) {
      throw InputError(file, "run." + f, "differs from " + first_file + ": not a shard of the same run");
    }
    if (shard_files.count(info.shard.index))
      throw InputError(file, "run.shard", info.shard.toString() + " (also in " + shard_files[info.shard.index] + ")");
    shard_files[info.shard.index] = file;
    m.info.jobs += info.jobs;
    m.info.wall_time_s += info.wall_time_s;
    const auto list = field<nlohmann::json>(j, "trials", file);
    if (!list.is_array()) throw InputError(file, "trials", "not a list");
    for (const nlohmann::json& t : list) {
      std::string row;
      TrialResult r = trialFromJson(t, file, &row);
      const int i = r.draw.index;
      if (!info.shard.contains(i) || i < 0 || i >= info.trials)
        throw InputError(file, "trials[" + std::to_string(i) + "].index",
                         std::to_string(i) + " (not a trial of shard " + info.shard.toString() + ")");
      if (trials.count(i))
        throw InputError(file, "trials[" + std::to_string(i) + "]", "trial " + std::to_string(i) + " is also in " +
                                                                        trial_files[i]);
      trial_files[i] = file;
      trials[i] = {std::move(r), std::move(row)};
    }
  }
  std::vector<int> missing_shards;
  for (int k = 0; k < m.info.shard.count; ++k)
    if (!shard_files.count(k)) missing_shards.push_back(k);
  if (!missing_shards.empty())
    throw InputError("merge", "", "shard(s) " + join(missing_shards) + " of " + std::to_string(m.info.shard.count) +
                                      " missing (" + std::to_string(dirs.size()) +
                                      (dirs.size() == 1 ? " run directory" : " run directories") + " given)");
  std::set<int> expected(m.info.only.begin(), m.info.only.end());
  if (expected.empty())
    for (int i = 0; i < m.info.trials; ++i) expected.insert(i);
  std::vector<int> missing;
  for (int i : expected)
    if (!trials.count(i)) missing.push_back(i);
  for (const auto& [i, unused] : trials)
    if (!expected.count(i))
      throw InputError(trial_files[i], "trials[" + std::to_string(i) + "]", "not among the run's selected trials");
  if (!missing.empty())
    throw InputError("merge", "", "trial(s) " + join(missing) + " missing from the records (a shard that did not finish?)");

  m.info.shard = TrialShard{};
  for (auto& [i, tr] : trials) {
    m.results.push_back(std::move(tr.first));
    m.csv_rows.push_back(std::move(tr.second));
  }
  m.options.trials = m.info.trials;
  m.options.only = m.info.only;
  m.options.seed = m.info.seed;
  m.options.jobs = std::max(1, m.info.jobs);
  m.options.pipelined = m.info.pipelined;
  m.options.position_tolerance = m.info.position_tolerance;
  m.options.heading_tolerance = m.info.heading_tolerance;
  m.options.ranges.sensor = parseSensorModel(m.info.sensor, first_file + ": run.sensor");
  m.options.ranges.changes = parseChangeLevel(m.info.changes, first_file + ": run.changes");
  m.options.navigator.method = m.info.method;
  m.summary = summarizeTrials(m.results, m.options, m.info.wall_time_s);
  m.summary.camera = m.info.camera;
  m.summary.method = m.info.method;
  return m;
}

}  // namespace vmnav
