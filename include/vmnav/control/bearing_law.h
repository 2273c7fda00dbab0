#pragma once
/// @file
/// The bearing-only baseline (docs/design.md §2.4): omega from the median
/// bearing offset of the matched features, progress from the wheels, as
/// teach-and-repeat systems without a metric state do.

#include "vmnav/control/chained_form_controller.h"
#include "vmnav/control/steering_law.h"

namespace vmnav {

/// Options of BearingLaw.
struct BearingControllerOptions {
  double gain = 1.0;  ///< omega per radian of median bearing offset (1/s)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// omega = gain * bearing (clipped to max_omega; 0 without a bearing); the speed
/// profile of law (4) on the odometric distance to go; on the final target a
/// stop with `goal_reached` within stop_tolerance of it.
class BearingLaw : public SteeringLaw {
 public:
  /// Validates both option sets (InputError).
  BearingLaw(const ChainedFormControllerOptions& control, const BearingControllerOptions& options);
  ControlOutput steer(const SteeringInput& input) override;
  void reset() override { controller_.reset(); }
  ProgressSource progress() const override { return ProgressSource::kOdometric; }
  std::string name() const override { return "bearing"; }

 private:
  ChainedFormController controller_;
  BearingControllerOptions options_;
};

}  // namespace vmnav
