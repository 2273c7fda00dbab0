#include "vmnav/sim/image_effects.h"

#include <cmath>
#include <string>

#include "vmnav/core/error.h"

namespace vmnav {

void ImageEffects::validate() const {
  std::string bad;
  auto check = [&](const std::string& name, double v, bool ok) {
    if (!ok || !std::isfinite(v)) bad += (bad.empty() ? "" : "; ") + name + " = " + formatValue(v);
  };
  check("noise_sigma", noise_sigma, noise_sigma >= 0);
  check("gain", gain, gain >= 0);
  check("bias", bias, true);
  check("gain_jitter", gain_jitter, gain_jitter >= 0 && gain_jitter < 1);
  check("gain_wave_amplitude", gain_wave_amplitude, gain_wave_amplitude >= 0 && gain_wave_amplitude < 1);
  check("gain_wave_period", gain_wave_period, gain_wave_period > 0);
  check("surface_gain_sigma", surface_gain_sigma, surface_gain_sigma >= 0 && surface_gain_sigma < 1);
  check("exposure_time", exposure_time, exposure_time >= 0 && exposure_time <= 0.5);
  check("blur_samples", blur_samples, blur_samples >= 1 && blur_samples <= 64);
  check("drop_probability", drop_probability, drop_probability >= 0 && drop_probability <= 1);
  for (std::size_t i = 0; i < occluders.size(); ++i) {
    const Occluder& o = occluders[i];
    const std::string f = "occluders[" + std::to_string(i) + "].";
    check(f + "t_start", o.t_start, true);
    check(f + "t_end", o.t_end, o.t_end > o.t_start);
    check(f + "slide_time", o.slide_time, o.slide_time >= 0 && 2 * o.slide_time <= o.t_end - o.t_start);
    check(f + "rP_in", o.rP_in.sum(), o.rP_in.allFinite());
    check(f + "rP_out", o.rP_out.sum(), o.rP_out.allFinite());
    check(f + "size", o.size.minCoeff(), o.size.allFinite() && o.size.minCoeff() > 0);
    check(f + "gray", o.gray, o.gray >= 0 && o.gray <= 255);
  }
  if (!bad.empty()) throw InputError(std::string("ImageEffects: ") + bad);  // options: no file, every bad field named
}

}  // namespace vmnav
