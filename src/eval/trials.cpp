#include "vmnav/eval/trials.h"

#include "core/option_errors_internal.h"
#include "eval/portable_draws_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>

#include <visp3/core/vpRxyzVector.h>

#include "vmnav/core/parallel_for.h"

#include "vmnav/core/error.h"
#include "vmnav/eval/sim_mission.h"
#include "vmnav/memory/virtual_memory.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

using eval_internal::pick;
using eval_internal::splitmix64;
using eval_internal::symmetric;
using eval_internal::unit;

std::string label(const VisualMemory& memory, int key_id) {
  const KeyImage& k = memory.keyImage(key_id);
  const VisualPath& p = memory.path(k.path_id);
  return (p.name.empty() ? "path" + std::to_string(p.id) : p.name) + ":" + std::to_string(k.index);
}

/// Length of a route from the taught odometry between consecutive key images of a path (m).
double routeLength(const VisualMemory& memory, const Route& route) {
  double len = 0.0;
  for (std::size_t i = 1; i < route.steps.size(); ++i) {
    const RouteStep& a = route.steps[i - 1];
    const RouteStep& b = route.steps[i];
    if (a.path_id == b.path_id && b.index == a.index + 1)
      len += memory.keyImage(b.key_id).odo_from_previous.head<2>().norm();
  }
  return len;
}

void checkRange(internal::OptionErrors& e, const char* name, const UniformRange& r, double lo, double hi) {
  e.require(std::isfinite(r.min) && std::isfinite(r.max) && r.min <= r.max && r.min >= lo && r.max <= hi, name,
            "[" + formatValue(r.min) + ", " + formatValue(r.max) + "]",
            "must be within [" + formatValue(lo) + ", " + formatValue(hi) + "], min <= max");
}

void checkValue(internal::OptionErrors& e, const char* name, double v, double lo, double hi) {
  e.require(std::isfinite(v) && v >= lo && v <= hi, name, formatValue(v),
            "must be within [" + formatValue(lo) + ", " + formatValue(hi) + "]");
}

/// A field of TrialRanges that a trial draws from, and its admissible bounds:
/// a scalar (`value`: within [lo, hi]) or a range (`range`: both ends within
/// [lo, hi], min <= max). Exactly one of `value` and `range` is set.
struct DrawnField {
  const char* name;
  double TrialRanges::*value;
  UniformRange TrialRanges::*range;
  double lo, hi;  ///< in the field's unit (TrialRanges)
};

/// Every drawn field of TrialRanges, in the order of its declaration (and of the
/// validation messages).
constexpr DrawnField kDrawnFields[] = {
    {"max_lateral_offset", &TrialRanges::max_lateral_offset, nullptr, 0.0, 2.0},
    {"max_heading_offset", &TrialRanges::max_heading_offset, nullptr, 0.0, M_PI / 2},
    {"max_focal_error", &TrialRanges::max_focal_error, nullptr, 0.0, 0.5},
    {"max_principal_point_error", &TrialRanges::max_principal_point_error, nullptr, 0.0, 100.0},
    {"max_xi_error", &TrialRanges::max_xi_error, nullptr, 0.0, 0.5},
    {"gain", nullptr, &TrialRanges::gain, 0.0, 10.0},
    {"surface_gain_sigma", nullptr, &TrialRanges::surface_gain_sigma, 0.0, 0.99},
    {"noise_sigma", nullptr, &TrialRanges::noise_sigma, 0.0, 100.0},
    {"drop_probability", &TrialRanges::drop_probability, nullptr, 0.0, 1.0},
    {"occluder_probability", &TrialRanges::occluder_probability, nullptr, 0.0, 1.0},
    {"occluder_start", nullptr, &TrialRanges::occluder_start, 0.0, 1e6},
    {"occluder_duration", nullptr, &TrialRanges::occluder_duration, 1e-3, 1e6},
    {"occluder_distance", nullptr, &TrialRanges::occluder_distance, 0.0, 20.0},
    {"max_occluder_lateral", &TrialRanges::max_occluder_lateral, nullptr, 0.0, 5.0},
    {"max_odometry_scale_error", &TrialRanges::max_odometry_scale_error, nullptr, 0.0, 0.2},
    {"max_odometry_wheel_asymmetry", &TrialRanges::max_odometry_wheel_asymmetry, nullptr, 0.0, 0.2},
    {"max_odometry_track_error", &TrialRanges::max_odometry_track_error, nullptr, 0.0, 0.4},
    {"wheel_slip", nullptr, &TrialRanges::wheel_slip, 0.0, 1.0},
    {"conversion_gain", nullptr, &TrialRanges::conversion_gain, 0.1, 1e6},
    {"auto_exposure_target", nullptr, &TrialRanges::auto_exposure_target, 1.0, 254.0},
    {"max_camera_height_error", &TrialRanges::max_camera_height_error, nullptr, 0.0, 0.5},
    {"max_camera_tilt_error", &TrialRanges::max_camera_tilt_error, nullptr, 0.0, 0.5},
    {"max_camera_yaw_error", &TrialRanges::max_camera_yaw_error, nullptr, 0.0, 0.5},
};


}  // namespace

