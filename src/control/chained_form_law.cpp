#include "vmnav/control/chained_form_law.h"

namespace vmnav {

ChainedFormLaw::ChainedFormLaw(const ChainedFormControllerOptions& options) : controller_(options) {}

void ChainedFormLaw::applyConvergence(const SteeringInput& input) {
  if (input.convergence_distance > 0 && input.convergence_distance != controller_.options().convergence_distance)
    controller_.setConvergenceDistance(input.convergence_distance);
}

ControlOutput ChainedFormLaw::steer(const SteeringInput& input) {
  applyConvergence(input);
  return controller_.compute(input.state, input.final_target, input.dt);
}

}  // namespace vmnav
