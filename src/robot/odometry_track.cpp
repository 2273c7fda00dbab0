#include "vmnav/robot/odometry_track.h"

#include <algorithm>
#include <cmath>

#include "vmnav/core/error.h"

namespace vmnav {

OdometryTrack::OdometryTrack(std::vector<Odometry> samples, const std::string& source)
    : samples_(std::move(samples)) {
  if (samples_.empty()) throw InputError(source, "", "no odometry sample");
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Odometry& o = samples_[i];
    const std::string field = "sample " + std::to_string(i);
    if (!std::isfinite(o.timestamp) || !std::isfinite(o.oPr.x) || !std::isfinite(o.oPr.y) ||
        !std::isfinite(o.oPr.yaw))
      throw InputError(source, field, "must be finite, got t = " + formatValue(o.timestamp) + " s, (" +
                                          formatValue(o.oPr.x) + " m, " + formatValue(o.oPr.y) + " m, " +
                                          formatValue(o.oPr.yaw) + " rad)");
    if (i > 0 && !(o.timestamp > samples_[i - 1].timestamp))
      throw InputError(source, field, "timestamps must increase: " + formatValue(o.timestamp) +
                                          " s is not after " + formatValue(samples_[i - 1].timestamp) + " s");
  }
}

std::optional<Odometry> OdometryTrack::at(double t) const {
  if (!(t >= start() && t <= end())) return std::nullopt;
  // First sample at or after t.
  const auto b = std::lower_bound(samples_.begin(), samples_.end(), t,
                                  [](const Odometry& o, double time) { return o.timestamp < time; });
  if (b->timestamp == t) return *b;
  const Odometry& o0 = *std::prev(b);
  const Odometry& o1 = *b;
  const double s = (t - o0.timestamp) / (o1.timestamp - o0.timestamp);  // in (0, 1)
  Odometry o;
  o.timestamp = t;
  o.oPr.x = o0.oPr.x + s * (o1.oPr.x - o0.oPr.x);
  o.oPr.y = o0.oPr.y + s * (o1.oPr.y - o0.oPr.y);
  o.oPr.yaw = wrapAngle(o0.oPr.yaw + s * wrapAngle(o1.oPr.yaw - o0.oPr.yaw));
  return o;
}

}  // namespace vmnav
