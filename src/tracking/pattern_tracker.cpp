#include "vmnav/tracking/pattern_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/option_errors_internal.h"
#include "tracking/sampling_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PatternTrackerOptions::validate() const {
  internal::OptionErrors e("PatternTrackerOptions");
  auto pos = [](double v) { return v > 0.0 && std::isfinite(v); };
  auto nonneg = [](double v) { return v >= 0.0 && std::isfinite(v); };
  e.require(num_particles >= 2, "num_particles", num_particles, "must be >= 2");
  e.require(nonneg(sigma_x), "sigma_x", sigma_x, "must be >= 0 px");
  e.require(nonneg(sigma_y), "sigma_y", sigma_y, "must be >= 0 px");
  e.require(nonneg(sigma_theta), "sigma_theta", sigma_theta, "must be >= 0 rad");
  e.require(nonneg(sigma_s), "sigma_s", sigma_s, "must be >= 0");
  e.require(pos(likelihood_sigma), "likelihood_sigma", likelihood_sigma, "must be > 0 px");
  e.require(pos(max_deviation), "max_deviation", max_deviation, "must be > 0 px");
  e.require(resample_threshold > 0.0 && resample_threshold <= 1.0, "resample_threshold",
            resample_threshold, "must be in (0, 1]");
  e.require(pos(match_deviation), "match_deviation", match_deviation, "must be > 0 px");
  e.require(lost_fraction >= 0.0 && lost_fraction < 1.0, "lost_fraction", lost_fraction,
            "must be in [0, 1)");
  e.require(found_fraction >= lost_fraction && found_fraction <= 1.0, "found_fraction",
            found_fraction, "must be in [lost_fraction, 1]");
  e.require(lost_frames >= 1, "lost_frames", lost_frames, "must be >= 1");
  e.require(search_spread >= 1.0 && std::isfinite(search_spread), "search_spread", search_spread,
            "must be >= 1");
  e.require(pos(min_scale), "min_scale", min_scale, "must be > 0");
  e.require(max_scale > min_scale && std::isfinite(max_scale), "max_scale", max_scale,
            "must be > min_scale");
  e.throwIfAny();
}

PatternTracker::PatternTracker(PatternModel model, const PatternTrackerOptions& options)
    : model_(std::move(model)), options_(options), rng_(options.seed) {
  options_.validate();
  if (!model_.valid || model_.points.empty() ||
      model_.profiles.size() != model_.points.size() * static_cast<std::size_t>(model_.num_samples))
    throw InputError("", "model", "PatternTracker needs a valid pattern model" +
                                      (model_.reason.empty() ? std::string() : ": " + model_.reason));
  reset(keyState());
}

PatternState PatternTracker::keyState() const {
  return PatternState{model_.centre.x, model_.centre.y, 0.0, 1.0};
}

void PatternTracker::reset(const PatternState& initial, const PatternState& spread) {
  const int n = options_.num_particles;
  particles_.assign(static_cast<std::size_t>(n), initial);
  weights_.assign(static_cast<std::size_t>(n), 1.0 / n);
  logw_.assign(static_cast<std::size_t>(n), 0.0);
  std::normal_distribution<double> g(0.0, 1.0);
  for (auto& p : particles_) {
    p.x += spread.x * g(rng_);
    p.y += spread.y * g(rng_);
    p.theta += spread.theta * g(rng_);
    p.s = std::clamp(p.s + spread.s * g(rng_), options_.min_scale, options_.max_scale);
  }
  lost_ = false;
  poor_frames_ = 0;
}

cv::Point2f PatternTracker::transform(const PatternState& st, int j) const {
  const auto& o = model_.points.at(static_cast<std::size_t>(j)).offset;
  const double c = std::cos(st.theta) * st.s, s = std::sin(st.theta) * st.s;
  return cv::Point2f(static_cast<float>(st.x + c * o.x - s * o.y),
                     static_cast<float>(st.y + s * o.x + c * o.y));
}

