#include "vmnav/navigate/route_follower.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void RouteFollowerOptions::validate() const {
  internal::OptionErrors e("route follower options");
  e.require(std::isfinite(switch_distance) && switch_distance >= 0 && switch_distance < 2, "switch_distance",
            switch_distance, "in [0, 2) m");
  e.require(std::isfinite(heading_length) && heading_length >= 0, "heading_length", heading_length, ">= 0 m/rad");
  e.require(std::isfinite(min_progress_fraction) && min_progress_fraction >= 0 && min_progress_fraction <= 1,
            "min_progress_fraction", min_progress_fraction, "in [0, 1]");
  e.require(std::isfinite(min_turn) && min_turn >= 0, "min_turn", min_turn, ">= 0 rad");
  e.throwIfAny();
}

RouteFollower::RouteFollower(const VisualMemory& memory, const RouteFollowerOptions& options)
    : memory_(memory), options_(options) {
  options_.validate();
}

void RouteFollower::setRoute(Route route) {
  route_ = std::move(route);
  position_ = -1;
}

void RouteFollower::setTarget(int position) {
  position_ = position;
  const KeyImage& key = memory_.keyImage(route_.steps[position_].key_id);
  taught_distance_ = position_ == 0 ? 0.0 : key.odo_from_previous.head<2>().norm();
  curvature_ = 0.0;
  if (options_.follow_taught_curvature && linkedToPrevious(position_)) {
    const double turn = key.odo_from_previous.z();
    const double chord = key.odo_from_previous.head<2>().norm();
    if (std::abs(turn) >= options_.min_turn && chord > 0.05) curvature_ = 2.0 * std::sin(turn / 2.0) / chord;
  }
}

bool RouteFollower::linkedToPrevious(int position) const {
  if (position <= 0 || position >= route_.size()) return false;
  const RouteStep& prev = route_.steps[position - 1];
  const RouteStep& cur = route_.steps[position];
  return prev.path_id == cur.path_id && prev.index + 1 == cur.index;
}

PlanarPose RouteFollower::nextInTarget() const {
  const Eigen::Vector3d& d = memory_.keyImage(route_.steps[position_ + 1].key_id).odo_from_previous;
  return {d.x(), d.y(), d.z()};
}

double RouteFollower::switchDistance() const {
  return taught_distance_ > 0 ? std::min(options_.switch_distance, 0.5 * taught_distance_)
                              : options_.switch_distance;
}

double RouteFollower::travelled(const Odometry& odometry) const {
  return std::hypot(odometry.oPr.x - travel_start_.oPr.x, odometry.oPr.y - travel_start_.oPr.y);
}

double RouteFollower::tooEarlyTravel(const Odometry& odometry) const {
  if (options_.min_progress_fraction <= 0 || !linkedToPrevious(position_)) return -1.0;
  const double d = travelled(odometry);
  return d < options_.min_progress_fraction * taught_distance_ ? d : -1.0;
}

bool RouteFollower::reaches(const PlanarState& state) const {
  const double sd = switchDistance();
  if (options_.switch_rule == SwitchRule::kWholeState) {
    const double l = options_.heading_length;
    return std::sqrt(state.s * state.s + state.y * state.y + l * l * state.theta * state.theta) <= sd;
  }
  return state.s > -sd;
}

bool RouteFollower::reachedByOdometry(const Odometry& odometry) const {
  return travelled(odometry) >= taught_distance_ - switchDistance();
}

}  // namespace vmnav
