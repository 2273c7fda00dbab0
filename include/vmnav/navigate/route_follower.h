#pragma once
/// @file
/// Following a visual route key image by key image (docs/design.md §2.5): the
/// target, when it counts as reached, and the odometric checks that go with it.

#include <string>

#include "vmnav/robot/drive.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/memory/visual_route.h"

namespace vmnav {

/// When an intermediate key image counts as reached.
enum class SwitchRule {
  /// s > -switch distance: the robot is about to pass the key pose (vmnav).
  kLongitudinal,
  /// The whole state is small: |(s, y, L theta)| <= switch distance, with L
  /// `heading_length` (the paper: "a key image is assumed to be reached when the
  /// state vector is smaller than a fixed threshold").
  kWholeState,
};

/// Options of RouteFollower.
struct RouteFollowerOptions {
  /// An intermediate key image is reached when s > -this (m); at most half the
  /// taught distance from the previous key image, so that close key images (in
  /// turns) are each followed.
  double switch_distance = 0.25;
  SwitchRule switch_rule = SwitchRule::kLongitudinal;  ///< see SwitchRule
  double heading_length = 0.3;  ///< SwitchRule::kWholeState: metres per radian of theta (m/rad)
  /// A key image linked to the previous one by the taught odometry counts as
  /// reached only after the wheels covered this fraction of the taught distance
  /// between them since the previous switch (departure `progress_check`); 0: no check.
  double min_progress_fraction = 0.5;
  /// In turns, regulate onto the arc through the previous and the target key
  /// image (departure `taught_arc`): curvature from the taught odometry between
  /// them, when it turned by at least `min_turn`. Off: the straight line Γ
  /// through the target key pose (the paper).
  bool follow_taught_curvature = true;
  double min_turn = 0.05;  ///< (rad)
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The route, the position of the target in it and what the taught odometry
/// says about the target.
class RouteFollower {
 public:
  /// Validates `options` (InputError). `memory` must outlive the follower.
  RouteFollower(const VisualMemory& memory, const RouteFollowerOptions& options = {});

  /// A new route; no target until setTarget().
  void setRoute(Route route);
  /// The route step at `position` becomes the target.
  void setTarget(int position);
  /// The wheels' distance to the target counts from `odometry`.
  void startTravel(const Odometry& odometry) { travel_start_ = odometry; }

  /// The route (empty before the first one).
  const Route& route() const { return route_; }
  /// Index of the target in the route (-1: none).
  int position() const { return position_; }
  /// The target key image id.
  int targetKey() const { return route_.steps[position_].key_id; }
  /// The target is the last key image of the route.
  bool finalTarget() const { return position_ + 1 >= route_.size(); }
  /// The route step at `position` follows the previous one on the same visual
  /// path, so that the taught odometry links them.
  bool linkedToPrevious(int position) const;
  /// The pose of the next route step's key image in the target's (taught odometry).
  PlanarPose nextInTarget() const;
  /// The taught distance from the previous key image to the target (m; 0 for the first).
  double taughtDistance() const { return taught_distance_; }
  /// Curvature of the taught arc into the target (1/m, left positive; 0: the
  /// straight line through the key pose).
  double curvature() const { return curvature_; }
  /// The switch distance for the target: switch_distance, at most half the
  /// taught distance from the previous key image (m).
  double switchDistance() const;
  /// Distance the wheels covered since startTravel() (m).
  double travelled(const Odometry& odometry) const;
  /// The distance covered (m) when the target is linked to the previous one and
  /// that is below min_progress_fraction of the taught distance: the target
  /// cannot be reached yet. Else a negative value.
  double tooEarlyTravel(const Odometry& odometry) const;
  /// The state `state` (relative to the target) reaches the target by the switch rule.
  bool reaches(const PlanarState& state) const;
  /// The wheels covered the taught distance to the target, less the switch
  /// distance (odometric progress, for the bearing baseline).
  bool reachedByOdometry(const Odometry& odometry) const;
  /// The options in use.
  const RouteFollowerOptions& options() const { return options_; }

 private:
  const VisualMemory& memory_;
  RouteFollowerOptions options_;
  Route route_;
  int position_ = -1;
  double taught_distance_ = 0.0;
  double curvature_ = 0.0;
  Odometry travel_start_;
};

}  // namespace vmnav
