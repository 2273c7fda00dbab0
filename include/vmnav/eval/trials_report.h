#pragma once
/// @file
/// What a randomized trials run writes: `trials.csv` (one row per trial),
/// `summary.json` (success rate, error and frame-time percentiles, failure
/// reasons) and the gnuplot figure `final_errors.png` with its script and data.

#include <map>
#include <string>
#include <vector>

#include "vmnav/eval/trials.h"

namespace vmnav {

/// The 50th and 90th percentiles and the maximum of a set of values.
struct Percentiles {
  int count = 0;     ///< number of values
  double p50 = 0.0;  ///< median (unit of the values)
  double p90 = 0.0;  ///< 90th percentile (linear interpolation between ranks)
  double max = 0.0;  ///< largest value
};

/// Percentiles of `values` (all zero when empty).
Percentiles percentiles(std::vector<double> values);

/// Figures of a whole trials run (`summary.json`).
struct TrialsSummary {
  int trials = 0;           ///< trials in the run
  int ran = 0;              ///< trials that ran to their end
  int successes = 0;        ///< goal reached and within the tolerances
  double success_rate = 0.0;  ///< successes / trials
  int safe_stops = 0;       ///< trials whose last command was a stop (V = 0, omega = 0)
  int non_finite_commands = 0;   ///< over all trials
  int commands_over_limits = 0;  ///< over all trials
  int collisions = 0;       ///< trials in which the robot touched a wall or box
  double position_tolerance_m = 0.0;   ///< success bound on the final position error (m)
  double heading_tolerance_deg = 0.0;  ///< success bound on the final heading error (deg)
  Percentiles final_position_error_m;   ///< over the trials that ran (m)
  Percentiles final_heading_error_deg;  ///< over the trials that ran (deg)
  /// Same, only over the trials in which the navigator reported the goal reached.
  Percentiles reached_position_error_m;
  Percentiles reached_heading_error_deg;  ///< (deg)
  Percentiles frame_ms;     ///< navigator step time over every frame of every trial (ms)
  std::map<std::string, int> failure_reasons;  ///< failure reason -> number of trials
  std::uint64_t seed = 0;   ///< base seed
  int jobs = 0;             ///< threads used
  bool pipelined = false;   ///< missions simulated with one frame of command latency
  std::string sensor;       ///< the camera's sensor model: "ideal" or "realistic"
  /// The lens's vignetting strength in the trials, the teach's (dimensionless;
  /// 0: no vignetting).
  double vignetting_strength = 0.0;
  std::string camera;       ///< the camera's name
  std::string method;       ///< the navigation method (e.g. "vmnav", "paper", "vmnav-gates")
  double wall_time_s = 0.0; ///< whole run (s)
  /// As JSON text.
  std::string toJson() const;
};

/// Summarizes the results; `options` gives the tolerances, seed and jobs.
TrialsSummary summarizeTrials(const std::vector<TrialResult>& results, const TrialsOptions& options,
                              double wall_time_s);

/// The header line of trials.csv (no newline): column names with units.
std::string trialsCsvHeader();
/// One row of trials.csv (no newline), same columns as the header.
std::string trialsCsvRow(const TrialResult& result);
/// Writes `path`: the header and one row per result. Throws InputError when it cannot.
void writeTrialsCsv(const std::string& path, const std::vector<TrialResult>& results);
/// Writes `path`: the header and `rows` (trialsCsvRow() lines, e.g. of a merged
/// run). Throws InputError when it cannot.
void writeTrialsCsvRows(const std::string& path, const std::vector<std::string>& rows);

/// Writes `dir/final_errors.dat` and `dir/final_errors.gp` and renders
/// `dir/final_errors.png`: final heading vs position error of every trial (log
/// scales, by outcome, the success box drawn) and the distribution of each error.
/// Returns false with `error` set when gnuplot fails; never throws.
bool writeFinalErrorsPlot(const std::string& dir, const std::vector<TrialResult>& results,
                          const TrialsOptions& options, const std::string& title, std::string* error = nullptr);

}  // namespace vmnav