namespace {

// Deviation λ (px, clipped) of one model point placed at (px, py) with gradient
// direction (gx, gy) and sample step `step` in `im`; max_dev when unseen.
inline float pointDeviation(const cv::Mat& im, const float* prof, int ns, float px, float py,
                            float gx, float gy, float step, float slope, float max_dev,
                            float* buf, bool* inside) {
  if (!internal::sampleProfile(im, px, py, gx, gy, step, ns, buf)) {
    *inside = false;
    return max_dev;
  }
  *inside = true;
  const float c = internal::centredCorrelation(prof, buf, ns);
  // Invert the auto-correlation line C = 1 - W |λ|.
  const float lam = (1.f - c) / slope;
  return std::min(lam, max_dev);
}

}  // namespace

double PatternTracker::logLikelihood(const cv::Mat& im, const PatternState& st, int* in_image,
                                     int* matched) const {
  const int ns = model_.num_samples;
  float buf[256];
  const float ct = static_cast<float>(std::cos(st.theta)), sn = static_cast<float>(std::sin(st.theta));
  const float sc = static_cast<float>(st.s);
  const float step = static_cast<float>(model_.sample_step) * sc;
  const float max_dev = static_cast<float>(options_.max_deviation);
  const float inv2s2 = static_cast<float>(0.5 / (options_.likelihood_sigma * options_.likelihood_sigma));
  const float match = static_cast<float>(options_.match_deviation);
  const float x = static_cast<float>(st.x), y = static_cast<float>(st.y);
  float ll = 0.f;
  int inside_count = 0, match_count = 0;
  const std::size_t np = model_.points.size();
  for (std::size_t j = 0; j < np; ++j) {
    const PatternPoint& p = model_.points[j];
    const float px = x + sc * (ct * p.offset.x - sn * p.offset.y);
    const float py = y + sc * (sn * p.offset.x + ct * p.offset.y);
    const float cp = std::cos(p.phi), sp = std::sin(p.phi);
    const float gx = ct * cp - sn * sp, gy = sn * cp + ct * sp;
    bool inside = false;
    const float lam = pointDeviation(im, model_.profiles.data() + j * ns, ns, px, py, gx, gy, step,
                                     p.slope, max_dev, buf, &inside);
    inside_count += inside;
    match_count += inside && lam <= match;
    ll -= lam * lam * inv2s2;
  }
  if (in_image) *in_image = inside_count;
  if (matched) *matched = match_count;
  return ll;
}

std::vector<double> PatternTracker::deviations(const cv::Mat& im, const PatternState& st) const {
  const int ns = model_.num_samples;
  std::vector<float> buf(static_cast<std::size_t>(ns));
  std::vector<double> out;
  const double ct = std::cos(st.theta), sn = std::sin(st.theta);
  for (std::size_t j = 0; j < model_.points.size(); ++j) {
    const PatternPoint& p = model_.points[j];
    const cv::Point2f q = transform(st, static_cast<int>(j));
    const double cp = std::cos(p.phi), sp = std::sin(p.phi);
    bool inside = false;
    out.push_back(pointDeviation(im, model_.profiles.data() + j * ns, ns, q.x, q.y,
                                 static_cast<float>(ct * cp - sn * sp),
                                 static_cast<float>(sn * cp + ct * sp),
                                 static_cast<float>(model_.sample_step * st.s), p.slope,
                                 static_cast<float>(options_.max_deviation), buf.data(), &inside));
  }
  return out;
}

void PatternTracker::predict(const PatternState& delta) {
  for (auto& p : particles_) {
    p.x += delta.x;
    p.y += delta.y;
    p.theta += delta.theta;
    p.s = std::clamp(p.s * delta.s, options_.min_scale, options_.max_scale);
  }
}

void PatternTracker::diffuse(double sx, double sy, double st, double ss) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (auto& p : particles_) {
    p.x += sx * g(rng_);
    p.y += sy * g(rng_);
    p.theta += st * g(rng_);
    p.s = std::clamp(p.s + ss * g(rng_), options_.min_scale, options_.max_scale);
  }
}

