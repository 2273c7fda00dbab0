#pragma once
/// @file
/// The scripted "human driver" of the teaching stage.

#include <cstdint>
#include <random>
#include <vector>

#include "vmnav/core/velocity_command.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/pose2d.h"

namespace vmnav {

/// Drives a TaughtPath forward only with bounded curvature (paper Hypothesis 1),
/// like a careful human with a joystick: curvature feed-forward along the rounded
/// path plus feedback on the lateral and heading errors, optional human-like
/// steering noise, smooth start and stop on the last waypoint. It may use the
/// ground-truth pose (it stands for the human).
class ScriptedDriver {
 public:
  /// Options of ScriptedDriver.
  struct Options {
    double speed = 0.2;          ///< speed when the path sets none (m/s)
    double max_curvature = 2.0;  ///< |omega / V| bound (1/m)
    double max_accel = 0.3;      ///< speed change limit (m/s^2)
    double lookahead = 0.0;      ///< the curvature feed-forward is read this far ahead along the path (m)
    double lateral_gain = 4.0;   ///< feedback on the lateral error (1/m^2)
    double heading_gain = 4.0;   ///< feedback on the heading error (1/m)
    double stop_distance = 0.5;  ///< slow down over this distance before the end (m)
    double min_speed = 0.03;     ///< slowest speed while approaching the end (m/s)
    double end_tolerance = 0.005;///< finished within this distance of the end (m)
    double steering_noise = 0.0; ///< human-like curvature noise std (1/m), low-pass filtered
    double noise_time_constant = 1.0;  ///< time constant of that noise (s)
    std::uint64_t seed = 1;      ///< noise seed
    double sample_spacing = 0.01;///< spacing of the reference samples (m)
    /// Throws InputError naming every bad field and value.
    void validate() const;
  };

  /// Drives `path` with the default options.
  explicit ScriptedDriver(const TaughtPath& path);
  /// Drives `path` with these options.
  ScriptedDriver(const TaughtPath& path, const Options& options);

  /// The command for the robot at ground-truth pose `wPr` at time `t` (s, used for
  /// the acceleration limit and the noise). Always finite, `v >= 0`.
  VelocityCommand command(const Pose2D& wPr, double t);
  /// Same, with time advancing by the nominal 1/30 s per call.
  VelocityCommand command(const Pose2D& wPr);
  /// True once the robot has reached the end of the path and command() has returned
  /// the final stop (so a loop `while (!finished(p)) send(command(p))` ends stopped).
  bool finished(const Pose2D& wPr) const;

  /// Signed lateral distance of `wPr` from the reference curve, positive to the left (m).
  double lateralError(const Pose2D& wPr) const;
  /// Arc length of the closest point of the reference (m), searched forward
  /// from the previous one.
  double progress() const { return s_; }
  /// The path's reference samples.
  const std::vector<PathSample>& reference() const { return ref_; }
  /// The start pose of the path.
  Pose2D startPose() const;
  /// The options in use.
  const Options& options() const { return options_; }

 private:
  std::size_t closest(const Pose2D& wPr, std::size_t from) const;

  TaughtPath path_;
  Options options_;
  std::vector<PathSample> ref_;
  std::size_t index_ = 0;
  double s_ = 0.0;
  double speed_ = 0.2;
  double last_v_ = 0.0;
  double last_t_ = -1.0;
  double auto_t_ = 0.0;
  double noise_ = 0.0;
  bool stopped_ = false;
  std::mt19937_64 rng_;
};

}  // namespace vmnav
