#include "vmnav/sim/scripted_driver.h"

#include "core/option_errors_internal.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vmnav/core/error.h"

namespace vmnav {

void ScriptedDriver::Options::validate() const {
  internal::OptionErrors e("ScriptedDriver::Options");
  auto check = [&](const char* name, double v, bool ok, const char* requirement) {
    e.require(ok && std::isfinite(v), name, v, requirement);
  };
  check("speed", speed, speed > 0 && speed <= 2, "in (0, 2] m/s");
  check("max_curvature", max_curvature, max_curvature > 0, "> 0 1/m");
  check("max_accel", max_accel, max_accel > 0, "> 0 m/s^2");
  check("lookahead", lookahead, lookahead >= 0 && lookahead <= 2, "in [0, 2] m");
  check("lateral_gain", lateral_gain, lateral_gain >= 0, ">= 0");
  check("heading_gain", heading_gain, heading_gain >= 0, ">= 0");
  check("stop_distance", stop_distance, stop_distance >= 0, ">= 0 m");
  check("min_speed", min_speed, min_speed > 0 && min_speed <= speed, "in (0, speed] m/s");
  check("end_tolerance", end_tolerance, end_tolerance > 0, "> 0 m");
  check("steering_noise", steering_noise, steering_noise >= 0, ">= 0");
  check("noise_time_constant", noise_time_constant, noise_time_constant > 0, "> 0 s");
  check("sample_spacing", sample_spacing, sample_spacing > 0 && sample_spacing <= 0.2, "in (0, 0.2] m");
  e.throwIfAny();
}

ScriptedDriver::ScriptedDriver(const TaughtPath& path) : ScriptedDriver(path, Options()) {}

ScriptedDriver::ScriptedDriver(const TaughtPath& path, const Options& options)
    : path_(path), options_(options), rng_(options.seed) {
  options_.validate();
  ref_ = samplePath(path_, options_.sample_spacing);
  speed_ = path_.speed > 0 ? path_.speed : options_.speed;
}

Pose2D ScriptedDriver::startPose() const { return pathStartPose(path_); }

std::size_t ScriptedDriver::closest(const Pose2D& wPr, std::size_t from) const {
  const Eigen::Vector2d p(wPr.x, wPr.y);
  // Search a window around the previous match, mostly forward, so that a path
  // crossing itself is never confused.
  const std::size_t window = static_cast<std::size_t>(std::ceil(1.0 / options_.sample_spacing));
  const std::size_t lo = from > 20 ? from - 20 : 0;
  const std::size_t hi = std::min(ref_.size(), from + window);
  std::size_t best = from;
  double best_d = 1e300;
  for (std::size_t i = lo; i < hi; ++i) {
    const double d = (ref_[i].p - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

double ScriptedDriver::lateralError(const Pose2D& wPr) const {
  const PathSample& r = ref_[closest(wPr, index_)];
  const Eigen::Vector2d n(-std::sin(r.heading), std::cos(r.heading));
  return (Eigen::Vector2d(wPr.x, wPr.y) - r.p).dot(n);
}

VelocityCommand ScriptedDriver::command(const Pose2D& wPr) {
  auto_t_ += 1.0 / 30.0;
  return command(wPr, auto_t_);
}

VelocityCommand ScriptedDriver::command(const Pose2D& wPr, double t) {
  const double dt = last_t_ < 0 ? 0.0 : std::max(0.0, t - last_t_);
  last_t_ = t;
  index_ = closest(wPr, index_);
  const PathSample& r = ref_[index_];
  const Eigen::Vector2d p(wPr.x, wPr.y);
  const Eigen::Vector2d tangent(std::cos(r.heading), std::sin(r.heading));
  const Eigen::Vector2d normal(-tangent.y(), tangent.x());
  s_ = r.s + (p - r.p).dot(tangent);
  const double y = (p - r.p).dot(normal);
  const double theta = simWrapAngle(wPr.yaw - r.heading);
  const double remaining = ref_.back().s - s_;

  if (stopped_ || remaining <= options_.end_tolerance) {
    stopped_ = true;
    last_v_ = 0.0;
    return {0.0, 0.0};
  }
  // Speed: nominal, slowing (constant deceleration) into the end.
  double v = speed_;
  if (options_.stop_distance > 0 && remaining < options_.stop_distance)
    v = std::max(options_.min_speed, speed_ * std::sqrt(remaining / options_.stop_distance));
  if (dt > 0) v = std::min(v, last_v_ + options_.max_accel * dt);
  else if (last_v_ == 0.0) v = std::min(v, options_.max_accel / 30.0);
  v = std::max(0.0, v);
  last_v_ = v;
  // Curvature: feed-forward plus feedback (critically damped for the default gains).
  if (options_.steering_noise > 0 && dt > 0) {
    const double a = std::exp(-dt / options_.noise_time_constant);
    std::normal_distribution<double> n01(0.0, 1.0);
    noise_ = a * noise_ + options_.steering_noise * std::sqrt(1 - a * a) * n01(rng_);
  }
  std::size_t ahead = index_;
  while (ahead + 1 < ref_.size() && ref_[ahead].s < r.s + options_.lookahead) ++ahead;
  const double kappa_ref = ref_[ahead].curvature;
  double kappa = kappa_ref * std::cos(theta) / std::max(0.2, 1.0 - kappa_ref * y) -
                 options_.lateral_gain * y - options_.heading_gain * std::sin(theta) + noise_;
  kappa = std::clamp(kappa, -options_.max_curvature, options_.max_curvature);
  return {v, v * kappa};
}

bool ScriptedDriver::finished(const Pose2D& /*wPr*/) const {
  // Only once command() has returned the final stop, so that a loop
  // `while (!finished) send(command())` always leaves the robot stopped.
  return stopped_;
}

}  // namespace vmnav
