#pragma once
// Private: counter-based random numbers so that each frame's draws depend only on
// (seed, frame, purpose), never on how many draws came before.

#include <cstdint>

namespace vmnav {
namespace sim_internal {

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

}  // namespace sim_internal
}  // namespace vmnav
