#pragma once
// Private to vmnav::eval: draws from std::mt19937_64's raw output, so that a
// seed gives the same trials with every standard library (its distributions
// are not portable). Used by the trials (trials.cpp) and their world changes
// (trial_world_change.cpp).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>

namespace vmnav::eval_internal {

/// SplitMix64 finalizer (a 64-bit mix of a seed).
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1).
inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
/// Uniform in [-a, a].
inline double symmetric(std::mt19937_64& rng, double a) { return a * (2.0 * unit(rng) - 1.0); }
/// Uniform integer in [0, n), n >= 1.
inline std::size_t pick(std::mt19937_64& rng, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(unit(rng) * static_cast<double>(n)));
}

}  // namespace vmnav::eval_internal
