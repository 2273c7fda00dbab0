#pragma once
/// @file
/// GraphViz export of the visual memory's graph (like the paper's Fig. 2d):
/// one colour per visual path, junctions dashed.

#include <string>

#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// Options of graphToDot().
struct GraphDotOptions {
  /// Compact view, as in the paper's Fig. 2d: only path extremities and junction
  /// endpoints are drawn as vertices; each run of a path between two of them is
  /// one edge labelled with its number of key images. False: every key image.
  bool compact = false;
  bool cluster_paths = true;  ///< group each path's vertices in a labelled cluster
  std::string title;          ///< graph label (empty: none)
};

/// The memory's graph in the DOT language. Vertex names are `k<id>`; labels give
/// the key image id and `path:index`.
std::string graphToDot(const VisualMemory& memory, const GraphDotOptions& options = {});

/// Writes graphToDot() to `path`. Throws InputError when it cannot be written.
void writeGraphDot(const VisualMemory& memory, const std::string& path, const GraphDotOptions& options = {});

/// True when GraphViz's `dot` is on the PATH.
bool graphvizAvailable();

/// Renders the graph to a PNG with `dot -Tpng`. Returns false, with the reason
/// in `error` (when not null), if `dot` is not installed or fails.
bool renderGraphPng(const VisualMemory& memory, const std::string& png_path, const GraphDotOptions& options = {},
                    std::string* error = nullptr);

}  // namespace vmnav
