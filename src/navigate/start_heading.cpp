#include "vmnav/navigate/start_heading.h"

#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void StartHeadingOptions::validate() const {
  internal::OptionErrors e("start heading options");
  e.require(std::isfinite(turn_threshold) && turn_threshold >= 0 && turn_threshold < M_PI, "turn_threshold",
            turn_threshold, "in [0, pi) rad, 0: never turn");
  e.require(std::isfinite(turn_tolerance) && turn_tolerance > 0 &&
                (turn_threshold == 0 || turn_tolerance <= turn_threshold),
            "turn_tolerance", turn_tolerance, "> 0 rad and <= turn_threshold");
  e.require(std::isfinite(turn_timeout) && turn_timeout > 0, "turn_timeout", turn_timeout, "> 0 s");
  e.require(std::isfinite(max_gap) && max_gap > 0, "max_gap", max_gap, "> 0 rad");
  e.throwIfAny();
}

StartHeading::StartHeading(const StartHeadingOptions& options) : options_(options) { options_.validate(); }

void StartHeading::measured(double heading, const Odometry& odometry) {
  if (!options_.enabled || !std::isfinite(heading)) {
    valid_ = false;
    return;
  }
  heading_ = wrapAngle(heading);
  odometry_ = odometry;
  valid_ = true;
}

double StartHeading::carried(const Odometry& odometry) const {
  // The robot's yaw in the key frame grows with its own counter-clockwise turn.
  return wrapAngle(heading_ + wrapAngle(odometry.oPr.yaw - odometry_.oPr.yaw));
}

bool StartHeading::needsTurn(const Odometry& odometry) const {
  return valid_ && options_.turn_threshold > 0 && std::abs(carried(odometry)) > options_.turn_threshold;
}

}  // namespace vmnav
