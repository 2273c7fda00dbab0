#include "vmnav/eval/trials_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vmnav/core/error.h"
#include "vmnav/eval/plots.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

nlohmann::json toJson(const Percentiles& p) {
  return {{"count", p.count}, {"p50", p.p50}, {"p90", p.p90}, {"max", p.max}};
}

/// A CSV cell without separators or line breaks.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ' ';
  return s;
}

std::string gpEscape(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out;
}

const char* kColumns[] = {
    "index", "seed", "anchor_key", "anchor", "start_x_m", "start_y_m", "start_yaw_deg", "lateral_offset_m",
    "heading_offset_deg", "goal_key", "goal", "route_keys", "route_paths", "route_length_m", "focal_scale",
    "du_px", "dv_px", "xi_scale", "gain", "surface_gain_sigma", "noise_sigma", "drop_probability", "occluder",
    "occluder_t_start_s", "occluder_t_end_s", "occluder_x_m", "occluder_y_m", "odometry_radius_error_left",
    "odometry_radius_error_right", "odometry_track_error", "wheel_slip_m_s_per_n", "sensor",
    "vignetting_strength", "read_sigma", "conversion_gain_e_per_level", "auto_exposure_target",
    "camera_height_error_m", "camera_tilt_error_deg", "camera_yaw_error_deg", "changes", "posters_removed",
    "posters_swapped", "boxes_moved", "lights_off", "lights_dimmed", "ambient_changed_to",
    "mission_timeout_s", "outcome", "failure_reason", "stop_reason", "navigator_reached", "collided",
    "final_position_error_m", "final_heading_error_deg", "final_longitudinal_error_m", "final_lateral_error_m",
    "max_lateral_error_m", "rms_lateral_error_m", "max_held_lateral_offset_m", "distance_m", "mission_time_s",
    "relocalizations", "frames", "dropped_frames", "exposure_gain_min", "exposure_gain_max", "final_v_mps",
    "final_omega_radps", "stopped_at_end", "max_abs_v_mps", "max_abs_omega_radps", "non_finite_commands",
    "commands_over_limits", "error", "world", "world_key_images", "world_key_images_per_m",
    "world_verified_share", "world_junctions", "world_wrong_junctions", "world_strongly_connected",
    // Timings last: they vary from run to run, everything before them does not.
    "mean_frame_ms", "max_frame_ms", "wall_time_s"};

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  p.count = static_cast<int>(values.size());
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  auto at = [&](double q) {
    const double pos = q * (values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(values.size() - 1, lo + 1);
    return values[lo] + (pos - lo) * (values[hi] - values[lo]);
  };
  p.p50 = at(0.5);
  p.p90 = at(0.9);
  p.max = values.back();
  return p;
}

TrialsSummary summarizeTrials(const std::vector<TrialResult>& results, const TrialsOptions& options,
                              double wall_time_s) {
  TrialsSummary s;
  s.trials = static_cast<int>(results.size());
  s.position_tolerance_m = options.position_tolerance;
  s.heading_tolerance_deg = options.heading_tolerance * kRadToDeg;
  s.seed = options.seed;
  s.jobs = options.jobs;
  s.pipelined = options.pipelined;
  s.sensor = toString(options.ranges.sensor);
  s.wall_time_s = wall_time_s;
  std::vector<double> pos, head, rpos, rhead, frame;
  for (const TrialResult& r : results) {
    if (r.ran) ++s.ran;
    if (r.success) ++s.successes;
    else ++s.failure_reasons[r.failure_reason];
    if (r.ran && r.stopped_at_end) ++s.safe_stops;
    if (r.collided) ++s.collisions;
    s.non_finite_commands += r.non_finite_commands;
    s.commands_over_limits += r.commands_over_limits;
    if (s.camera.empty()) s.camera = r.summary.camera;
    if (r.draw.effects.vignetting.enabled) s.vignetting_strength = r.draw.effects.vignetting.strength;
    for (float f : r.frame_ms) frame.push_back(f);
    if (!r.ran || !r.summary.has_ground_truth) continue;
    pos.push_back(r.summary.final_position_error_m);
    head.push_back(r.summary.final_heading_error_deg);
    if (r.stop_reason == toString(StopReason::kGoalReached)) {
      rpos.push_back(r.summary.final_position_error_m);
      rhead.push_back(r.summary.final_heading_error_deg);
    }
  }
  s.success_rate = s.trials > 0 ? static_cast<double>(s.successes) / s.trials : 0.0;
  s.final_position_error_m = percentiles(pos);
  s.final_heading_error_deg = percentiles(head);
  s.reached_position_error_m = percentiles(rpos);
  s.reached_heading_error_deg = percentiles(rhead);
  s.frame_ms = percentiles(frame);
  return s;
}

