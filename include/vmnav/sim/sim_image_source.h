#pragma once
/// @file
/// The simulator seen through the pipelines' ImageSource and Drive interfaces.

#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {

/// Camera stream of a Simulator: each next() advances the simulation by one
/// camera period (`1 / Options::camera_rate`) with the current command, then
/// renders the gray image with effects (empty image for a dropped frame).
class SimImageSource : public ImageSource {
 public:
  /// @param sim the simulator to advance and render (must outlive the source)
  /// @param duration the stream ends after this much simulated time (s); 0: never.
  explicit SimImageSource(Simulator& sim, double duration = 0.0);
  /// The next frame, or nullopt once `duration` has elapsed.
  std::optional<Frame> next() override;

 private:
  Simulator& sim_;
  double duration_;
  int index_ = 0;
};

/// Command sink and wheel odometry of a Simulator.
class SimDrive : public Drive {
 public:
  /// Drives `sim` (which must outlive it).
  explicit SimDrive(Simulator& sim) : sim_(sim) {}
  /// Sets the simulator's command (held until the next send).
  void send(const VelocityCommand& command) override;
  /// The simulator's wheel odometry.
  Odometry odometry() const override;

 private:
  Simulator& sim_;
};

}  // namespace vmnav
