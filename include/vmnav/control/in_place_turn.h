#pragma once
/// @file
/// The in-place turn onto the goal heading (docs/design.md §2.5, departure
/// `in_place_turn`): a differential-drive robot stopped on the goal key image
/// turns until the heading error is small.

#include "vmnav/control/steering_law.h"

namespace vmnav {

/// Options of InPlaceTurn.
struct InPlaceTurnOptions {
  /// Turn until |theta| is below this (rad, about 0.3 deg); 0: no in-place turn
  /// (e.g. a car-like robot).
  double tolerance = 0.005;
  double gain = 1.5;        ///< omega = -gain * theta (1/s)
  double min_omega = 0.02;  ///< slowest turn rate (rad/s), to overcome friction
  double max_omega = 0.6;   ///< fastest turn rate (rad/s)
  double timeout = 15.0;    ///< give up the turn after this long (s)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// V = 0, omega = -sign(theta) clamp(gain |theta|, min_omega, max_omega), and
/// `goal_reached` once |theta| <= tolerance. The command keeps turning (at least
/// at min_omega) even then: the caller stops on a measured heading, not on a
/// predicted one. A non-finite heading gives a stop.
class InPlaceTurn : public SteeringLaw {
 public:
  /// Validates `options` (InputError).
  explicit InPlaceTurn(const InPlaceTurnOptions& options = {});
  ControlOutput steer(const SteeringInput& input) override;
  void reset() override {}
  std::string name() const override { return "in_place_turn"; }
  /// The options in use.
  const InPlaceTurnOptions& options() const { return options_; }

 private:
  InPlaceTurnOptions options_;
};

}  // namespace vmnav