std::string TrialsSummary::toJson() const {
  nlohmann::json j;
  j["trials"] = trials;
  j["ran"] = ran;
  j["successes"] = successes;
  j["success_rate"] = success_rate;
  j["success_bounds"] = {{"final_position_error_m", position_tolerance_m},
                         {"final_heading_error_deg", heading_tolerance_deg}};
  j["safe_stops"] = safe_stops;
  j["collisions"] = collisions;
  j["non_finite_commands"] = non_finite_commands;
  j["commands_over_limits"] = commands_over_limits;
  j["final_position_error_m"] = vmnav::toJson(final_position_error_m);
  j["final_heading_error_deg"] = vmnav::toJson(final_heading_error_deg);
  j["goal_reached_final_position_error_m"] = vmnav::toJson(reached_position_error_m);
  j["goal_reached_final_heading_error_deg"] = vmnav::toJson(reached_heading_error_deg);
  j["frame_ms"] = vmnav::toJson(frame_ms);
  j["failure_reasons"] = nlohmann::json::object();
  for (const auto& [reason, n] : failure_reasons) j["failure_reasons"][reason] = n;
  j["seed"] = seed;
  j["jobs"] = jobs;
  j["pipelined"] = pipelined;
  j["sensor"] = sensor;
  j["vignetting_strength"] = vignetting_strength;
  j["camera"] = camera;
  j["method"] = method;
  j["wall_time_s"] = wall_time_s;
  return j.dump(2);
}

