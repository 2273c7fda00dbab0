#include "vmnav/control/bearing_law.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void BearingControllerOptions::validate() const {
  internal::OptionErrors e("bearing controller options");
  e.require(std::isfinite(gain) && gain > 0, "gain", gain, "> 0 1/s");
  e.throwIfAny();
}

BearingLaw::BearingLaw(const ChainedFormControllerOptions& control, const BearingControllerOptions& options)
    : controller_(control), options_(options) {
  options_.validate();
}

ControlOutput BearingLaw::steer(const SteeringInput& input) {
  PlanarState pseudo;
  pseudo.s = -std::max(input.remaining, 0.0);
  ControlOutput out = controller_.compute(pseudo, input.final_target, input.dt);
  if (input.final_target && input.remaining <= controller_.options().stop_tolerance) {
    controller_.reset();
    out = ControlOutput{};
    out.stopped = true;
    out.goal_reached = true;
    out.reason = "goal reached (odometry)";
    return out;
  }
  const double max_omega = controller_.options().max_omega;
  out.command.omega = input.bearing_ok ? std::clamp(options_.gain * input.bearing, -max_omega, max_omega) : 0.0;
  out.saturated = input.bearing_ok && std::abs(options_.gain * input.bearing) > max_omega;
  return out;
}

}  // namespace vmnav
