#pragma once
// Private: the ODE model of the robot in a World (fixed step).

#include <memory>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/robot_options.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace sim_internal {

/// A differential-drive robot (chassis, two hinged motorized wheels, ball
/// caster) on a ground plane among the World's walls and boxes (static geoms).
class RobotPhysics {
 public:
  RobotPhysics(const World& world, const RobotOptions& robot, double step);
  ~RobotPhysics();
  RobotPhysics(const RobotPhysics&) = delete;
  RobotPhysics& operator=(const RobotPhysics&) = delete;

  /// Rebuilds the robot at rest at `wPr` (hinge angles restart from 0).
  void reset(const Pose2D& wPr);
  /// Target wheel speeds of the velocity motors (rad/s, positive forward).
  void setWheelSpeeds(double left, double right);
  /// One fixed step: collisions, contacts, integration.
  void step();

  /// Ground truth of the robot frame (origin on the floor under the axle midpoint).
  vpHomogeneousMatrix wMr() const;
  /// Forward speed along x_r (m/s).
  double forwardSpeed() const;
  /// Cumulated (unwrapped) hinge angles since reset (rad).
  double leftWheelAngle() const { return left_angle_; }
  double rightWheelAngle() const { return right_angle_; }
  /// True when a robot geom touched a wall or box during the last step.
  bool touchedObstacle() const { return touched_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double left_angle_ = 0.0, right_angle_ = 0.0;
  bool touched_ = false;
  friend struct PhysicsAccess;
};

}  // namespace sim_internal
}  // namespace vmnav
