#pragma once
/// @file
/// The closed-loop simulator: ODE physics of the robot in a World, and its camera
/// rendered by OSMesa with image effects.

#include <cstdint>
#include <memory>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/velocity_command.h"
#include "vmnav/robot/drive.h"
#include "vmnav/sim/image_effects.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/robot_options.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// A differential-drive robot in a World, simulated with ODE at a fixed step,
/// carrying a camera rig. Deterministic: the same world, options (seed) and
/// sequence of calls give bit-identical poses and images.
///
/// Typical loop (what SimImageSource and SimDrive do):
/// `sim.setCommand(cmd); sim.advance(1.0 / 30); cv::Mat img = sim.renderGray();`
class Simulator {
 public:
  /// Options of the simulator.
  struct Options {
    double physics_step = 0.001;  ///< fixed ODE step (s)
    double camera_rate = 30.0;    ///< frame rate used by SimImageSource (Hz)
    std::uint64_t seed = 1;       ///< seeds every random effect
    ImageEffects effects;         ///< noise, exposure, blur, drops, occluders, sensor model
    RobotOptions robot;           ///< robot geometry, motors, friction, odometry errors
    /// Rendering options; its `surface_gain_sigma` is replaced by
    /// `effects.surface_gain_sigma` and its `appearance_seed` is derived from `seed`.
    RendererOptions renderer;
    /// Throws InputError naming every bad field and value.
    void validate() const;
  };

  /// Builds the physics world and the renderer; the robot starts at `world.spawn`.
  /// Throws InputError on bad options or world.
  Simulator(const World& world, const CameraRig& rig, const Options& options);
  /// Same with default options.
  Simulator(const World& world, const CameraRig& rig);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Puts the robot at rest at `wPr`, time and odometry to zero, command to
  /// zero, collision flag and frame counter cleared, auto-exposure restarted
  /// (its next frame is a converged start).
  void reset(const Pose2D& wPr);
  /// Sets the command held until the next call (clipped to the robot's limits;
  /// non-finite values are treated as 0).
  void setCommand(const VelocityCommand& command);
  /// The command in effect (after clipping).
  VelocityCommand command() const;
  /// Advances the physics by `dt` (s), rounded to whole physics steps
  /// (time accumulates exactly in steps).
  void advance(double dt);
  /// Simulated time since reset (s).
  double time() const;

  /// Camera image at the current time with every image effect, 8-bit gray;
  /// empty when the frame is dropped. Each call counts as one frame (the frame
  /// number seeds the noise and the drop draw).
  cv::Mat renderGray();
  /// Colour (BGR) image at the current time with the same effects (gain, noise on
  /// every channel, blur, occluders, but never dropped); counts as one frame.
  cv::Mat renderRgb();
  /// Number of frames rendered since reset.
  int frameCount() const;
  /// The exposure gain of the last frame rendered (dimensionless): the
  /// auto-exposure's when it is enabled, else 1 (also before the first frame).
  double exposureGain() const;

  /// Ground truth: robot frame in the world (m, rad).
  vpHomogeneousMatrix wMr() const;
  /// Ground truth: camera frame in the world, `wMr * rMc`.
  vpHomogeneousMatrix wMc() const;
  /// Ground truth planar pose of the robot.
  Pose2D groundTruthPose() const;
  /// Wheel odometry integrated from the wheel joint angles (starts at 0 at reset,
  /// in the robot's reset frame; drifts with slip and the configured errors).
  Odometry odometry() const;
  /// True when the robot has touched a wall or box since reset.
  bool collided() const;
  /// Forward speed of the robot along x_r, from the ground truth (m/s).
  double groundTruthSpeed() const;

  /// The world being simulated.
  const World& world() const;
  /// The robot's camera and its mounting.
  const CameraRig& rig() const;
  /// The options in use.
  const Options& options() const;
  /// The renderer (for views from arbitrary poses, without effects).
  Renderer& renderer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
