#pragma once
/// @file
/// A visual route: the key images to follow from a start to a goal key image, as
/// the concatenation of visual path subsets (paper §2.2, operator ⊕).

#include <string>
#include <vector>

namespace vmnav {

/// One key image of a route.
struct RouteStep {
  int key_id = -1;   ///< key image id
  int path_id = -1;  ///< the visual path it belongs to
  int index = -1;    ///< its index in that path
};

/// A maximal run of consecutive key images of one visual path inside a route:
/// key images from `first_index` to `last_index` (inclusive, increasing) of `path_id`.
struct RouteSegment {
  int path_id = -1;      ///< the visual path
  int first_index = -1;  ///< index in the path of the segment's first key image
  int last_index = -1;   ///< index in the path of its last key image (>= first_index)
  int first_step = -1;  ///< index in Route::steps of the segment's first key image
  /// Number of key images in the segment.
  int size() const { return last_index - first_index + 1; }
};

/// Result of VisualMemory::planRoute().
///
/// When `found`, `steps` runs from the start key image to the goal key image
/// (both included) along graph edges, and `segments` splits it into path subsets:
/// `steps` is exactly the concatenation (⊕) of the segments' key images, in order.
/// Two consecutive segments are joined by a junction edge.
struct Route {
  bool found = false;               ///< a route exists
  std::vector<RouteStep> steps;     ///< key images to reach, in order (empty when not found)
  std::vector<RouteSegment> segments;  ///< the path subsets, in order
  double cost = 0.0;                ///< sum of edge weights (number of transitions for unit weights)
  std::string reason;               ///< why not found (empty when found)
  /// Number of key images in the route.
  int size() const { return static_cast<int>(steps.size()); }
};

}  // namespace vmnav
