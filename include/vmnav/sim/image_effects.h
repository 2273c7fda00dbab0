#pragma once
/// @file
/// Sensor and environment effects applied to simulated images.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vmnav {

/// A box that enters the camera's view (a person, a door...): it slides from
/// `rP_out` to `rP_in` during `[t_start, t_start + slide_time]`, stays at `rP_in`,
/// and slides back out during `[t_end - slide_time, t_end]`. Positions are in
/// the robot frame (x forward, y left, z up), so it stays in view while the
/// robot moves. Only rendered, never in the physics.
struct Occluder {
  double t_start = 0.0;     ///< (s)
  double t_end = 0.0;       ///< (s), > t_start
  double slide_time = 0.5;  ///< (s)
  Eigen::Vector3d rP_in{0.8, 0.0, 0.35};   ///< box centre when occluding (m)
  Eigen::Vector3d rP_out{0.8, 1.5, 0.35};  ///< box centre when out of view (m)
  Eigen::Vector3d size{0.4, 0.4, 0.7};     ///< extents (m)
  double gray = 90.0;       ///< colour, 0-255
};

/// Image effects. All random draws come from the simulator's seed, so the same
/// seed gives the same images.
struct ImageEffects {
  double noise_sigma = 0.0;   ///< Gaussian pixel noise std (gray levels)
  double gain = 1.0;          ///< global exposure gain (dimensionless)
  double bias = 0.0;          ///< added after the gain (gray levels)
  double gain_jitter = 0.0;   ///< per-frame relative gain std (dimensionless)
  double gain_wave_amplitude = 0.0;  ///< slow relative gain oscillation (dimensionless)
  double gain_wave_period = 20.0;    ///< period of that oscillation (s)
  /// Relative std of a per-surface brightness factor, drawn once from the seed
  /// (the lighting differs between runs with different seeds).
  double surface_gain_sigma = 0.0;
  double exposure_time = 0.0;  ///< motion blur: the image integrates this long before its time (s)
  int blur_samples = 4;        ///< poses averaged over the exposure (when exposure_time > 0)
  double drop_probability = 0.0;  ///< probability that a frame is dropped (empty image)
  std::vector<Occluder> occluders;  ///< occluding blobs drawn over the image
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

}  // namespace vmnav
