#pragma once
/// @file
/// Sensor and environment effects applied to simulated images, and the camera's
/// sensor model: vignetting, shot and read noise, auto-exposure (docs/design.md §7.1).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"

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

/// Vignetting: a radial gain falloff computed from the camera model, 1 at the
/// principal point and decreasing away from it (see vignettingGain()).
///
/// - Perspective camera (`xi == 0`): the natural falloff `cos^4(theta)` of a
///   lens, `theta` the angle between a pixel's ray and the optical axis
///   (distortion included), i.e. `1 / (1 + |m|^2)^2` for the pixel's
///   undistorted normalized coordinates `m`.
/// - Catadioptric camera (`xi > 0`): the lens behind the mirror sees the
///   mirror's image within a field angle `rim_field_angle` at the outer rim of
///   that image; its `cos^4` falloff is `1 / (1 + (rho tan(rim_field_angle))^2)^2`,
///   `rho` the pixel's normalized radius over the rim's (the image of the rays at
///   the camera's `max_elevation`; without elevation limits, the largest circle
///   about the principal point inside the image).
///
/// The gain applied is `1 - strength * (1 - falloff)`.
struct VignettingOptions {
  bool enabled = false;   ///< apply it in the Simulator (false: no vignetting)
  /// Fraction of the natural falloff left in the image, in [0, 1]
  /// (dimensionless): 0 none (a perfect lens-shading correction), 1 the full
  /// `cos^4`. The default leaves 60 %: 0.57 in the perspective preset's corners
  /// (43.5 deg off axis), 0.74 on the catadioptric preset's rim.
  double strength = 0.6;
  /// Catadioptric cameras only: the lens's field angle at the mirror image's
  /// outer rim (rad), in (0, 1.4]; 30 deg by default.
  double rim_field_angle = 0.5235987755982988;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The vignetting gain of every pixel of `camera` (CV_32FC1, the camera's image
/// size), as documented at VignettingOptions (`options.enabled` is not read:
/// the map is the one the Simulator applies when it is set). Throws InputError
/// on bad options.
cv::Mat vignettingGain(const CentralCamera& camera, const VignettingOptions& options);

/// Signal-dependent sensor noise: photon shot noise and read noise. A pixel of
/// expected level `S` (gray levels, after the exposure gain `G` of the
/// auto-exposure, 1 without it, before clipping) gets zero-mean Gaussian noise of
/// variance
///
///     read_sigma^2 + G * S / conversion_gain
///
/// (plus `ImageEffects::noise_sigma^2` when that is set): the Poisson noise of
/// `S / G * conversion_gain` photo-electrons, amplified by `G`, approximated by
/// a Gaussian per pixel; at `G = 1`, `read_sigma^2 + S / conversion_gain`. The
/// result is clipped to [0, 255] and rounded to 8 bits. The draws come from a
/// generator seeded by the simulator's seed and the frame number alone.
struct SensorNoiseOptions {
  bool enabled = false;     ///< apply it in the Simulator (false: no shot or read noise)
  double read_sigma = 1.5;  ///< read noise std, independent of the signal (gray levels), >= 0
  /// Photo-electrons per gray level at unit exposure gain (e-/gray level), > 0.
  /// The default, 16, is a small-pixel sensor whose full well (~4000 e-) fills
  /// the 8-bit range: shot noise std 2.6 gray levels at level 110 and unit gain,
  /// 5.2 at gain 4.
  double conversion_gain = 16.0;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Auto-exposure: a first-order controller on the logarithm of the exposure
/// gain, frame to frame, that brings the mean gray level of the image's valid
/// area (the field-of-view mask) to `target`. For a frame at time `t` whose
/// metered level at unit gain is `m` (before noise and clipping), the wanted
/// gain is `G* = clamp(target / m, min_gain, max_gain)` and
///
///     log G(t) = log G(t_prev) + (1 - exp(-(t - t_prev) / time_constant)) (log G* - log G(t_prev)),
///
/// so after a change of scene brightness the remaining log-error decays as
/// `exp(-t / time_constant)` and the gain always stays in `[min_gain, max_gain]`.
/// The first frame (after construction or reset) takes `G*` directly: a
/// converged start, no transient, so that teach and navigate runs are
/// reproducible from their first frame. The gain multiplies the signal before
/// the noise: a dim room comes out brighter and noisier (SensorNoiseOptions).
struct AutoExposureOptions {
  bool enabled = false;        ///< apply it in the Simulator (false: exposure gain 1)
  double target = 110.0;       ///< mean gray level aimed at (gray levels), in (0, 255)
  double time_constant = 0.5;  ///< (s), >= 0 (0: converged on every frame)
  double min_gain = 0.25;      ///< lowest exposure gain (dimensionless), > 0
  double max_gain = 8.0;       ///< highest exposure gain (dimensionless), >= min_gain
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The auto-exposure controller of AutoExposureOptions, deterministic (a
/// function of the metered levels and frame times alone).
class AutoExposure {
 public:
  /// Validates `options` (InputError on bad values).
  explicit AutoExposure(const AutoExposureOptions& options = {});
  /// The exposure gain of a frame at `time` (s) whose mean level over the valid
  /// area at unit gain is `metered_level` (gray levels; <= 0 or non-finite asks
  /// for `max_gain`). Returns 1 when the options are not enabled. Time running
  /// backwards counts as no time elapsed.
  double update(double time, double metered_level);
  /// The gain of the last update (1 before the first).
  double gain() const { return gain_; }
  /// Forgets the past: the next update is a first frame again (converged start).
  void reset();
  /// The options in use.
  const AutoExposureOptions& options() const { return options_; }

 private:
  AutoExposureOptions options_;
  bool started_ = false;
  double last_time_ = 0.0;
  double gain_ = 1.0;
};

/// What exposeFrame() does to one frame.
struct FrameExposure {
  /// Scene brightness factor before the sensor (dimensionless): the
  /// Simulator's `ImageEffects::gain` with its wave and jitter.
  double illumination = 1.0;
  /// Camera gain (dimensionless), e.g. from AutoExposure: multiplies the signal
  /// and its shot noise.
  double exposure_gain = 1.0;
  double bias = 0.0;         ///< black level added after the gain, noise-free (gray levels)
  double noise_sigma = 0.0;  ///< extra signal-independent Gaussian noise std (gray levels), >= 0
  SensorNoiseOptions noise;  ///< shot and read noise, applied when `noise.enabled`
  /// Per-pixel gain (CV_32FC1, the image's size, e.g. vignettingGain()); empty: none.
  cv::Mat vignetting;
};

/// The level the auto-exposure meters on `image` (8-bit, 1 or 3 channels): the
/// mean of `illumination * vignetting * image` over the non-zero pixels of
/// `mask` (CV_8UC1, empty: every pixel), every channel alike (gray levels).
/// `vignetting` may be empty (gain 1).
double meteredLevel(const cv::Mat& image, const cv::Mat& vignetting, const cv::Mat& mask, double illumination);

/// The sensor on one 8-bit image (1 or 3 channels), in place: the expected level
/// `S = exposure_gain * illumination * vignetting * pixel`, then `bias`, then
/// Gaussian noise of variance `read_sigma^2 + exposure_gain * S / conversion_gain`
/// (when `noise.enabled`) `+ noise_sigma^2`, clipped to [0, 255] and rounded.
/// The noise comes from a counter-based generator keyed on (`seed`, `frame`)
/// alone: the same arguments give the same pixels. Throws InputError on bad
/// exposure values or a vignetting map of another size or type.
void exposeFrame(cv::Mat& image, const FrameExposure& exposure, std::uint64_t seed, std::uint64_t frame);

/// The camera's sensor model as a whole, for the apps' `--sensor` option.
enum class SensorModel {
  kIdeal,      ///< none of vignetting, shot and read noise, auto-exposure
  kRealistic,  ///< all three, with their options' values
};

/// "ideal" or "realistic".
std::string toString(SensorModel model);
/// Parses "ideal" or "realistic"; InputError naming `option` otherwise.
SensorModel parseSensorModel(const std::string& text, const std::string& option = "--sensor");

/// Image effects. All random draws come from the simulator's seed, so the same
/// seed gives the same images.
struct ImageEffects {
  double noise_sigma = 0.0;   ///< Gaussian pixel noise std, independent of the signal (gray levels)
  double gain = 1.0;          ///< global exposure gain: the scene's brightness (dimensionless)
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
  VignettingOptions vignetting;      ///< radial falloff (off by default)
  SensorNoiseOptions sensor_noise;   ///< shot and read noise (off by default)
  AutoExposureOptions auto_exposure; ///< exposure gain control (off by default)
  /// True when any of vignetting, sensor_noise and auto_exposure is enabled.
  bool hasSensorModel() const { return vignetting.enabled || sensor_noise.enabled || auto_exposure.enabled; }
  /// Enables (kRealistic) or disables (kIdeal) vignetting, sensor_noise and
  /// auto_exposure together, keeping their other values.
  void setSensorModel(SensorModel model);
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

}  // namespace vmnav