double UniformRange::draw(std::mt19937_64& rng) const { return min + (max - min) * unit(rng); }

void TrialRanges::setHandEyeError(bool on) {
  max_camera_height_error = on ? 0.01 : 0.0;
  max_camera_tilt_error = on ? M_PI / 180.0 : 0.0;
  max_camera_yaw_error = on ? M_PI / 180.0 : 0.0;
}

void TrialRanges::validate() const {
  internal::OptionErrors e("trial ranges");
  for (const DrawnField& f : kDrawnFields) {
    if (f.value) checkValue(e, f.name, this->*f.value, f.lo, f.hi);
    else checkRange(e, f.name, this->*f.range, f.lo, f.hi);
  }
  e.require(min_route_keys >= 1, "min_route_keys", min_route_keys, "must be >= 1");
  e.require(max_route_keys == 0 || max_route_keys >= min_route_keys, "max_route_keys", max_route_keys,
            "must be 0 or >= min_route_keys");
  e.throwIfAny();
}

void TrialsOptions::validate() const {
  internal::OptionErrors e("trials options");
  e.require(trials >= 1, "trials", trials, "must be >= 1");
  e.require(jobs >= 1 && jobs <= 256, "jobs", jobs, "must be in [1, 256]");
  for (int i : only)
    e.require(i >= 0 && i < trials, "only", std::to_string(i), "must be in [0, " + std::to_string(trials) + ")");
  checkValue(e, "position_tolerance", position_tolerance, 0.0, 10.0);
  checkValue(e, "heading_tolerance", heading_tolerance, 0.0, M_PI);
  checkValue(e, "timeout_factor", timeout_factor, 1.0, 100.0);
  checkValue(e, "timeout_margin", timeout_margin, 0.0, 1e5);
  // The nested options are checked too, so that every bad field is named at once.
  e.nested("ranges", ranges);
  e.nested("navigator", navigator);
  e.nested("simulator", simulator);
  e.throwIfAny();
}

std::uint64_t trialSeed(std::uint64_t seed, int index) {
  return splitmix64(splitmix64(seed) ^ (static_cast<std::uint64_t>(index) * 0xD1B54A32D192ED03ULL));
}

