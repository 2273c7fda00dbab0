#include "vmnav/navigate/rejected_estimates.h"

#include <algorithm>
#include <cmath>
#include "core/option_errors_internal.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

bool statesAgree(const PlanarState& a, const PlanarState& b, double position_tolerance, double heading_tolerance) {
  return std::abs(a.s - b.s) <= position_tolerance && std::abs(a.y - b.y) <= position_tolerance &&
         std::abs(wrapAngle(a.theta - b.theta)) <= heading_tolerance;
}

void RejectedEstimatesOptions::validate() const {
  internal::OptionErrors e("rejected estimates options");
  e.require(override_frames >= 1, "override_frames", override_frames, ">= 1");
  e.require(max_override_offset > 0, "max_override_offset", max_override_offset, "> 0 m, inf: no bound");
  e.require(max_families >= 1, "max_families", max_families, ">= 1");
  e.throwIfAny();
}

RejectedEstimates::RejectedEstimates(const RejectedEstimatesOptions& options) : options_(options) {
  options_.validate();
}

bool RejectedEstimates::add(const PlanarState& estimate, const PlanarState& reference, double position_tolerance,
                            double heading_tolerance, bool may_override) {
  const PlanarState offset{estimate.s - reference.s, estimate.y - reference.y,
                           wrapAngle(estimate.theta - reference.theta)};
  auto agrees = [&](const Family& f) { return statesAgree(f.offset, offset, position_tolerance, heading_tolerance); };
  auto it = std::find_if(families_.begin(), families_.end(), agrees);
  if (it == families_.end()) {
    if (static_cast<int>(families_.size()) >= options_.max_families) families_.erase(families_.begin());
    it = families_.insert(families_.end(), Family{});
  }
  it->offset = offset;
  ++it->count;
  const bool near = std::abs(offset.s) <= options_.max_override_offset &&
                    std::abs(offset.y) <= options_.max_override_offset;
  return it->count >= options_.override_frames && near && may_override;
}

}  // namespace vmnav