std::string trialsCsvHeader() {
  std::string h;
  for (const char* c : kColumns) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

std::string trialsCsvRow(const TrialResult& r) {
  const TrialDraw& d = r.draw;
  const MissionSummary& m = r.summary;
  std::ostringstream os;
  os << std::setprecision(9);
  const ImageEffects& fx = d.effects;
  const Occluder* o = d.has_occluder && !d.effects.occluders.empty() ? &d.effects.occluders.front() : nullptr;
  os << d.index << ',' << d.seed << ',' << d.anchor_key << ',' << cell(d.anchor_label) << ',' << d.start.x << ','
     << d.start.y << ',' << d.start.yaw * kRadToDeg << ',' << d.lateral_offset_m << ','
     << d.heading_offset_rad * kRadToDeg << ',' << d.goal_key << ',' << cell(d.goal_label) << ',' << d.route_keys
     << ',' << d.route_paths << ',' << d.route_length_m << ',' << d.focal_scale << ',' << d.du_px << ','
     << d.dv_px << ',' << d.xi_scale << ',' << d.effects.gain << ',' << d.effects.surface_gain_sigma << ','
     << d.effects.noise_sigma << ',' << d.effects.drop_probability << ',' << (o ? 1 : 0) << ','
     << (o ? o->t_start : 0.0) << ',' << (o ? o->t_end : 0.0) << ',' << (o ? o->rP_in.x() : 0.0) << ','
     << (o ? o->rP_in.y() : 0.0) << ',' << d.odometry_radius_error_left << ',' << d.odometry_radius_error_right
     << ',' << d.odometry_track_error << ',' << d.wheel_slip << ','
     << (fx.hasSensorModel() ? "realistic" : "ideal") << ','
     << (fx.vignetting.enabled ? fx.vignetting.strength : 0.0) << ','
     << (fx.sensor_noise.enabled ? fx.sensor_noise.read_sigma : 0.0) << ','
     << (fx.sensor_noise.enabled ? fx.sensor_noise.conversion_gain : 0.0) << ','
     << (fx.auto_exposure.enabled ? fx.auto_exposure.target : 0.0) << ',' << d.camera_height_error_m << ','
     << d.camera_tilt_error_rad * kRadToDeg << ',' << d.camera_yaw_error_rad * kRadToDeg << ','
     << toString(d.change_level) << ',' << d.change.remove_posters.size() << ',' << d.change.swap_posters.size()
     << ',' << d.change.move_boxes.size() << ',' << d.change.lights_off.size() << ',' << d.change.dim_lights.size()
     << ',';
  if (d.change.ambient) os << *d.change.ambient;  // empty: the world's own
  os << ','
     << r.mission_timeout_s << ','
     << (r.success ? "success" : r.ran ? "failure" : "error") << ',' << cell(r.failure_reason) << ','
     << cell(r.stop_reason) << ',' << (r.stop_reason == toString(StopReason::kGoalReached) ? 1 : 0) << ','
     << (r.collided ? 1 : 0) << ',' << m.final_position_error_m << ',' << m.final_heading_error_deg << ','
     << m.final_longitudinal_error_m << ',' << m.final_lateral_error_m << ',' << m.max_lateral_error_m << ','
     << m.rms_lateral_error_m << ',' << m.max_held_lateral_offset_m << ',' << m.distance_m << ',' << m.mission_time_s << ',' << r.relocalizations << ','
     << r.frames << ',' << r.dropped_frames << ',' << r.exposure_gain_min << ',' << r.exposure_gain_max << ','
     << r.final_v << ',' << r.final_omega << ','
     << (r.stopped_at_end ? 1 : 0) << ',' << m.max_abs_v << ',' << m.max_abs_omega << ',' << r.non_finite_commands
     << ',' << r.commands_over_limits << ',' << cell(r.error) << ',';
  const TrialWorld& w = r.world;
  if (w.name.empty()) {
    os << ",,,,,,";
  } else {
    os << cell(w.name) << ',' << w.key_images << ','
       << (w.taught_length_m > 0 ? w.key_images / w.taught_length_m : 0.0) << ',' << w.verified_share << ','
       << w.junctions << ',' << w.wrong_junctions << ',' << (w.strongly_connected ? 1 : 0);
  }
  os << ',' << std::setprecision(4) << r.mean_frame_ms
     << ',' << r.max_frame_ms << ',' << r.wall_time_s;
  return os.str();
}

void writeTrialsCsv(const std::string& path, const std::vector<TrialResult>& results) {
  std::vector<std::string> rows;
  for (const TrialResult& r : results) rows.push_back(trialsCsvRow(r));
  writeTrialsCsvRows(path, rows);
}

void writeTrialsCsvRows(const std::string& path, const std::vector<std::string>& rows) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write");
  out << trialsCsvHeader() << '\n';
  for (const std::string& r : rows) out << r << '\n';
  out.close();
  if (!out) throw InputError(path, "", "write error");
}