TrialDraw drawTrial(const TrialRanges& ranges, const VisualMemory& memory, const TeachGroundTruth& truth,
                    const CameraRig& rig, std::uint64_t seed, int index) {
  ranges.validate();
  if (memory.paths().empty()) throw InputError("memory", "", "the visual memory has no visual path");
  TrialDraw d;
  d.index = index;
  d.seed = trialSeed(seed, index);
  std::mt19937_64 rng(d.seed);

  // Start: a key image of the first path, offset across and in heading.
  const VisualPath& first = memory.paths().front();
  std::vector<int> anchors;
  for (int id : first.key_ids)
    if (truth.key_images.count(id)) anchors.push_back(id);
  if (anchors.empty())
    throw InputError("ground truth", "", "no key image of the first path (" + first.name +
                                             ") has a true pose: is it the ground truth of this memory?");
  d.anchor_key = anchors[pick(rng, anchors.size())];
  d.anchor_label = label(memory, d.anchor_key);
  d.lateral_offset_m = symmetric(rng, ranges.max_lateral_offset);
  d.heading_offset_rad = symmetric(rng, ranges.max_heading_offset);
  const Pose2D a = truth.key_images.at(d.anchor_key).wPr;
  d.start = {a.x - d.lateral_offset_m * std::sin(a.yaw), a.y + d.lateral_offset_m * std::cos(a.yaw),
             simWrapAngle(a.yaw + d.heading_offset_rad)};

  // Goal: a random key image with an admissible route from the anchor.
  std::vector<int> other, same;
  for (const KeyImage& k : memory.keyImages()) {
    if (k.id == d.anchor_key || !truth.key_images.count(k.id)) continue;
    (k.path_id != first.id ? other : same).push_back(k.id);
  }
  std::vector<std::vector<int>> pools;
  if (ranges.prefer_other_path) {
    pools = {other, same};
  } else {
    pools = {other};
    pools[0].insert(pools[0].end(), same.begin(), same.end());
  }
  bool found = false;
  for (std::vector<int>& pool : pools) {
    // Fisher-Yates with the portable draw; the first admissible candidate wins.
    for (std::size_t i = 0; i < pool.size() && !found; ++i) {
      std::swap(pool[i], pool[i + pick(rng, pool.size() - i)]);
      const Route r = memory.planRoute(d.anchor_key, pool[i]);
      if (!r.found || r.size() < ranges.min_route_keys ||
          (ranges.max_route_keys > 0 && r.size() > ranges.max_route_keys))
        continue;
      d.goal_key = pool[i];
      d.route_keys = r.size();
      d.route_paths = static_cast<int>(r.segments.size());
      d.route_length_m = routeLength(memory, r);
      found = true;
    }
    if (found) break;
  }
  if (!found)
    throw InputError("memory", "", "no goal key image with a route of " + std::to_string(ranges.min_route_keys) +
                                       (ranges.max_route_keys > 0 ? "-" + std::to_string(ranges.max_route_keys) : "+") +
                                       " key images from key image " + std::to_string(d.anchor_key));
  d.goal_label = label(memory, d.goal_key);

  // The navigator's calibration error (xi is drawn in every trial so that the
  // other draws do not depend on the camera, and applied only when xi > 0).
  d.focal_scale = 1.0 + symmetric(rng, ranges.max_focal_error);
  d.du_px = symmetric(rng, ranges.max_principal_point_error);
  d.dv_px = symmetric(rng, ranges.max_principal_point_error);
  const double xi_scale = 1.0 + symmetric(rng, ranges.max_xi_error);
  d.xi_scale = rig.camera.isPerspective() ? 1.0 : xi_scale;

  // Lighting, sensor, drops and an occluder.
  d.effects.gain = ranges.gain.draw(rng);
  d.effects.surface_gain_sigma = ranges.surface_gain_sigma.draw(rng);
  d.effects.noise_sigma = ranges.noise_sigma.draw(rng);
  d.effects.drop_probability = ranges.drop_probability;
  d.has_occluder = unit(rng) < ranges.occluder_probability;
  Occluder o;
  o.t_start = ranges.occluder_start.draw(rng);
  o.t_end = o.t_start + ranges.occluder_duration.draw(rng);
  o.slide_time = std::min(0.5, 0.25 * (o.t_end - o.t_start));
  const double ahead = ranges.occluder_distance.draw(rng);
  const double across = symmetric(rng, ranges.max_occluder_lateral);
  const double side = unit(rng) < 0.5 ? 1.0 : -1.0;  // enters from the left (+) or the right (-)
  o.rP_in = {ahead, across, 0.35};
  o.rP_out = {ahead, across + side * 2.5, 0.35};
  if (d.has_occluder) d.effects.occluders.push_back(o);

  // Odometry: a common scale error, a left/right asymmetry, track error, slip.
  const double scale = symmetric(rng, ranges.max_odometry_scale_error);
  const double asym = symmetric(rng, ranges.max_odometry_wheel_asymmetry);
  d.odometry_radius_error_left = scale - asym;
  d.odometry_radius_error_right = scale + asym;
  d.odometry_track_error = symmetric(rng, ranges.max_odometry_track_error);
  d.wheel_slip = ranges.wheel_slip.draw(rng);

  // The sensor model (docs/design.md §7.1): drawn in every trial (last: the
  // draws above do not depend on it), applied in a realistic one, where the
  // noise drawn above is the sensor's read noise instead of a constant noise
  // added to the image. The lens is not drawn: it is the teach's.
  d.effects.sensor_noise.conversion_gain = ranges.conversion_gain.draw(rng);
  d.effects.auto_exposure.target = ranges.auto_exposure_target.draw(rng);
  d.effects.setSensorModel(ranges.sensor);
  d.effects.vignetting.enabled = false;
  if (ranges.sensor == SensorModel::kRealistic) {
    d.effects.sensor_noise.read_sigma = d.effects.noise_sigma;
    d.effects.noise_sigma = 0.0;
    if (truth.sensor && truth.sensor->vignetting.enabled) d.effects.vignetting = truth.sensor->vignetting;
  }

  // The hand-eye error of the navigator's rig, last: every draw above is the
  // same with it and without it.
  // (A zero bound gives +0, not -0: trials.csv is the same with the error off
  // as before it existed.)
  auto draw = [&](double bound) {
    const double v = symmetric(rng, bound);
    return v == 0.0 ? 0.0 : v;
  };
  d.camera_height_error_m = draw(ranges.max_camera_height_error);
  d.camera_tilt_error_rad = draw(ranges.max_camera_tilt_error);
  d.camera_yaw_error_rad = draw(ranges.max_camera_yaw_error);
  return d;
}

