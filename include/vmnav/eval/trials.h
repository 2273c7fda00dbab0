#pragma once
/// @file
/// Randomized trials (docs/design.md §8): many independent simulated missions,
/// each with its own seeded draw of start offset, goal, camera calibration error,
/// lighting, sensor model and noise, an occluder, dropped frames and odometry
/// errors, run in parallel.
/// The teach ground truth only places the robot and judges the outcome; the
/// navigator never sees it.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/eval/ground_truth.h"
#include "vmnav/eval/mission_evaluation.h"
#include "vmnav/eval/trial_world_change.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/sim/image_effects.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// A closed interval `[min, max]` a value is drawn from, uniformly (min == max: fixed).
struct UniformRange {
  double min = 0.0;  ///< lower bound (unit of the field it draws)
  double max = 0.0;  ///< upper bound (same unit), >= min
  /// A value in `[min, max]` from `rng` (one draw; portable: uses the raw 64-bit output).
  double draw(std::mt19937_64& rng) const;
};

/// What each trial draws, and from where. Defaults: the ranges of the randomized
/// trials of the issue (±0.3 m, ±15 deg, focal ±5 %, principal point ±5 px,
/// xi ±10 %, gain 0.6-1.4, 5 % dropped frames), and the realistic sensor model
/// (docs/design.md §7.1: the teach's vignetting, shot and read noise,
/// auto-exposure).
struct TrialRanges {
  double max_lateral_offset = 0.3;  ///< start offset across the anchor key image's heading, in ±this (m)
  double max_heading_offset = 0.2617993877991494;  ///< start heading offset in ±this (rad), 15 deg
  double max_focal_error = 0.05;  ///< the navigator's focal lengths scaled by 1 ± this (relative)
  double max_principal_point_error = 5.0;  ///< its principal point moved by ±this on each axis (px)
  double max_xi_error = 0.10;     ///< its xi scaled by 1 ± this (relative; catadioptric cameras only)
  UniformRange gain{0.6, 1.4};    ///< global exposure gain (dimensionless)
  UniformRange surface_gain_sigma{0.0, 0.15};  ///< per-surface brightness variation (relative std)
  UniformRange noise_sigma{0.0, 3.0};  ///< Gaussian sensor noise std (gray levels)
  double drop_probability = 0.05;  ///< probability that a frame is dropped
  double occluder_probability = 1.0;  ///< probability that a trial has an occluder
  UniformRange occluder_start{3.0, 30.0};   ///< mission time the occluder starts sliding in (s)
  UniformRange occluder_duration{1.5, 4.0}; ///< from entering to having left the view (s)
  UniformRange occluder_distance{0.7, 1.5}; ///< its centre ahead of the robot origin (m)
  double max_occluder_lateral = 0.3;        ///< its centre across the robot, in ±this (m)
  double max_odometry_scale_error = 0.03;   ///< odometry wheel radii too large by ±this (relative)
  double max_odometry_wheel_asymmetry = 0.005;  ///< left/right radius difference, ±this (relative)
  double max_odometry_track_error = 0.03;   ///< odometry axle track error, ±this (relative)
  UniformRange wheel_slip{0.0, 0.003};      ///< force-dependent wheel slip (m/s per N)
  /// The camera's sensor model (docs/design.md §7.1). kRealistic: the teach's
  /// lens (its vignetting, from TeachGroundTruth::sensor; none when the memory
  /// was taught with the ideal sensor or has no record), and per trial what
  /// changes between runs: shot and read noise (the drawn `noise_sigma` is then
  /// the read noise's std, and no constant noise is added; `conversion_gain`
  /// drawn) and the auto-exposure (`auto_exposure_target` drawn, with the scene
  /// brightness `gain`). kIdeal: none of them, `noise_sigma` the constant
  /// Gaussian noise. The sensor ranges are drawn in every trial, last, so that
  /// the other draws are the same with either model and with any lens.
  SensorModel sensor = SensorModel::kRealistic;
  UniformRange conversion_gain{8.0, 32.0};        ///< SensorNoiseOptions::conversion_gain (e-/gray level)
  UniformRange auto_exposure_target{100.0, 120.0};  ///< AutoExposureOptions::target (gray levels)
  /// The hand-eye error of the navigator's rig (docs/design.md §8, "Hand-eye
  /// error"): its camera raised by ±this (m), turned about the robot's y axis
  /// (tilt) and z axis (yaw) through the camera centre by ±these (rad). 0 by
  /// default (exact `rMc`); handEyeError() gives the trials' ±1 cm, ±1°, ±1°.
  /// Drawn in every trial after everything else, so that the other draws do not
  /// depend on it.
  double max_camera_height_error = 0.0;
  double max_camera_tilt_error = 0.0;  ///< (rad), see max_camera_height_error
  double max_camera_yaw_error = 0.0;   ///< (rad), see max_camera_height_error
  /// Sets the three hand-eye bounds above to ±1 cm, ±1° and ±1° (on) or to 0 (off).
  void setHandEyeError(bool on);
  /// How much the world changed since the teach, drawn per trial
  /// (trial_world_change.h; its own random stream: the other draws are the
  /// same at every level). kNone by default.
  ChangeLevel changes = ChangeLevel::kNone;
  /// Prefer a goal on another visual path than the start's (the mission crosses paths).
  bool prefer_other_path = true;
  int min_route_keys = 3;  ///< the planned route from the anchor has at least this many key images
  int max_route_keys = 0;  ///< and at most this many (0: no limit)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Everything drawn for one trial. Reproducible from (seed, index) alone.
struct TrialDraw {
  int index = 0;              ///< trial number, from 0
  std::uint64_t seed = 0;     ///< the trial's own seed (from the base seed and the index)
  int anchor_key = -1;        ///< key image of the memory's first path the start is placed at
  std::string anchor_label;   ///< the same as `PATH:INDEX` (e.g. "P0:3")
  double lateral_offset_m = 0.0;     ///< start offset to the left of the anchor's heading (m)
  double heading_offset_rad = 0.0;   ///< start heading minus the anchor's (rad)
  Pose2D start;               ///< true start pose (m, rad), from the teach ground truth
  int goal_key = -1;          ///< goal key image id (reachable from the anchor)
  std::string goal_label;     ///< the same as `PATH:INDEX`
  int route_keys = 0;         ///< key images of the route planned from the anchor
  int route_paths = 0;        ///< visual paths it crosses
  double route_length_m = 0.0;  ///< its length from the taught odometry (m)
  double focal_scale = 1.0;   ///< navigator's gx, gy = true x this
  double du_px = 0.0;         ///< navigator's u0 = true + this (px)
  double dv_px = 0.0;         ///< navigator's v0 = true + this (px)
  double xi_scale = 1.0;      ///< navigator's xi = true x this
  /// Gain, surface variation, noise, drops, occluder, and the sensor model
  /// (sensor_noise, auto_exposure: enabled in a realistic trial; vignetting:
  /// the teach's lens in a realistic trial, disabled otherwise).
  ImageEffects effects;
  bool has_occluder = false;  ///< effects.occluders holds one occluder
  double odometry_radius_error_left = 0.0;   ///< RobotOptions field of the same name
  double odometry_radius_error_right = 0.0;  ///< RobotOptions field of the same name
  double odometry_track_error = 0.0;         ///< RobotOptions field of the same name
  double wheel_slip = 0.0;                   ///< RobotOptions field of the same name (m/s per N)
  double camera_height_error_m = 0.0;        ///< navigator's camera higher than the true one by this (m)
  double camera_tilt_error_rad = 0.0;        ///< turned about the robot's y axis by this (rad)
  double camera_yaw_error_rad = 0.0;         ///< turned about the robot's z axis by this (rad)
  ChangeLevel change_level = ChangeLevel::kNone;  ///< the level `change` was drawn at
  WorldChange change;  ///< the world's change since the teach (empty: none), applied for the mission
};

/// The seed of trial `index` of a run with base seed `seed` (a 64-bit mix of both).
std::uint64_t trialSeed(std::uint64_t seed, int index);

/// Draws trial `index` (std::mt19937_64 seeded with trialSeed(seed, index)):
/// anchor = a random key image of the memory's first path, start = its true pose
/// (from `truth`) offset across and in heading; goal = a random key image with a
/// route from the anchor (another path first when `prefer_other_path`);
/// calibration error (xi only when `rig` is catadioptric); image and odometry
/// effects; the sensor model's values (applied when `ranges.sensor` is
/// kRealistic, with the vignetting of `truth.sensor`: the teach's lens). Throws InputError when the memory or the truth cannot give a trial
/// (no key image with a true pose, no reachable goal).
TrialDraw drawTrial(const TrialRanges& ranges, const VisualMemory& memory, const TeachGroundTruth& truth,
                    const CameraRig& rig, std::uint64_t seed, int index);

/// Draws the world's change of trial `draw.index` at `ranges.changes` into
/// `draw` (from changeSeed(seed, index): the other draws are untouched); moved
/// boxes keep clear of the paths of `truth`.
void drawTrialChange(TrialDraw& draw, const TrialRanges& ranges, const World& world, const TeachGroundTruth& truth,
                     std::uint64_t seed);

/// The navigator's camera of a trial: `rig` with the drawn calibration error
/// (intrinsics) and hand-eye error (`rMc`: height, then the rotations about the
/// robot's z and y axes through the camera centre).
CameraRig perturbedRig(const CameraRig& rig, const TrialDraw& draw);

/// What the trials run on. All pointers are required and must outlive the run.
struct TrialInputs {
  const World* world = nullptr;            ///< the simulated world
  const VisualMemory* memory = nullptr;    ///< the taught memory
  const TeachGroundTruth* truth = nullptr; ///< its teach ground truth (placement and evaluation only)
  CameraRig rig;  ///< the true camera: the simulator renders with it; the navigator gets it perturbed
};

/// Options of a trials run.
struct TrialsOptions {
  int trials = 50;           ///< number of trials (indices 0 .. trials-1)
  int jobs = 1;              ///< trials run in parallel, one thread and one simulator each
  /// Each mission simulates its next frame while navigating (SimMissionConfig::pipelined).
  bool pipelined = false;
  std::uint64_t seed = 1;    ///< base seed
  /// Run only these trial indices (each in [0, trials)); empty: all. A trial gives
  /// the same result whether it runs alone or among the others.
  std::vector<int> only;
  TrialRanges ranges;        ///< what each trial draws
  NavigatorOptions navigator;    ///< the navigator under test (its seed and timeout are set per trial)
  Simulator::Options simulator;  ///< base simulation (seed, effects, odometry errors set per trial)
  double position_tolerance = 0.03;   ///< success: final position error within this (m)
  double heading_tolerance = 0.02617993877991494;  ///< and final heading error within this (rad), 1.5 deg
  /// Mission timeout of a trial: `timeout_margin + timeout_factor * route_length / speed` (s).
  double timeout_factor = 2.0;  ///< (dimensionless)
  double timeout_margin = 60.0; ///< (s)
  /// When not empty, each trial writes `log.csv` and `summary.json` to
  /// `<trial_dir_root>/trial_<index>` (no plots).
  std::string trial_dir_root;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The world a trial ran in, when it was generated and taught for the trial
/// (generated_world_trials.h); empty for the trials of one taught memory.
struct TrialWorld {
  std::string name;             ///< "generated:STYLE:SEED" ("" : the run's one world)
  bool taught = false;          ///< the teach finished (else the mission did not run)
  int key_images = 0;           ///< key images stored
  double taught_length_m = 0.0; ///< taught path length, from odometry (m)
  /// Share of key images with enough verified correspondences (Hypothesis 2), in [0, 1].
  double verified_share = 0.0;
  int junctions = 0;            ///< junctions found
  int wrong_junctions = 0;      ///< of them, wrong by the ground truth (junction_truth.h)
  bool strongly_connected = false;  ///< the memory's graph
  double teach_wall_time_s = 0.0;   ///< processing time of the teach (s)
};

/// The outcome of one trial.
struct TrialResult {
  TrialDraw draw;               ///< what was drawn
  TrialWorld world;             ///< the trial's own generated world (name empty otherwise)
  bool ran = false;             ///< the mission ran to its end (false: `error` says why)
  std::string error;            ///< internal error of a trial that did not run
  bool success = false;         ///< goal reached AND final errors within the tolerances
  /// Why it failed ("" on success): "false_success" (the navigator reported the
  /// goal reached, the truth says it is off), "collision", or the navigator's
  /// stop reason ("lost", "timeout", "unreachable_goal", "not_localized",
  /// "end_of_stream", "goal_missed": stopped on the goal but, by its own
  /// estimate, outside the goal tolerances; "blocked": commanded to move, the
  /// view did not change); "error" when it did not run.
  std::string failure_reason;
  std::string stop_reason;      ///< toString(StopReason) of the navigator
  bool collided = false;        ///< the robot touched a wall or box
  MissionSummary summary;       ///< the mission figures (final errors, lateral errors, distance...)
  double mission_timeout_s = 0.0;  ///< the timeout used (s)
  double final_v = 0.0;         ///< V of the last command the navigator gave (m/s)
  double final_omega = 0.0;     ///< omega of that command (rad/s)
  bool stopped_at_end = false;  ///< that command was a stop (V = 0, omega = 0)
  int non_finite_commands = 0;  ///< commands with a NaN or infinite component
  int commands_over_limits = 0; ///< commands with |V| > speed or |omega| > max_omega
  int frames = 0;               ///< navigator steps
  int dropped_frames = 0;       ///< steps without an image
  double exposure_gain_min = 1.0;  ///< lowest exposure gain of the camera (1 without auto-exposure)
  double exposure_gain_max = 1.0;  ///< highest exposure gain of the camera (1 without auto-exposure)
  int relocalizations = 0;      ///< stop / relocalize / replan cycles
  double mean_frame_ms = 0.0;   ///< navigator step time, mean over the frames (ms)
  double max_frame_ms = 0.0;    ///< navigator step time, max (ms)
  std::vector<float> frame_ms;  ///< every step time, in order (ms)
  double wall_time_s = 0.0;     ///< processing time of the trial (s)
  /// Marks a trial that did not run: `ran` false, `error` = `what`,
  /// failure_reason "error", stop_reason "none".
  void markError(const std::string& what);
};

/// Per-frame callback of runTrial() (may be empty): the report of each navigator step.
using TrialFrameCallback = std::function<void(const NavigationStepReport&)>;

/// Runs one trial to its end and judges it. Never throws for a run-time failure
/// of the mission (it is in the result); throws InputError on bad inputs.
TrialResult runTrial(const TrialInputs& inputs, const TrialsOptions& options, const TrialDraw& draw,
                     const TrialFrameCallback& on_frame = {});

/// Progress callback of runTrials(): a finished trial, and how many have finished
/// out of how many. Called from the worker threads, one call at a time.
using TrialProgressCallback = std::function<void(const TrialResult&, int finished, int total)>;

/// The trial indices a run holds: all of [0, options.trials), or `options.only`,
/// ascending, without repeats.
std::vector<int> selectedTrials(const TrialsOptions& options);

/// Runs `run_one(i)` for i in [0, count) on `jobs` threads and returns the
/// results in that order; `progress` after each, one call at a time (a
/// throwing progress display is ignored). `run_one` must not throw.
std::vector<TrialResult> runTrialsInParallel(std::size_t count, int jobs,
                                             const std::function<TrialResult(std::size_t)>& run_one,
                                             const TrialProgressCallback& progress = {});

/// Draws every trial (in the calling thread, before running any), then runs them
/// on `options.jobs` threads. Returns the results in index order. Throws
/// InputError on bad options or inputs (before any trial runs).
std::vector<TrialResult> runTrials(const TrialInputs& inputs, const TrialsOptions& options,
                                   const TrialProgressCallback& progress = {});

}  // namespace vmnav
