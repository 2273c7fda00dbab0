#pragma once
/// @file
/// Private to the geometry module: the RANSAC samplers' index draw.
#include <cstdint>
#include <limits>
#include <random>

namespace vmnav::detail {

/// A uniform index in [0, n), n > 0, by rejection sampling: unbiased and the same
/// sequence on every platform for a given seed (std::uniform_int_distribution is
/// implementation-defined).
inline std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % n;
}

}  // namespace vmnav::detail
