#include "vmnav/navigate/dead_reckoning.h"

#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void DeadReckoningOptions::validate() const {
  internal::OptionErrors e("dead reckoning options");
  e.require(std::isfinite(max_distance) && max_distance >= 0, "max_distance", max_distance, ">= 0 m, 0: off");
  e.throwIfAny();
}

DeadReckoning::DeadReckoning(const DeadReckoningOptions& options) : options_(options) { options_.validate(); }

void DeadReckoning::measured(const PlanarState& state, const Odometry& odometry, double time) {
  pose_ = {state.s, state.y, state.theta};
  odometry_ = odometry;
  valid_ = true;
  travel_ = 0.0;
  time_ = time;
}

PlanarState DeadReckoning::predictedAt(const Odometry& odometry) const {
  const PlanarPose p = compose(pose_, between(odometry_.oPr, odometry.oPr));
  return {p.x, p.y, p.yaw};
}

void DeadReckoning::propagate(const Odometry& odometry) {
  if (!valid_) return;
  const PlanarPose d = between(odometry_.oPr, odometry.oPr);
  pose_ = compose(pose_, d);
  odometry_ = odometry;
  travel_ += std::sqrt(d.x * d.x + d.y * d.y);
}

void DeadReckoning::restart(const PlanarState& state) {
  pose_ = {state.s, state.y, state.theta};
  valid_ = true;
  travel_ = 0.0;
}

void DeadReckoning::carry(const PlanarState& state, const Odometry& odometry, double travel, double time) {
  pose_ = {state.s, state.y, state.theta};
  odometry_ = odometry;
  valid_ = true;
  travel_ = travel;
  time_ = time;
}

void DeadReckoning::transfer(const PlanarPose& kPn, bool keep) {
  pose_ = compose(inverse(kPn), pose_);
  valid_ = valid_ && keep;
}

bool DeadReckoning::expire(double time, double max_age) {
  if (!valid_ || time - time_ <= max_age) return false;
  valid_ = false;
  return true;
}

}  // namespace vmnav
