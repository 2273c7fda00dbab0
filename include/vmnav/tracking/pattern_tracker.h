#pragma once
/// @file
/// The condensation (particle filter) pattern tracker of paper §4.1.1 (docs/design.md §2.9).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/tracking/pattern_model.h"

namespace vmnav {

/// Pose of a pattern in an image (paper eq. 15): a similarity of the model.
/// Model point j lands at `(x, y) + s R(theta) offset_j`.
struct PatternState {
  double x = 0.0;      ///< pattern centre, column (px)
  double y = 0.0;      ///< pattern centre, row (px)
  double theta = 0.0;  ///< in-image rotation (rad, from x towards y, i.e. clockwise on screen)
  double s = 1.0;      ///< scale factor relative to the key image (dimensionless)
};

/// Options of PatternTracker. Defaults: the paper's 256 particles.
struct PatternTrackerOptions {
  int num_particles = 256;        ///< N_p (count)
  // Random-walk dynamics X_k = X_{k-1} + v, v ~ N(0, sigma_v).
  double sigma_x = 2.0;           ///< sigma_v along x (px per frame)
  double sigma_y = 2.0;           ///< sigma_v along y (px per frame)
  double sigma_theta = 0.01;      ///< sigma_v of the rotation (rad per frame)
  double sigma_s = 0.01;          ///< sigma_v of the scale (per frame, dimensionless)
  /// Standard deviation sigma of the Gaussian Ω_σ(λ) of the per-point likelihood (px).
  double likelihood_sigma = 1.0;
  /// λ is clipped here so that an occluded or unseen point costs a bounded
  /// amount, the same for every particle (px).
  double max_deviation = 3.0;
  /// Systematic resampling when the effective sample size falls under this
  /// fraction of N_p (dimensionless, (0, 1]).
  double resample_threshold = 0.5;
  /// A model point matches at the estimate when its deviation is at most this (px).
  double match_deviation = 1.5;
  /// Lost when the matching fraction of model points stays under this for
  /// `lost_frames` consecutive frames (dimensionless).
  double lost_fraction = 0.3;
  /// Found again (after lost) when the matching fraction exceeds this (dimensionless, >= lost_fraction).
  double found_fraction = 0.5;
  int lost_frames = 2;            ///< consecutive poor frames before "lost" (count, >= 1)
  /// While lost, the random walk is widened by this factor to search (dimensionless, >= 1).
  double search_spread = 3.0;
  double min_scale = 0.25;        ///< scale kept within [min_scale, max_scale] (dimensionless)
  double max_scale = 4.0;         ///< (dimensionless)
  std::uint64_t seed = 1;         ///< RNG seed: same images and seed give identical results
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// Output of one PatternTracker::update().
struct PatternTrackResult {
  PatternState state;          ///< weighted mean of the particles (before resampling)
  bool lost = false;           ///< the pattern is not seen (expected outcome, not an error)
  double match_fraction = 0.0; ///< fraction of model points matching at `state`
  double ess = 0.0;            ///< effective sample size before resampling (count)
  bool resampled = false;      ///< systematic resampling happened this frame
  int points_in_image = 0;     ///< model points whose profile lies inside the image at `state`
  double log_likelihood = 0.0; ///< of `state` (sum over points of log Ω_σ(λ), up to a constant)
};

/// Condensation tracker of one pattern: prediction by random walk, weighting by
/// the paper's observation model (normalized inter-correlation of stored and
/// observed profiles → deviation λ through the auto-correlation line → Ω_σ(λ),
/// product over points computed in log space), systematic resampling on low ESS,
/// and a lost/found decision with hysteresis.
class PatternTracker {
 public:
  /// Takes an (ideally valid) model; throws InputError on bad options or an
  /// invalid model.
  explicit PatternTracker(PatternModel model, const PatternTrackerOptions& options = {});

  /// Draws the particles around `initial`, with per-component standard deviations
  /// `spread` (px, px, rad, scale; zeros: all particles at `initial`), equal weights.
  void reset(const PatternState& initial, const PatternState& spread = {0.0, 0.0, 0.0, 0.0});
  /// State of the pattern in its own key image: (centre, 0, 1).
  PatternState keyState() const;
  /// One condensation step on `image` (CV_8UC1).
  PatternTrackResult update(const cv::Mat& image);
  /// Deterministic part of the dynamics before the next update(): every particle
  /// moves by `delta` (px, px, rad; `delta.s` multiplies the scale), e.g. the
  /// pattern's motion over the previous frame (constant velocity) when the
  /// camera turns faster than the random walk follows. Scales stay clamped.
  void predict(const PatternState& delta);
  /// Acquisition on a first image when the pose is only roughly known: `iterations`
  /// steps on the same image, the random walk shrinking from `spread` to the
  /// options' sigma_v. Returns the last step's result.
  PatternTrackResult acquire(const cv::Mat& image, const PatternState& initial,
                             const PatternState& spread, int iterations);

  /// Image position (px) of model point j under `state`.
  cv::Point2f transform(const PatternState& state, int j) const;
  /// Per-point deviation λ (px, clipped) of the model at `state` in `image`;
  /// a point whose profile leaves the image gets max_deviation.
  std::vector<double> deviations(const cv::Mat& image, const PatternState& state) const;

  const PatternModel& model() const { return model_; }               ///< the model
  const PatternTrackerOptions& options() const { return options_; }  ///< the options
  const std::vector<PatternState>& particles() const { return particles_; }  ///< current particles
  /// Normalized weights of `particles()` (sum 1; equal after resampling).
  const std::vector<double>& weights() const { return weights_; }
  bool lost() const { return lost_; }  ///< current lost/found decision

 private:
  void diffuse(double sigma_x, double sigma_y, double sigma_theta, double sigma_s);
  double logLikelihood(const cv::Mat& image, const PatternState& st, int* in_image,
                       int* matched) const;
  void resampleSystematic();

  PatternModel model_;
  PatternTrackerOptions options_;
  std::vector<PatternState> particles_;
  std::vector<double> weights_;
  std::vector<double> logw_;
  std::mt19937_64 rng_;
  bool lost_ = false;
  int poor_frames_ = 0;
};

}  // namespace vmnav
