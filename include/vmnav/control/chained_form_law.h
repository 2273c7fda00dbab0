#pragma once
/// @file
/// Law (4) of the paper on the straight line Γ through the target key pose
/// (docs/design.md §2.4), behind the SteeringLaw interface.

#include "vmnav/control/chained_form_controller.h"
#include "vmnav/control/steering_law.h"

namespace vmnav {

/// Law (4) on the state relative to the straight line through the key pose,
/// with the controller's speed profile on the final target. Ignores the
/// curvature of the input.
class ChainedFormLaw : public SteeringLaw {
 public:
  /// Validates `options` (InputError).
  explicit ChainedFormLaw(const ChainedFormControllerOptions& options = {});
  ControlOutput steer(const SteeringInput& input) override;
  void reset() override { controller_.reset(); }
  std::string name() const override { return "chained"; }
  /// The controller (gains, options).
  const ChainedFormController& controller() const { return controller_; }

 protected:
  /// Applies input.convergence_distance (when set) to the controller.
  void applyConvergence(const SteeringInput& input);
  ChainedFormController controller_;  ///< law (4)
};

}  // namespace vmnav
