#pragma once
/// @file
/// Connectivity of the visual memory's graph (paper §2.1.3: the memory must be
/// strongly connected for every key image to be reachable from every other).

#include <string>
#include <vector>

namespace vmnav {

/// Result of VisualMemory::connectivity().
struct ConnectivityReport {
  /// True when every key image can reach every other one (one strongly connected
  /// component). An empty memory and a single key image count as connected.
  bool strongly_connected = true;
  /// The strongly connected components, each a sorted list of key image ids.
  /// Ordered so that a component can only reach components of higher index
  /// (topological order of the condensation).
  std::vector<std::vector<int>> components;
  /// For each component (same index as `components`), the components it cannot
  /// reach (sorted). Empty lists when strongly connected. Left empty, with
  /// `unreachable_truncated` set, when there are more components than
  /// `VisualMemory::kMaxReportedComponents` (the pairwise table would be too big).
  std::vector<std::vector<int>> unreachable;
  bool unreachable_truncated = false;  ///< see `unreachable`
  /// Number of key images that cannot reach at least one other key image.
  int num_key_images_with_unreachable_goals = 0;
  /// Multi-line human-readable summary (components as path index ranges, which
  /// components cannot reach which), as printed by `vmnav-memory info`.
  std::string summary;
};

}  // namespace vmnav
