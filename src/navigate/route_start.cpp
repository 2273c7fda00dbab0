#include "vmnav/navigate/route_start.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vmnav/core/error.h"

namespace vmnav {

void RouteStartOptions::validate() const {
  std::ostringstream bad;
  auto add = [&](const char* field, const std::string& value, const char* rule) {
    if (bad.tellp() > 0) bad << "; ";
    bad << field << " = " << value << " " << rule;
  };
  if (!(inlier_ratio > 0.0 && inlier_ratio <= 1.0)) add("inlier_ratio", formatValue(inlier_ratio), "must be in (0, 1]");
  if (min_inliers < 4) add("min_inliers", std::to_string(min_inliers), "must be >= 4");
  if (!(score_margin >= 0.0 && std::isfinite(score_margin)))
    add("score_margin", formatValue(score_margin), "must be finite and >= 0");
  if (bad.tellp() > 0) throw InputError("", "RouteStartOptions", bad.str());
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