bool writeFinalErrorsPlot(const std::string& dir, const std::vector<TrialResult>& results,
                          const TrialsOptions& options, const std::string& title, std::string* error) {
  try {
    const fs::path base(dir);
    // Errors below the floor are drawn on it (log scales).
    const double kFloorCm = 0.01, kFloorDeg = 0.01;
    int n = 0;
    {
      std::ofstream f(base / "final_errors.dat");
      f << "# one row per trial that ran: index position_error_cm heading_error_deg class reason\n"
        << "# class: 0 success, 1 goal reported but off (false success), 2 other failure\n"
        << "# (errors are drawn no lower than " << kFloorCm << " cm / " << kFloorDeg << " deg: log scales)\n"
        << std::setprecision(6);
      for (const TrialResult& r : results) {
        if (!r.ran || !r.summary.has_ground_truth) continue;
        const int cls = r.success ? 0 : r.failure_reason == "false_success" ? 1 : 2;
        f << r.draw.index << ' ' << std::max(kFloorCm, r.summary.final_position_error_m * 100) << ' '
          << std::max(kFloorDeg, r.summary.final_heading_error_deg) << ' ' << cls << ' '
          << (r.success ? "success" : r.failure_reason) << '\n';
        ++n;
      }
      if (!f) {
        if (error) *error = "cannot write " + (base / "final_errors.dat").string();
        return false;
      }
    }
    const double tol_cm = options.position_tolerance * 100, tol_deg = options.heading_tolerance * kRadToDeg;
    const fs::path gp = base / "final_errors.gp";
    std::ofstream out(gp);
    out << "# Final errors of the randomized trials (vmnav-trials).\n"
        << "# Data: final_errors.dat (one row per trial). Restyle and run: gnuplot final_errors.gp\n"
        << "set terminal pngcairo size 1500,650 font ',11'\n"
        << "set output 'final_errors.png'\n"
        << "N = " << std::max(n, 1) << "\n"
        << "set multiplot layout 1,3 title \"" << gpEscape(title) << "\"\n"
        << "set grid\nset logscale x\nset key bottom right\n"
        << "set style line 1 pt 7 ps 1.2 lc rgb '#2ca02c'\n"
        << "set style line 2 pt 9 ps 1.4 lc rgb '#ff7f0e'\n"
        << "set style line 3 pt 5 ps 1.1 lc rgb '#d62728'\n"
        << "# 1: heading vs position error, success box\n"
        << "set title 'final error of each trial'\n"
        << "set logscale y\n"
        << "set yrange [:200]  # (heading errors are at most 180 deg)\n"
        << "set xlabel 'final position error (cm)'\nset ylabel 'final heading error (deg)'\n"
        << "set object 1 rect from " << kFloorCm << ',' << kFloorDeg << " to " << tol_cm << ',' << tol_deg
        << " fc rgb '#2ca02c' fs transparent solid 0.12 noborder\n"
        << "set arrow 1 from " << tol_cm << ", graph 0 to " << tol_cm << ", graph 1 nohead dt 2 lc rgb '#2ca02c'\n"
        << "set arrow 2 from graph 0, first " << tol_deg << " to graph 1, first " << tol_deg
        << " nohead dt 2 lc rgb '#2ca02c'\n"
        << "plot 'final_errors.dat' using 2:($4 == 0 ? $3 : 1/0) with points ls 1 title 'success', \\\n"
        << "     '' using 2:($4 == 1 ? $3 : 1/0) with points ls 2 title 'goal reported, off', \\\n"
        << "     '' using 2:($4 == 2 ? $3 : 1/0) with points ls 3 title 'other failure'\n"
        << "unset object 1\nunset arrow 1\nunset arrow 2\nunset logscale y\nset autoscale y\n"
        << "# 2 and 3: cumulative distributions\n"
        << "set yrange [0:1.02]\nset ylabel 'fraction of trials'\n"
        << "set title 'final position error'\nset xlabel 'final position error (cm)'\n"
        << "set arrow 1 from " << tol_cm << ", graph 0 to " << tol_cm << ", graph 1 nohead dt 2 lc rgb '#2ca02c'\n"
        << "plot 'final_errors.dat' using 2:(1.0/N) smooth cumulative with steps lw 2 lc rgb '#1f77b4' title "
           "sprintf('%d trials', N), \\\n"
        << "     '' using 2:(0.0) with points pt 2 lc rgb '#1f77b4' notitle\n"
        << "unset arrow 1\n"
        << "set title 'final heading error'\nset xlabel 'final heading error (deg)'\nset xrange [:200]\n"
        << "set arrow 1 from " << tol_deg << ", graph 0 to " << tol_deg << ", graph 1 nohead dt 2 lc rgb '#2ca02c'\n"
        << "plot 'final_errors.dat' using 3:(1.0/N) smooth cumulative with steps lw 2 lc rgb '#9467bd' title "
           "sprintf('%d trials', N), \\\n"
        << "     '' using 3:(0.0) with points pt 2 lc rgb '#9467bd' notitle\n"
        << "unset multiplot\n";
    out.close();
    if (!out) {
      if (error) *error = "cannot write " + gp.string();
      return false;
    }
    return runGnuplot(gp.string(), error);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

}  // namespace vmnav
