#pragma once
/// @file
/// Where a route starts after a localization: the localizer's answer, or a
/// near-equally supported candidate with a cheaper route to the goal.
///
/// Key images of two paths taught through the same place look alike from there,
/// the more so with an omnidirectional camera, whose global descriptor is
/// invariant to the heading: a path taught in the opposite direction, or another
/// path's end at this one's start. The global descriptor then decides between
/// them on little evidence (and a change of lighting moves it more than the
/// geometry), yet the routes from them can differ by the whole memory. Every
/// candidate the geometry supports about as well as the answer explains the view;
/// of these, the one with the cheapest route to the goal is the start.

#include <string>

#include "vmnav/memory/localizer.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/memory/visual_route.h"

namespace vmnav {

/// Options of chooseRouteStart().
struct RouteStartOptions {
  /// Consider the alternatives at all (false: the route starts at the answer).
  bool enabled = true;
  /// A verified candidate is an alternative when it has at least this fraction of
  /// the answer's homography inliers (in (0, 1]) ...
  double inlier_ratio = 0.8;
  /// ... at least `min_inliers` of them ...
  int min_inliers = 15;
  /// ... and a global descriptor score at most this below the answer's (>= 0).
  double score_margin = 0.1;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The chosen start and its route.
struct RouteStart {
  int key_id = -1;        ///< key image the route starts at (-1: no route)
  Route route;            ///< the route from it to the goal (not `found`: why, from the answer)
  int alternatives = 0;   ///< candidates considered besides the answer
  bool changed = false;   ///< the start is not the localizer's answer
};

/// Plans the route to `goal_id` from the localizer's answer and from each
/// alternative (see RouteStartOptions), and keeps the route of least cost; on a
/// tie, the candidate ranked first by the localizer. `localization` must be
/// `found`. Candidates with no route to the goal are skipped; when none has one,
/// the answer's unfound route is returned (with its reason).
RouteStart chooseRouteStart(const VisualMemory& memory, const LocalizationResult& localization, int goal_id,
                            const RouteStartOptions& options = {});

}  // namespace vmnav
