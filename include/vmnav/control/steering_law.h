#pragma once
/// @file
/// The interface of the steering laws (docs/design.md §2.4): from what the
/// navigator knows of the robot relative to its target to a velocity command.
/// A new law is one new class behind this interface.

#include <string>

#include "vmnav/control/chained_form_controller.h"
#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// Where a law takes the progress along the route from.
enum class ProgressSource {
  kVisual,     ///< the state s estimated from the images (the method)
  kOdometric,  ///< the wheels' distance since the previous key image (teach-and-repeat baselines)
};

/// What a steering law sees in one frame.
struct SteeringInput {
  /// The robot in the target key frame (m, m, rad; s < 0 before it): a visual
  /// estimate or the odometric prediction.
  PlanarState state;
  bool final_target = false;  ///< the target is the last key image of the route
  double dt = 0.0;            ///< since the previous command (s), for the acceleration limit
  /// Curvature of the taught arc into the target (1/m, left positive; 0: straight).
  double curvature = 0.0;
  /// L of law (4) for this target (m); 0: the law's own option.
  double convergence_distance = 0.0;
  /// Median azimuth offset of the matched features, current minus key, about z_r (rad).
  double bearing = 0.0;
  bool bearing_ok = false;  ///< `bearing` was measured this frame
  /// The wheels' distance still to go to the target (m), for odometric progress.
  double remaining = 0.0;
};

/// A steering law. Stateful (speed memory), reset after a stop.
class SteeringLaw {
 public:
  virtual ~SteeringLaw() = default;
  /// The command for this frame; `goal_reached` when the law's own stop
  /// condition on the final target (or on its own reference pose) holds.
  virtual ControlOutput steer(const SteeringInput& input) = 0;
  /// Forgets the speed memory (the robot is at rest).
  virtual void reset() = 0;
  /// Where the law takes the progress from.
  virtual ProgressSource progress() const { return ProgressSource::kVisual; }
  /// A short name for logs ("chained", "taught_arc", ...).
  virtual std::string name() const = 0;
};

}  // namespace vmnav
