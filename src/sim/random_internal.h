#pragma once
// Private: counter-based random numbers so that each frame's draws depend only on
// (seed, frame, purpose), never on how many draws came before.

#include <cmath>
#include <cstdint>

namespace vmnav {
namespace sim_internal {

/// The purposes of the simulator's random streams (one stream per purpose and frame).
enum Purpose : std::uint64_t { kDrop = 1, kNoise = 2, kJitter = 3, kAppearance = 4, kSensorNoise = 5 };

/// SplitMix64 finalizer.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A 64-bit key from a seed, a counter and a purpose tag.
inline std::uint64_t streamKey(std::uint64_t seed, std::uint64_t counter, std::uint64_t purpose) {
  return mix64(mix64(seed ^ (purpose * 0xD6E8FEB86659FD93ULL)) + counter);
}

/// Uniform in [0, 1) from a key.
inline double uniform01(std::uint64_t key) { return (mix64(key) >> 11) * (1.0 / 9007199254740992.0); }

/// Quantile of the standard normal distribution at `p` in (0, 1) (Acklam's
/// rational approximation, relative error below 1.2e-9).
inline double inverseNormal(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

/// 12-bit indices (into a 4096-entry table of quantiles) from a xorshift64*
/// generator: five indices per 64-bit step, ~1 ns each.
class TableIndexStream {
 public:
  /// Starts the stream at `key` (any value; made odd, as xorshift needs a non-zero state).
  explicit TableIndexStream(std::uint64_t key) : state_(key | 1ULL) {}
  /// The next index in [0, 4096).
  std::uint32_t next() {
    if (left_ == 0) {
      state_ ^= state_ >> 12;
      state_ ^= state_ << 25;
      state_ ^= state_ >> 27;
      bits_ = state_ * 0x2545F4914F6CDD1DULL;
      left_ = 5;
    }
    const auto i = static_cast<std::uint32_t>(bits_ & 4095u);
    bits_ >>= 12;
    --left_;
    return i;
  }

 private:
  std::uint64_t state_;
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace sim_internal
}  // namespace vmnav
