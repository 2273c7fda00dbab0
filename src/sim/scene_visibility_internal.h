#pragma once
// Private: which scene items a view draws, and in which order (docs/design.md §7).
// Pure CPU work on the items' bounding boxes.

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sim/scene_builder_internal.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace sim_internal {

/// Per item, 1 when it is hidden behind a single wall as seen from the camera
/// centre `wtc` (m, world frame). Conservative: the segments from `wtc` to all 8
/// corners of the item's box cross the same wall's centre rectangle.
void hiddenBehindWalls(const std::vector<SceneItem>& items, const std::vector<Wall>& walls,
                       const Eigen::Vector3d& wtc, std::vector<char>& hidden);

/// The items to draw in a pinhole view at `cMw` (rotation cRw, translation ctw, m)
/// whose normalized image spans |x| <= xmax, |y| <= ymax: those not `hidden`
/// whose box is not wholly outside one side of the frustum or nearer than
/// `near_clip` (m), as (squared distance from the camera centre to the box (m^2),
/// item index), nearest first.
void frontToBack(const std::vector<SceneItem>& items, const std::vector<char>& hidden, const Eigen::Matrix3d& cRw,
                 const Eigen::Vector3d& ctw, double xmax, double ymax, double near_clip,
                 std::vector<std::pair<double, int>>& order);

}  // namespace sim_internal
}  // namespace vmnav
