#include "vmnav/navigate/rejected_estimates.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "vmnav/core/error.h"

namespace vmnav {

bool statesAgree(const PlanarState& a, const PlanarState& b, double position_tolerance, double heading_tolerance) {
  return std::abs(a.s - b.s) <= position_tolerance && std::abs(a.y - b.y) <= position_tolerance &&
         std::abs(std::remainder(a.theta - b.theta, 2 * M_PI)) <= heading_tolerance;
}

void RejectedEstimatesOptions::validate() const {
  std::ostringstream bad;
  auto add = [&](const char* field, const std::string& value, const char* rule) {
    if (bad.tellp() > 0) bad << "; ";
    bad << field << " = " << value << " " << rule;
  };
  if (override_frames < 1) add("override_frames", std::to_string(override_frames), "must be >= 1");
  if (!(max_override_offset > 0 && std::isfinite(max_override_offset)))
    add("max_override_offset", formatValue(max_override_offset), "must be finite and > 0 m");
  if (max_families < 1) add("max_families", std::to_string(max_families), "must be >= 1");
  if (bad.tellp() > 0) throw InputError("", "RejectedEstimatesOptions", bad.str());
}

RejectedEstimates::RejectedEstimates(const RejectedEstimatesOptions& options) : options_(options) {
  options_.validate();
}

bool RejectedEstimates::add(const PlanarState& estimate, const PlanarState& reference, double position_tolerance,
                            double heading_tolerance, bool may_override) {
  const PlanarState offset{estimate.s - reference.s, estimate.y - reference.y,
                           std::remainder(estimate.theta - reference.theta, 2 * M_PI)};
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
