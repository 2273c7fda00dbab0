#include "vmnav/navigate/route_start.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void RouteStartOptions::validate() const {
  internal::OptionErrors e("RouteStartOptions");
  e.require(inlier_ratio > 0.0 && inlier_ratio <= 1.0, "inlier_ratio", inlier_ratio, "in (0, 1]");
  e.require(min_inliers >= 4, "min_inliers", min_inliers, ">= 4");
  e.require(score_margin >= 0.0 && std::isfinite(score_margin), "score_margin", score_margin, "finite and >= 0");
  e.throwIfAny();
}

RouteStart chooseRouteStart(const VisualMemory& memory, const LocalizationResult& localization, int goal_id,
                            const RouteStartOptions& options) {
  if (!localization.found) throw InputError("", "localization", "no key image was found: no route start");
  RouteStart best;
  best.key_id = localization.key_id;
  best.route = memory.planRoute(localization.key_id, goal_id);
  if (!options.enabled) return best;
  const auto& cands = localization.candidates;
  const auto it = std::find_if(cands.begin(), cands.end(),
                               [&](const LocalizationCandidate& c) { return c.key_id == localization.key_id; });
  if (it == cands.end()) return best;
  const LocalizationCandidate* answer = &*it;
  for (const LocalizationCandidate& c : cands) {
    if (&c == answer || !c.verified) continue;
    if (c.inliers < options.min_inliers || c.inliers < options.inlier_ratio * answer->inliers) continue;
    if (c.global_score < answer->global_score - options.score_margin) continue;
    ++best.alternatives;
    Route r = memory.planRoute(c.key_id, goal_id);
    if (!r.found) continue;
    if (!best.route.found || r.cost < best.route.cost) {
      best.key_id = c.key_id;
      best.route = std::move(r);
      best.changed = true;
    }
  }
  return best;
}

}  // namespace vmnav
