#include "vmnav/sim/image_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "sim/random_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

/// Collects "name = value" for every bad field, `prefix` before each name.
struct BadFields {
  std::string prefix;
  std::string text;
  void check(const std::string& name, double v, bool ok) {
    if (!ok || !std::isfinite(v)) text += (text.empty() ? "" : "; ") + prefix + name + " = " + formatValue(v);
  }
  void throwIfAny(const std::string& what) const {
    if (!text.empty()) throw InputError(what + ": " + text);  // options: no file, every bad field named
  }
};

void checkVignetting(const VignettingOptions& o, BadFields& bad) {
  bad.check("strength", o.strength, o.strength >= 0 && o.strength <= 1);
  bad.check("rim_field_angle", o.rim_field_angle, o.rim_field_angle > 0 && o.rim_field_angle <= 1.4);
}

void checkSensorNoise(const SensorNoiseOptions& o, BadFields& bad) {
  bad.check("read_sigma", o.read_sigma, o.read_sigma >= 0 && o.read_sigma <= 100);
  bad.check("conversion_gain", o.conversion_gain, o.conversion_gain > 0 && o.conversion_gain <= 1e6);
}

void checkAutoExposure(const AutoExposureOptions& o, BadFields& bad) {
  bad.check("target", o.target, o.target > 0 && o.target < 255);
  bad.check("time_constant", o.time_constant, o.time_constant >= 0 && o.time_constant <= 1e4);
  bad.check("min_gain", o.min_gain, o.min_gain > 0 && o.min_gain <= 1e3);
  bad.check("max_gain", o.max_gain, o.max_gain > 0 && o.max_gain <= 1e3 && !(o.max_gain < o.min_gain));
}

/// 4096 quantiles of the standard normal, rescaled to a variance of exactly 1.
const std::array<float, 4096>& standardNormalTable() {
  static const std::array<float, 4096> table = [] {
    std::array<double, 4096> z{};
    double sum2 = 0.0;
    for (int i = 0; i < 4096; ++i) {
      z[i] = sim_internal::inverseNormal((i + 0.5) / 4096.0);
      sum2 += z[i] * z[i];
    }
    const double k = 1.0 / std::sqrt(sum2 / 4096.0);
    std::array<float, 4096> t{};
    for (int i = 0; i < 4096; ++i) t[i] = static_cast<float>(z[i] * k);
    return t;
  }();
  return table;
}

}  // namespace

void VignettingOptions::validate() const {
  BadFields bad;
  checkVignetting(*this, bad);
  bad.throwIfAny("VignettingOptions");
}

void SensorNoiseOptions::validate() const {
  BadFields bad;
  checkSensorNoise(*this, bad);
  bad.throwIfAny("SensorNoiseOptions");
}

void AutoExposureOptions::validate() const {
  BadFields bad;
  checkAutoExposure(*this, bad);
  bad.throwIfAny("AutoExposureOptions");
}

cv::Mat vignettingGain(const CentralCamera& camera, const VignettingOptions& options) {
  options.validate();
  const int w = camera.width(), h = camera.height();
  if (w <= 0 || h <= 0) throw InputError("vignettingGain: the camera has no image size");
  cv::Mat gain(h, w, CV_32FC1);
  const CentralCameraParameters& p = camera.parameters();
  // Catadioptric: the normalized radius of the mirror image's outer rim.
  double rim = 1.0;
  if (!camera.isPerspective()) {
    std::optional<Eigen::Vector2d> m_rim;
    if (p.has_elevation_limits) {
      const double e = p.max_elevation;
      m_rim = camera.projectToNormalized(Eigen::Vector3d(std::cos(e), 0.0, -std::sin(e)));
    }
    if (m_rim && m_rim->norm() > 0) {
      rim = m_rim->norm();
    } else {  // the largest circle about the principal point inside the image
      rim = std::min({p.u0 / p.gx, (w - 1 - p.u0) / p.gx, p.v0 / p.gy, (h - 1 - p.v0) / p.gy});
      if (!(rim > 0)) rim = 1.0;
    }
  }
  const double tan_rim = std::tan(options.rim_field_angle);
  for (int v = 0; v < h; ++v) {
    float* row = gain.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const double r = camera.normalize(Eigen::Vector2d(u, v)).norm();
      const double t = camera.isPerspective() ? r : r / rim * tan_rim;  // tan of the lens's field angle
      const double c2 = 1.0 / (1.0 + t * t);                              // cos^2
      const double falloff = std::isfinite(c2) ? c2 * c2 : 0.0;
      row[u] = static_cast<float>(1.0 - options.strength * (1.0 - falloff));
    }
  }
  return gain;
}

