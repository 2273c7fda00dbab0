#include "vmnav/navigate/repeated_estimates.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/option_errors_internal.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

namespace {

/// The median of `v` (not empty; reordered).
double medianOf(std::vector<double>& v) {
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double upper = v[h];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + h));
}

/// 1.4826 × the median absolute deviation of `v` about `centre`: the standard
/// deviation of a Gaussian sample, robust to a minority of outliers.
double robustScatter(const std::vector<double>& v, double centre) {
  std::vector<double> d;
  d.reserve(v.size());
  for (double x : v) d.push_back(std::abs(x - centre));
  return 1.4826 * medianOf(d);
}

}  // namespace

void RepeatedEstimatesOptions::validate() const {
  internal::OptionErrors e("repeated estimates options");
  e.require(count >= 0, "count", count, ">= 0, 0: off");
  e.require(min_count >= 1 && (count == 0 || min_count <= count), "min_count", min_count,
            ">= 1 and <= count when count > 0");
  e.require(std::isfinite(max_travel) && max_travel > 0, "max_travel", max_travel, "> 0 m");
  e.throwIfAny();
}

RepeatedEstimates::RepeatedEstimates(const RepeatedEstimatesOptions& options) : options_(options) {
  options_.validate();
}

void RepeatedEstimates::add(const PlanarState& state, const Odometry& odometry) {
  if (options_.count <= 0) return;
  if (!std::isfinite(state.s) || !std::isfinite(state.y) || !std::isfinite(state.theta)) return;
  kept_.push_back({state, odometry});
  while (static_cast<int>(kept_.size()) > options_.count) kept_.pop_front();
}

RepeatedEstimate RepeatedEstimates::at(const Odometry& odometry) const {
  RepeatedEstimate r;
  std::vector<double> s, y, theta;
  for (const Kept& k : kept_) {
    // Where the robot is now, seen from where it was at the estimate.
    const PlanarPose moved = between(k.odometry.oPr, odometry.oPr);
    if (std::hypot(moved.x, moved.y) > options_.max_travel) continue;
    const PlanarPose now = compose(PlanarPose{k.state.s, k.state.y, k.state.theta}, moved);
    s.push_back(now.x);
    y.push_back(now.y);
    theta.push_back(now.yaw);
  }
  r.count = static_cast<int>(s.size());
  if (r.count == 0) return r;
  // The headings are within a few degrees of each other on one key image: their
  // median about the first one avoids the wrap.
  const double theta0 = theta.front();
  for (double& t : theta) t = theta0 + wrapAngle(t - theta0);
  r.median = {medianOf(s), medianOf(y), wrapAngle(medianOf(theta))};
  r.scatter_s = robustScatter(s, r.median.s);
  r.scatter_y = robustScatter(y, r.median.y);
  return r;
}

}  // namespace vmnav
