#pragma once
/// @file
/// Trials run in shards and merged (docs/design.md §8, "Shards"): shard K of N runs the
/// trials i ≡ K (mod N) of a run; each writes, beside its outputs, a run record
/// (`shard.json`) that holds every figure of its trials at full precision; the
/// merge of the N records gives the `trials.csv`, `summary.json` and plot of a
/// single run of the same trials (field by field, the timings aside).

#include <string>
#include <vector>

#include "vmnav/eval/trials.h"
#include "vmnav/eval/trials_report.h"

namespace vmnav {

/// Shard `index` of `count`: the trials i of a run with i mod count == index.
struct TrialShard {
  int index = 0;  ///< K, in [0, count)
  int count = 1;  ///< N >= 1 (1: the whole run)
  /// True when trial `trial` belongs to this shard.
  bool contains(int trial) const { return count > 0 && trial % count == index; }
  /// "K/N".
  std::string toString() const;
  /// Throws InputError naming the field and value when count < 1 or index is not in [0, count).
  void validate() const;
};

/// Parses "K/N" (e.g. "0/4"); `field` names the option in the error (e.g. "--shard").
/// Throws InputError on anything else.
TrialShard parseTrialShard(const std::string& text, const std::string& field);

/// The trial indices of `options` (all of [0, trials), or `options.only`) that
/// belong to `shard`, ascending. Throws InputError when there is none (a shard
/// with nothing to run would otherwise run every trial).
std::vector<int> shardTrialIndices(const TrialsOptions& options, const TrialShard& shard);

/// What a run was, as its record states it: the figures that must agree for
/// records to be merged, and the run's resources.
struct TrialRunInfo {
  TrialShard shard;            ///< which shard of its run (0/1: a whole run)
  int trials = 0;              ///< TrialsOptions::trials of the run (all shards)
  std::vector<int> only;       ///< TrialsOptions::only of the run (empty: all), before sharding
  std::uint64_t seed = 0;      ///< base seed
  std::string world;           ///< the world's name, or "generated:STYLE" (a world per trial)
  std::string camera;          ///< the true camera's name
  std::string method;          ///< the navigation method
  std::string sensor;          ///< "ideal" or "realistic"
  std::string changes = "none";  ///< the change level drawn per trial (trial_world_change.h)
  bool pipelined = false;      ///< missions with one frame of command latency
  double position_tolerance = 0.0;  ///< success bound (m)
  double heading_tolerance = 0.0;   ///< success bound (rad)
  int jobs = 0;                ///< threads used (resources: not compared)
  double wall_time_s = 0.0;    ///< wall time of the run (s; resources: not compared)
};

/// Writes the run record `path` (JSON; vmnav-trials writes it inside its output
/// directory, which is moved into place only when complete): `info` and, per trial, its `trials.csv` row and every figure summarizeTrials()
/// and writeFinalErrorsPlot() use. Throws InputError when it cannot write.
void writeTrialRunRecord(const std::string& path, const TrialRunInfo& info,
                         const std::vector<TrialResult>& results);

/// A merged run: what `vmnav-trials merge` writes.
struct MergedTrials {
  TrialRunInfo info;         ///< the run (shard 0/1; jobs and wall time summed over the shards)
  TrialsOptions options;     ///< the options summarizeTrials() and the plot need (tolerances, seed, sensor, jobs)
  /// The trials, ascending by index, with the fields summarizeTrials() and the
  /// plot use (the rest at their defaults: the rows below hold them).
  std::vector<TrialResult> results;
  std::vector<std::string> csv_rows;  ///< each trial's trials.csv row, as its shard wrote it, in the same order
  TrialsSummary summary;     ///< summarizeTrials() of `results`, with camera and method
};

/// Reads the run record `<dir>/shard.json` of every directory and merges them.
/// The records must be of one run (same trials, selection, seed, camera, method,
/// sensor, latency and tolerances), of distinct shards of the same N covering
/// all N, and together hold every trial of the run's selection exactly once.
/// Throws InputError naming the file, field and value otherwise.
MergedTrials mergeTrialRuns(const std::vector<std::string>& dirs);

}  // namespace vmnav
