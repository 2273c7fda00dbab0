#include "vmnav/control/chained_form_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {
namespace {

/// Beyond this |theta| (rad) the chained form is not used (it is singular at
/// pi/2): the robot turns back toward the line at full rate.
constexpr double kMaxChainedHeading = 80.0 * 3.14159265358979323846 / 180.0;

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void ChainedFormControllerOptions::validate() const {
  internal::OptionErrors e("ChainedFormControllerOptions");
  e.require(finite(convergence_distance) && convergence_distance > 0.0, "convergence_distance", convergence_distance,
            "finite and > 0 m");
  e.require(finite(speed) && speed > 0.0, "speed", speed, "finite and > 0 m/s");
  e.require(finite(max_omega) && max_omega > 0.0, "max_omega", max_omega, "finite and > 0 rad/s");
  e.require(finite(max_accel) && max_accel > 0.0, "max_accel", max_accel, "finite and > 0 m/s^2");
  e.require(finite(decel_distance) && decel_distance >= 0.0, "decel_distance", decel_distance, "finite and >= 0 m");
  e.require(finite(min_speed) && min_speed > 0.0 && !(finite(speed) && min_speed > speed), "min_speed", min_speed,
            "finite, > 0 and <= speed m/s");
  e.require(finite(stop_tolerance) && stop_tolerance >= 0.0, "stop_tolerance", stop_tolerance, "finite and >= 0 m");
  e.require(finite(reverse_speed) && reverse_speed > 0.0, "reverse_speed", reverse_speed, "finite and > 0 m/s");
  e.throwIfAny();
}

ChainedFormController::ChainedFormController(const ChainedFormControllerOptions& options) : options_(options) {
  options_.validate();
  setConvergenceDistance(options_.convergence_distance);
}

void ChainedFormController::setConvergenceDistance(double convergence_distance) {
  if (!std::isfinite(convergence_distance) || convergence_distance <= 0.0)
    throw InputError("ChainedFormController: field 'convergence_distance' must be finite and > 0 m, got " +
                     formatValue(convergence_distance));
  options_.convergence_distance = convergence_distance;
  kp_ = 1.0 / (convergence_distance * convergence_distance);
  kd_ = 2.0 / convergence_distance;
}

void ChainedFormController::reset() { last_v_ = 0.0; }

double ChainedFormController::profileSpeed(double distance_to_go) const {
  const ChainedFormControllerOptions& o = options_;
  if (distance_to_go >= o.decel_distance || o.decel_distance <= o.stop_tolerance) return o.speed;
  // Constant deceleration from `speed` at decel_distance to `min_speed` where the
  // robot stops (stop_tolerance before the key image).
  const double f = std::max(0.0, distance_to_go - o.stop_tolerance) / (o.decel_distance - o.stop_tolerance);
  return std::sqrt(o.min_speed * o.min_speed + (o.speed * o.speed - o.min_speed * o.min_speed) * f);
}

ControlOutput ChainedFormController::stopOutput(const std::string& why, bool reached) {
  ControlOutput out;
  out.stopped = true;
  out.goal_reached = reached;
  out.reason = why;
  last_v_ = 0.0;
  return out;
}

std::string ChainedFormController::badInput(const PlanarState& state, double dt, double curvature) {
  if (!finite(state.s) || !finite(state.y) || !finite(state.theta)) return "non-finite state";
  if (!finite(dt) || dt < 0.0) return "invalid time step dt = " + formatValue(dt) + " s";
  if (!finite(curvature)) return "non-finite curvature";
  return {};
}

ControlOutput ChainedFormController::compute(const PlanarState& state, bool final_target, double dt,
                                             double curvature) {
  if (const std::string bad = badInput(state, dt, curvature); !bad.empty()) return stopOutput(bad, false);
  const ChainedFormControllerOptions& o = options_;
  double v_des = o.speed;
  if (final_target) {
    if (state.s >= -o.stop_tolerance) return stopOutput("goal reached", true);
    v_des = profileSpeed(-state.s);
  }
  // Acceleration limit.
  const double dv = o.max_accel * dt;
  const double v = std::clamp(v_des, std::max(0.0, last_v_ - dv), last_v_ + dv);
  return steer(state, v, curvature);
}

ControlOutput ChainedFormController::computeReverse(const PlanarState& state, double dt, double curvature) {
  if (const std::string bad = badInput(state, dt, curvature); !bad.empty()) return stopOutput(bad, false);
  const ChainedFormControllerOptions& o = options_;
  if (state.s <= o.stop_tolerance) return stopOutput("retreat pose reached", true);
  const double v_des = -std::min(o.reverse_speed, profileSpeed(state.s));
  const double dv = o.max_accel * dt;
  const double v = std::clamp(v_des, last_v_ - dv, std::min(0.0, last_v_ + dv));
  return steer(state, v, curvature);
}

ControlOutput ChainedFormController::steer(const PlanarState& state, double v, double curvature) {
  ControlOutput out;
  const ChainedFormControllerOptions& o = options_;
  // Law (4), with |v cos^3| tan(theta) written as |v| cos^2 sin sign(cos) to stay
  // finite for every theta.
  const double th = wrapAngle(state.theta);
  double omega;
  if (std::abs(th) <= kMaxChainedHeading) {
    const double c = std::cos(th), sn = std::sin(th);
    omega = -v * c * c * c * kp_ * state.y - std::abs(v) * kd_ * sn * c * std::abs(c);
  } else {
    omega = th > 0.0 ? -o.max_omega : o.max_omega;
  }
  if (curvature != 0.0) {
    // Path-following feedforward: the rotation rate that keeps the robot on the curve.
    const double denom = std::max(0.2, 1.0 - curvature * state.y);
    omega += v * curvature * std::cos(th) / denom;
  }
  if (std::isnan(omega)) return stopOutput("non-finite command", false);  // only with absurd |y|
  if (std::abs(omega) > o.max_omega) {
    omega = std::copysign(o.max_omega, omega);
    out.saturated = true;
  }
  out.command.v = v;
  out.command.omega = omega;
  last_v_ = v;
  return out;
}

}  // namespace vmnav