void drawTrialChange(TrialDraw& draw, const TrialRanges& ranges, const World& world, const TeachGroundTruth& truth,
                     std::uint64_t seed) {
  draw.change_level = ranges.changes;
  std::mt19937_64 rng(changeSeed(seed, draw.index));
  draw.change = drawWorldChange(world, truth, ranges.changes, rng);
}

CameraRig perturbedRig(const CameraRig& rig, const TrialDraw& draw) {
  CameraRig out = rig;
  out.camera = rig.camera.perturbed(draw.focal_scale, draw.focal_scale, draw.du_px, draw.dv_px, draw.xi_scale);
  if (draw.camera_height_error_m != 0.0 || draw.camera_tilt_error_rad != 0.0 || draw.camera_yaw_error_rad != 0.0) {
    // Rotations about the robot's axes through the camera centre, then the height.
    const vpRotationMatrix rRr(vpRxyzVector(0.0, draw.camera_tilt_error_rad, draw.camera_yaw_error_rad));
    const vpRotationMatrix rRc = rRr * rig.rMc.getRotationMatrix();
    vpTranslationVector rtc = rig.rMc.getTranslationVector();
    rtc[2] += draw.camera_height_error_m;
    out.rMc = vpHomogeneousMatrix(rtc, rRc);
  }
  out.name = rig.name + " (perturbed)";
  return out;
}