AutoExposure::AutoExposure(const AutoExposureOptions& options) : options_(options) { options_.validate(); }

double AutoExposure::update(double time, double metered_level) {
  if (!options_.enabled) return gain_ = 1.0;
  const AutoExposureOptions& o = options_;
  const double wanted = (std::isfinite(metered_level) && metered_level > 0)
                            ? std::clamp(o.target / metered_level, o.min_gain, o.max_gain)
                            : o.max_gain;
  if (!started_ || o.time_constant <= 0) {
    gain_ = wanted;
  } else {
    const double dt = std::isfinite(time) ? std::max(0.0, time - last_time_) : 0.0;
    const double a = 1.0 - std::exp(-dt / o.time_constant);
    gain_ = std::clamp(std::exp(std::log(gain_) + a * (std::log(wanted) - std::log(gain_))), o.min_gain,
                       o.max_gain);
  }
  started_ = true;
  if (std::isfinite(time)) last_time_ = time;
  return gain_;
}

void AutoExposure::reset() {
  started_ = false;
  last_time_ = 0.0;
  gain_ = 1.0;
}

double meteredLevel(const cv::Mat& image, const cv::Mat& vignetting, const cv::Mat& mask, double illumination) {
  if (image.empty()) return 0.0;
  if (image.depth() != CV_8U) throw InputError("meteredLevel: expected an 8-bit image");
  if (!vignetting.empty() && (vignetting.size() != image.size() || vignetting.type() != CV_32FC1))
    throw InputError("meteredLevel: the vignetting map is not CV_32FC1 of the image's size");
  if (!mask.empty() && (mask.size() != image.size() || mask.type() != CV_8UC1))
    throw InputError("meteredLevel: the mask is not CV_8UC1 of the image's size");
  const int ch = image.channels();
  double sum = 0.0;
  long long n = 0;
  for (int r = 0; r < image.rows; ++r) {
    const std::uint8_t* p = image.ptr<std::uint8_t>(r);
    const float* g = vignetting.empty() ? nullptr : vignetting.ptr<float>(r);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(r);
    double row = 0.0;
    for (int c = 0; c < image.cols; ++c) {
      if (m && !m[c]) continue;
      int s = 0;
      for (int k = 0; k < ch; ++k) s += p[c * ch + k];
      row += (g ? g[c] : 1.0f) * s;
      n += ch;
    }
    sum += row;
  }
  return n > 0 ? illumination * sum / static_cast<double>(n) : 0.0;
}

