#pragma once
/// @file
/// Paths of one recorded run given as time segments: a robot often records
/// several taught paths in one bag (or one image sequence), one after another.
/// A segments file names each path and the span of the run it covers.
///
///     # s after the run's first message, as `rosbag play --start`
///     paths:
///       - {name: P0, start: 0.0, end: 61.5}
///       - {name: P1, start: 70.0, end: 118.2}

#include <string>
#include <vector>

namespace vmnav {

/// One path of a run: its name and the span of the run it covers.
struct RunSegment {
  std::string name;   ///< the path's name in the memory (unique, not empty)
  double start = 0.0; ///< (s) after the run's first message, >= 0
  double end = 0.0;   ///< (s) after the run's first message, > start
};

/// Checks `segments` (from `source`, named in errors): at least one; each name
/// given and unique; each span finite with 0 <= start < end; the spans in time
/// order without overlap (a robot drives one path at a time). Throws one
/// InputError naming the source, the field (`paths[i].end`) and the value.
void validateRunSegments(const std::vector<RunSegment>& segments, const std::string& source);

/// Reads a segments file (the format above) and validates it. Throws InputError
/// naming the file, the field and the value (and the line) on a missing or
/// unreadable file, bad YAML, a missing or unknown field, a non-number, or a
/// segment validateRunSegments() refuses.
std::vector<RunSegment> loadRunSegments(const std::string& path);

}  // namespace vmnav
