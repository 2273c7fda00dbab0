#pragma once
/// @file
/// Law (4) regulating onto the taught arc into the target, with the
/// path-following feedforward (docs/design.md §2.4, departure `taught_arc`), and
/// law (4) backwards onto a pose behind the robot (the retreat of the goal check).

#include "vmnav/control/chained_form_law.h"

namespace vmnav {

/// The state relative to the circle of curvature `curvature` (1/m, left
/// positive) that ends at the key pose tangent to its axis: s = minus the arc
/// length to the key, y = signed distance to the circle (left positive), theta
/// = heading error to its tangent. `curvature` = 0: `state` itself (the straight
/// line through the key).
PlanarState relativeToArc(const PlanarState& state, double curvature);

/// In turns the robot follows the taught turn instead of cutting it and arrives
/// aligned: law (4) on relativeToArc() plus the feedforward `v c cos(theta) /
/// (1 - c y)`. With zero curvature it is ChainedFormLaw.
class TaughtArcLaw : public ChainedFormLaw {
 public:
  using ChainedFormLaw::ChainedFormLaw;
  ControlOutput steer(const SteeringInput& input) override;
  std::string name() const override { return "taught_arc"; }
};

/// Law (4) driving backwards onto the pose `distance` before the target key pose
/// along the taught reference (ChainedFormController::computeReverse): the
/// target stays in view. `goal_reached` when that pose is reached.
class RetreatLaw : public ChainedFormLaw {
 public:
  /// `distance` (m, > 0) before the key pose; InputError otherwise.
  RetreatLaw(const ChainedFormControllerOptions& options, double distance);
  ControlOutput steer(const SteeringInput& input) override;
  std::string name() const override { return "retreat"; }

 private:
  double distance_;
};

}  // namespace vmnav