void PatternTracker::resampleSystematic() {
  const int n = options_.num_particles;
  std::uniform_real_distribution<double> u(0.0, 1.0 / n);
  const double start = u(rng_);
  std::vector<PatternState> out;
  out.reserve(static_cast<std::size_t>(n));
  double cum = weights_[0];
  std::size_t i = 0;
  for (int k = 0; k < n; ++k) {
    const double target = start + static_cast<double>(k) / n;
    while (target > cum && i + 1 < weights_.size()) cum += weights_[++i];
    out.push_back(particles_[i]);
  }
  particles_.swap(out);
  weights_.assign(static_cast<std::size_t>(n), 1.0 / n);
}

PatternTrackResult PatternTracker::update(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1)
    throw InputError("", "image", "PatternTracker::update needs a non-empty 8-bit gray image");
  const double f = lost_ ? options_.search_spread : 1.0;
  diffuse(f * options_.sigma_x, f * options_.sigma_y, f * options_.sigma_theta,
          f * options_.sigma_s);

  // Weights: previous weight times the observation likelihood, in log space.
  const std::size_t n = particles_.size();
  double max_l = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    logw_[i] = std::log(std::max(weights_[i], 1e-300)) +
               logLikelihood(image, particles_[i], nullptr, nullptr);
    max_l = std::max(max_l, logw_[i]);
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    weights_[i] = std::exp(logw_[i] - max_l);
    sum += weights_[i];
  }
  double sum2 = 0.0;
  PatternTrackResult r;
  PatternState mean{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    weights_[i] /= sum;
    sum2 += weights_[i] * weights_[i];
    mean.x += weights_[i] * particles_[i].x;
    mean.y += weights_[i] * particles_[i].y;
    mean.theta += weights_[i] * particles_[i].theta;
    mean.s += weights_[i] * particles_[i].s;
  }
  r.state = mean;
  r.ess = 1.0 / sum2;

  int in_image = 0, matched = 0;
  r.log_likelihood = logLikelihood(image, mean, &in_image, &matched);
  r.points_in_image = in_image;
  r.match_fraction = static_cast<double>(matched) / static_cast<double>(model_.points.size());

  // Lost / found decision with hysteresis.
  if (!lost_) {
    poor_frames_ = r.match_fraction < options_.lost_fraction ? poor_frames_ + 1 : 0;
    if (poor_frames_ >= options_.lost_frames) lost_ = true;
  } else if (r.match_fraction >= options_.found_fraction) {
    lost_ = false;
    poor_frames_ = 0;
  }
  r.lost = lost_;

  if (r.ess < options_.resample_threshold * static_cast<double>(n)) {
    resampleSystematic();
    r.resampled = true;
  }
  return r;
}

PatternTrackResult PatternTracker::acquire(const cv::Mat& image, const PatternState& initial,
                                           const PatternState& spread, int iterations) {
  reset(initial, spread);
  iterations = std::max(1, iterations);
  PatternTrackResult r;
  const PatternTrackerOptions saved = options_;
  for (int it = 0; it < iterations; ++it) {
    // Geometric shrink from the initial spread to sigma_v.
    const double a = iterations == 1 ? 1.0 : static_cast<double>(it) / (iterations - 1);
    auto mix = [a](double from, double to) {
      return from > to && to > 0.0 ? from * std::pow(to / from, a) : to;
    };
    options_.sigma_x = mix(spread.x, saved.sigma_x);
    options_.sigma_y = mix(spread.y, saved.sigma_y);
    options_.sigma_theta = mix(spread.theta, saved.sigma_theta);
    options_.sigma_s = mix(spread.s, saved.sigma_s);
    lost_ = false;
    poor_frames_ = 0;
    r = update(image);
  }
  options_ = saved;
  // The decision after acquisition rests on the last step alone.
  lost_ = r.match_fraction < options_.found_fraction;
  poor_frames_ = 0;
  r.lost = lost_;
  return r;
}

}  // namespace vmnav
