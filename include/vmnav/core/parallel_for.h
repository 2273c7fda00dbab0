#pragma once
/// @file
/// The one small task pool of vmnav: a parallel loop over indices.

#include <cstddef>
#include <functional>

namespace vmnav {

/// Runs `body(i)` once for every i in [0, n), on `threads` threads taking the
/// next index in increasing order as each becomes free (the calling thread alone
/// when `threads` <= 1 or n < 2). Returns when every call has returned. When a
/// call throws, the threads stop taking indices and the first exception is
/// rethrown once all have stopped.
void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace vmnav
