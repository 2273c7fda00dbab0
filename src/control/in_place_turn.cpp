#include "vmnav/control/in_place_turn.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void InPlaceTurnOptions::validate() const {
  internal::OptionErrors e("in-place turn options");
  e.require(std::isfinite(tolerance) && tolerance >= 0 && tolerance < 0.5, "tolerance", tolerance,
            "in [0, 0.5) rad, 0: no turn");
  e.require(std::isfinite(gain) && gain > 0, "gain", gain, "> 0 1/s");
  e.require(std::isfinite(max_omega) && max_omega > 0, "max_omega", max_omega, "> 0 rad/s");
  e.require(std::isfinite(min_omega) && min_omega >= 0 && min_omega <= max_omega, "min_omega", min_omega,
            "in [0, max_omega] rad/s");
  e.require(std::isfinite(timeout) && timeout >= 0, "timeout", timeout, ">= 0 s");
  e.throwIfAny();
}

InPlaceTurn::InPlaceTurn(const InPlaceTurnOptions& options) : options_(options) { options_.validate(); }

ControlOutput InPlaceTurn::steer(const SteeringInput& input) {
  ControlOutput out;
  const double theta = input.state.theta;
  if (!std::isfinite(theta)) {
    out.stopped = true;
    out.reason = "non-finite heading";
    return out;
  }
  out.goal_reached = std::abs(theta) <= options_.tolerance;
  const double rate = std::clamp(options_.gain * std::abs(theta), options_.min_omega, options_.max_omega);
  out.command = {0.0, theta > 0 ? -rate : rate};
  out.saturated = options_.gain * std::abs(theta) > options_.max_omega;
  return out;
}

}  // namespace vmnav
