#pragma once
/// @file
/// The chained-form path-following law of the paper (eq. 4), docs/design.md §2.4.

#include <string>

#include "vmnav/core/velocity_command.h"
#include "vmnav/geometry/planar_state.h"

namespace vmnav {

/// Options of ChainedFormController.
struct ChainedFormControllerOptions {
  double convergence_distance = 1.0;  ///< L (m): Kp = 1/L^2, Kd = 2/L (critical damping)
  double speed = 0.2;                 ///< nominal longitudinal speed V (m/s)
  double max_omega = 0.6;             ///< |omega| saturation (rad/s)
  double max_accel = 0.5;             ///< speed change limit (m/s^2)
  double decel_distance = 0.6;        ///< start slowing this far before the final key image (m)
  double min_speed = 0.02;            ///< slowest approach speed before stopping (m/s)
  double stop_tolerance = 0.005;      ///< stop when the final key image is within this along s (m)
  double reverse_speed = 0.1;         ///< top speed backwards, computeReverse() (m/s)
  /// Throws InputError naming every bad field.
  void validate() const;
};

/// Result of ChainedFormController::compute().
struct ControlOutput {
  VelocityCommand command;  ///< always finite and within the limits
  bool stopped = false;     ///< the command is a stop (V = 0, omega = 0)
  bool goal_reached = false;///< the final key image has been reached
  bool saturated = false;   ///< |omega| was clipped
  std::string reason;       ///< why stopped (e.g. "non-finite state")
};

/// Law (4): `omega = -V cos^3(theta) Kp y - |V cos^3(theta)| Kd tan(theta)`, with
/// the state measured relative to the target key image. With `final_target`, the
/// speed follows a profile that slows into the key image and stops on it.
///
/// - Speed: `speed`, or on the final target within `decel_distance` the constant
///   deceleration profile profileSpeed() down to `min_speed`; then the change of
///   speed per call is limited to `max_accel * dt` (the robot starts from rest
///   after construction or reset()).
/// - Stop: on the final target when `s >= -stop_tolerance` (from `min_speed`, at
///   once) with `goal_reached`; on a non-finite state or a negative or non-finite
///   `dt`, with `reason`. A stop resets the speed memory.
/// - Beyond |theta| > 80 deg, where the chained form is singular, the robot turns
///   back toward the line at `max_omega`.
/// - `|omega| <= max_omega` always (`saturated` when clipped).
class ChainedFormController {
 public:
  /// Validates `options` (throws InputError).
  explicit ChainedFormController(const ChainedFormControllerOptions& options = {});
  /// @param state        robot state in the target key frame (s < 0 before it)
  /// @param final_target the target is the last key image of the route
  /// @param dt           time since the previous call (s), for the acceleration limit
  /// @param curvature    curvature of the reference path at the robot (1/m, left
  ///                     positive), `state` then being relative to the path (s
  ///                     along it, y the distance to it, theta the heading error):
  ///                     adds the feedforward `v c cos(theta) / (1 - c y)` of path
  ///                     following. 0: the straight line Γ through the key pose (paper).
  ControlOutput compute(const PlanarState& state, bool final_target, double dt, double curvature = 0.0);
  /// Law (4) driving backwards onto a pose behind the robot (a retreat before a
  /// new approach of the goal): `state` is in that pose's frame, with s > 0 while
  /// the pose is behind. The speed is `-min(reverse_speed, profileSpeed(s))`; the
  /// same law then also regulates y and theta to 0 (with V < 0 the damping term
  /// keeps its sign, Kd |V|). Stops with `goal_reached` when s <= stop_tolerance.
  /// `curvature` as in compute() (the reference path followed backwards).
  ControlOutput computeReverse(const PlanarState& state, double dt, double curvature = 0.0);
  /// Resets the speed memory (after a stop).
  void reset();
  /// Changes L (m, finite and > 0; InputError otherwise) and with it Kp = 1/L^2
  /// and Kd = 2/L, keeping the speed memory (no stop: e.g. a tighter law on the
  /// last key image of a route).
  void setConvergenceDistance(double convergence_distance);
  /// Speed (m/s) of the approach profile at `distance_to_go` (m) from the final
  /// key image: `speed` beyond `decel_distance`, then constant deceleration to
  /// `min_speed` at `stop_tolerance` from it, where the robot stops.
  double profileSpeed(double distance_to_go) const;
  /// Speed of the previous command (m/s).
  double lastSpeed() const { return last_v_; }
  /// The options in use.
  const ChainedFormControllerOptions& options() const { return options_; }
  double kp() const { return kp_; }  ///< (1/m^2)
  double kd() const { return kd_; }  ///< (1/m)

 private:
  /// Law (4) plus the curvature feedforward at signed speed `v`.
  ControlOutput steer(const PlanarState& state, double v, double curvature);
  /// A stop (resets the speed memory).
  ControlOutput stopOutput(const std::string& why, bool reached);
  /// Why the inputs cannot be used (empty: they can).
  static std::string badInput(const PlanarState& state, double dt, double curvature);
  ChainedFormControllerOptions options_;
  double kp_ = 1.0, kd_ = 2.0;
  double last_v_ = 0.0;
};

}  // namespace vmnav
