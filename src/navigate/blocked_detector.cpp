#include "vmnav/navigate/blocked_detector.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void BlockedDetectorOptions::validate() const {
  internal::OptionErrors e("blocked detector options");
  e.require(std::isfinite(time) && time >= 0, "time", time, ">= 0 s, 0: off");
  e.require(std::isfinite(min_commanded) && min_commanded > 0, "min_commanded", min_commanded, "> 0 m");
  e.require(max_seen_fraction >= 0 && max_seen_fraction < 1, "max_seen_fraction", max_seen_fraction, "in [0, 1)");
  e.throwIfAny();
}

BlockedDetector::BlockedDetector(const BlockedDetectorOptions& options) : options_(options) { options_.validate(); }

std::optional<std::string> BlockedDetector::update(double t, double dt, int key, const PlanarState* estimate) {
  if (options_.time <= 0) return std::nullopt;
  commanded_ += last_v_ * dt;  // signed: the previous command acted during dt
  while (!samples_.empty() && t - samples_.front().time > 2 * options_.time) samples_.pop_front();
  if (!estimate) return std::nullopt;
  samples_.push_back({t, commanded_, key, *estimate});
  // The newest estimate at least `time` old, on the same target.
  std::size_t ref = samples_.size();
  for (std::size_t i = 0; i < samples_.size() && t - samples_[i].time >= options_.time; ++i)
    if (samples_[i].key == key) ref = i;
  if (ref == samples_.size()) return std::nullopt;
  const double commanded = std::abs(commanded_ - samples_[ref].commanded);  // net: a retreat and approach cancel
  if (commanded < options_.min_commanded) return std::nullopt;
  // The view stayed put over the whole window: every estimate since `ref` (on
  // this target) within the bound of this one. One wrong estimate at one end of
  // the window must not pass for a robot that did not move.
  double seen = 0.0;
  for (std::size_t i = ref; i < samples_.size(); ++i) {
    const Sample& m = samples_[i];
    if (m.key == key) seen = std::max(seen, std::hypot(estimate->s - m.state.s, estimate->y - m.state.y));
  }
  if (seen >= options_.max_seen_fraction * commanded) return std::nullopt;
  return "blocked: commanded " + formatValue(commanded) + " m in " + formatValue(t - samples_[ref].time) +
         " s, the view of key image " + std::to_string(key) + " moved " + formatValue(seen) +
         " m (an obstacle, wheels slipping?)";
}

}  // namespace vmnav