TrialResult runTrial(const TrialInputs& inputs, const TrialsOptions& options, const TrialDraw& draw,
                     const TrialFrameCallback& on_frame) {
  if (!inputs.world || !inputs.memory || !inputs.truth)
    throw InputError("trials", "", "world, memory and ground truth are all required");
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult r;
  r.draw = draw;

  SimMissionConfig cfg;
  World changed;  // the world as the trial's change left it (docs/design.md §8)
  if (!draw.change.empty()) changed = applyWorldChange(*inputs.world, draw.change);
  cfg.world = draw.change.empty() ? inputs.world : &changed;
  cfg.memory = inputs.memory;
  cfg.truth = inputs.truth;
  cfg.sim_rig = inputs.rig;
  cfg.nav_rig = perturbedRig(inputs.rig, draw);
  // Another camera than the memory's (docs/design.md §2.11): joined through
  // the robot's camera as the navigator believes it, this trial's.
  // Whether it is another camera is a property of the true one (a hand-eye
  // error turns the believed camera without making it another).
  const MixedCameraPlan plan = needsVirtualViews(*inputs.memory, inputs.rig)
                                   ? planMixedCameras(*inputs.memory, cfg.nav_rig)
                                   : MixedCameraPlan{};
  if (plan.mode != MixedCameraMode::kNone) {
    if (plan.key_views) cfg.memory = &plan.key_views->memory;
    cfg.nav_rig = plan.navigator_rig;
    cfg.current_view = plan.current_view;
    cfg.mixed_cameras = toString(plan.mode);
    cfg.memory_camera = plan.memory_camera;
  }
  cfg.start = draw.start;
  cfg.goal_key = draw.goal_key;
  cfg.navigator = options.navigator;
  cfg.navigator.key_rMc = plan.key_rMc;
  cfg.pipelined = options.pipelined;
  cfg.navigator.seed = draw.seed;
  r.mission_timeout_s =
      options.timeout_margin + options.timeout_factor * draw.route_length_m / options.navigator.control.speed;
  cfg.navigator.mission_timeout = r.mission_timeout_s;
  cfg.simulator = options.simulator;
  cfg.simulator.seed = draw.seed;
  ImageEffects& fx = cfg.simulator.effects;
  fx.gain = draw.effects.gain;
  fx.surface_gain_sigma = draw.effects.surface_gain_sigma;
  fx.noise_sigma = draw.effects.noise_sigma;
  fx.drop_probability = draw.effects.drop_probability;
  fx.vignetting = draw.effects.vignetting;
  fx.sensor_noise = draw.effects.sensor_noise;
  fx.auto_exposure = draw.effects.auto_exposure;
  fx.occluders.insert(fx.occluders.end(), draw.effects.occluders.begin(), draw.effects.occluders.end());
  RobotOptions& robot = cfg.simulator.robot;
  robot.odometry_radius_error_left = draw.odometry_radius_error_left;
  robot.odometry_radius_error_right = draw.odometry_radius_error_right;
  robot.odometry_track_error = draw.odometry_track_error;
  robot.wheel_slip = draw.wheel_slip;
  cfg.write_plots = false;
  if (!options.trial_dir_root.empty()) {
    char name[32];
    std::snprintf(name, sizeof(name), "trial_%04d", draw.index);
    cfg.out_dir = (fs::path(options.trial_dir_root) / name).string();
  }

  const double v_limit = options.navigator.control.speed + 1e-9;
  const double omega_limit = options.navigator.control.max_omega + 1e-9;
  bool have_command = false;
  double sum_ms = 0.0;
  cfg.on_frame = [&](const NavigationStepReport& rep) {
    ++r.frames;
    if (rep.dropped_frame) ++r.dropped_frames;
    const VelocityCommand& c = rep.command;
    if (!std::isfinite(c.v) || !std::isfinite(c.omega)) ++r.non_finite_commands;
    else if (std::abs(c.v) > v_limit || std::abs(c.omega) > omega_limit) ++r.commands_over_limits;
    r.final_v = c.v;
    r.final_omega = c.omega;
    have_command = true;
    r.frame_ms.push_back(static_cast<float>(rep.frame_ms));
    sum_ms += rep.frame_ms;
    r.max_frame_ms = std::max(r.max_frame_ms, rep.frame_ms);
    if (on_frame) on_frame(rep);
  };

  SimMissionResult res;
  try {
    res = runSimMission(cfg);
  } catch (const std::exception& e) {
    r.markError(e.what());
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  r.ran = true;
  r.summary = res.summary;
  r.stop_reason = toString(res.stop_reason);
  r.collided = res.collided;
  r.exposure_gain_min = res.exposure_gain_min;
  r.exposure_gain_max = res.exposure_gain_max;
  r.relocalizations = res.summary.relocalizations;
  r.mean_frame_ms = r.frames > 0 ? sum_ms / r.frames : 0.0;
  r.stopped_at_end = !have_command || (r.final_v == 0.0 && r.final_omega == 0.0);
  const bool reached = res.stop_reason == StopReason::kGoalReached;
  const bool within = res.summary.has_ground_truth &&
                      res.summary.final_position_error_m <= options.position_tolerance &&
                      res.summary.final_heading_error_deg <= options.heading_tolerance * 180.0 / M_PI;
  r.success = reached && within && !r.collided;
  if (!r.success) r.failure_reason = r.collided ? "collision" : reached ? "false_success" : r.stop_reason;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<TrialResult> runTrials(const TrialInputs& inputs, const TrialsOptions& options,
                                   const TrialProgressCallback& progress) {
  options.validate();
  if (!inputs.world || !inputs.memory || !inputs.truth)
    throw InputError("trials", "", "world, memory and ground truth are all required");
  const CentralCamera& cam = inputs.rig.camera;
  // Another camera is seen through virtual views (runTrial); a calibration of
  // the memory's camera must have its image size.
  if (!needsVirtualViews(*inputs.memory, inputs.rig) &&
      (cam.width() != inputs.memory->rig.camera.width() || cam.height() != inputs.memory->rig.camera.height()))
    throw InputError(inputs.rig.source.empty() ? inputs.rig.name : inputs.rig.source, "",
                     "camera image size " + std::to_string(cam.width()) + "x" + std::to_string(cam.height()) +
                         " differs from the memory's key images");
  const std::vector<int> indices = selectedTrials(options);
  // Every draw first: bad inputs fail before any mission runs.
  std::vector<TrialDraw> draws;
  for (int i : indices) {
    draws.push_back(drawTrial(options.ranges, *inputs.memory, *inputs.truth, inputs.rig, options.seed, i));
    drawTrialChange(draws.back(), options.ranges, *inputs.world, *inputs.truth, options.seed);
    Simulator::Options so = options.simulator;
    so.effects.occluders.insert(so.effects.occluders.end(), draws.back().effects.occluders.begin(),
                                draws.back().effects.occluders.end());
    so.validate();
  }

  return runTrialsInParallel(draws.size(), options.jobs, [&](std::size_t i) {
    try {
      return runTrial(inputs, options, draws[i]);
    } catch (const std::exception& e) {
      TrialResult r;
      r.draw = draws[i];
      r.markError(e.what());
      return r;
    }
  }, progress);
}

void TrialResult::markError(const std::string& what) {
  ran = false;
  error = what;
  failure_reason = "error";
  stop_reason = "none";
}

std::vector<int> selectedTrials(const TrialsOptions& options) {
  std::vector<int> indices;
  if (options.only.empty()) {
    for (int i = 0; i < options.trials; ++i) indices.push_back(i);
  } else {
    const std::set<int> s(options.only.begin(), options.only.end());
    indices.assign(s.begin(), s.end());
  }
  return indices;
}

std::vector<TrialResult> runTrialsInParallel(std::size_t count, int jobs,
                                             const std::function<TrialResult(std::size_t)>& run_one,
                                             const TrialProgressCallback& progress) {
  std::vector<TrialResult> results(count);
  std::mutex mutex;
  int finished = 0;
  parallelFor(count, static_cast<unsigned>(std::max(1, jobs)), [&](std::size_t i) {
    TrialResult r = run_one(i);
    std::lock_guard<std::mutex> lock(mutex);
    results[i] = std::move(r);
    ++finished;
    if (progress) {
      try {
        progress(results[i], finished, static_cast<int>(count));
      } catch (...) {
        // A failing progress display must not stop the trials.
      }
    }
  });
  return results;
}

}  // namespace vmnav