void exposeFrame(cv::Mat& image, const FrameExposure& e, std::uint64_t seed, std::uint64_t frame) {
  BadFields bad;
  bad.check("illumination", e.illumination, e.illumination >= 0);
  bad.check("exposure_gain", e.exposure_gain, e.exposure_gain >= 0);
  bad.check("bias", e.bias, true);
  bad.check("noise_sigma", e.noise_sigma, e.noise_sigma >= 0);
  bad.prefix = "noise.";
  checkSensorNoise(e.noise, bad);
  bad.throwIfAny("FrameExposure");
  if (image.empty()) return;
  if (image.depth() != CV_8U) throw InputError("exposeFrame: expected an 8-bit image");
  if (!e.vignetting.empty() && (e.vignetting.size() != image.size() || e.vignetting.type() != CV_32FC1))
    throw InputError("exposeFrame: the vignetting map is not CV_32FC1 of the image's size");

  const int ch = image.channels();
  const float scale = static_cast<float>(e.exposure_gain * e.illumination);
  const float offset = static_cast<float>(e.bias) + 0.5f;  // +0.5: rounding
  // Variance = constant + shot * S.
  const float constant = static_cast<float>(e.noise_sigma * e.noise_sigma +
                                            (e.noise.enabled ? e.noise.read_sigma * e.noise.read_sigma : 0.0));
  const float shot = e.noise.enabled ? static_cast<float>(e.exposure_gain / e.noise.conversion_gain) : 0.0f;
  const bool noisy = constant > 0.f || shot > 0.f;
  const float const_sigma = std::sqrt(constant);
  const std::array<float, 4096>& z = standardNormalTable();
  sim_internal::TableIndexStream stream(sim_internal::streamKey(seed, frame, sim_internal::kSensorNoise));
  for (int r = 0; r < image.rows; ++r) {
    std::uint8_t* p = image.ptr<std::uint8_t>(r);
    const float* g = e.vignetting.empty() ? nullptr : e.vignetting.ptr<float>(r);
    for (int c = 0; c < image.cols; ++c) {
      const float pixel_scale = g ? scale * g[c] : scale;
      for (int k = 0; k < ch; ++k) {
        std::uint8_t& px = p[c * ch + k];
        const float s = pixel_scale * px;  // expected level, >= 0
        float v = s + offset;
        if (noisy) v += (shot > 0.f ? std::sqrt(constant + shot * s) : const_sigma) * z[stream.next()];
        px = static_cast<std::uint8_t>(v <= 0.f ? 0.f : (v >= 255.f ? 255.f : v));
      }
    }
  }
}

std::string toString(SensorModel model) { return model == SensorModel::kRealistic ? "realistic" : "ideal"; }

SensorModel parseSensorModel(const std::string& text, const std::string& option) {
  if (text == "ideal") return SensorModel::kIdeal;
  if (text == "realistic") return SensorModel::kRealistic;
  throw InputError(option, "", "expected ideal or realistic, got '" + text + "'");
}

void ImageEffects::setSensorModel(SensorModel model) {
  const bool on = model == SensorModel::kRealistic;
  vignetting.enabled = on;
  sensor_noise.enabled = on;
  auto_exposure.enabled = on;
}

void ImageEffects::validate() const {
  BadFields bad;
  bad.check("noise_sigma", noise_sigma, noise_sigma >= 0);
  bad.check("gain", gain, gain >= 0);
  bad.check("bias", bias, true);
  bad.check("gain_jitter", gain_jitter, gain_jitter >= 0 && gain_jitter < 1);
  bad.check("gain_wave_amplitude", gain_wave_amplitude, gain_wave_amplitude >= 0 && gain_wave_amplitude < 1);
  bad.check("gain_wave_period", gain_wave_period, gain_wave_period > 0);
  bad.check("surface_gain_sigma", surface_gain_sigma, surface_gain_sigma >= 0 && surface_gain_sigma < 1);
  bad.check("exposure_time", exposure_time, exposure_time >= 0 && exposure_time <= 0.5);
  bad.check("blur_samples", blur_samples, blur_samples >= 1 && blur_samples <= 64);
  bad.check("drop_probability", drop_probability, drop_probability >= 0 && drop_probability <= 1);
  for (std::size_t i = 0; i < occluders.size(); ++i) {
    const Occluder& o = occluders[i];
    const std::string f = "occluders[" + std::to_string(i) + "].";
    bad.check(f + "t_start", o.t_start, true);
    bad.check(f + "t_end", o.t_end, o.t_end > o.t_start);
    bad.check(f + "slide_time", o.slide_time, o.slide_time >= 0 && 2 * o.slide_time <= o.t_end - o.t_start);
    bad.check(f + "rP_in", o.rP_in.sum(), o.rP_in.allFinite());
    bad.check(f + "rP_out", o.rP_out.sum(), o.rP_out.allFinite());
    bad.check(f + "size", o.size.minCoeff(), o.size.allFinite() && o.size.minCoeff() > 0);
    bad.check(f + "gray", o.gray, o.gray >= 0 && o.gray <= 255);
  }
  bad.prefix = "vignetting.";
  checkVignetting(vignetting, bad);
  bad.prefix = "sensor_noise.";
  checkSensorNoise(sensor_noise, bad);
  bad.prefix = "auto_exposure.";
  checkAutoExposure(auto_exposure, bad);
  bad.throwIfAny("ImageEffects");
}

}  // namespace vmnav
