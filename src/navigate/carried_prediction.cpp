#include "vmnav/navigate/carried_prediction.h"

#include <algorithm>
#include <cmath>

namespace vmnav {

std::optional<PlanarPose> taughtPoseBetween(const VisualMemory& memory, int from_key, int to_key, double* length) {
  const KeyImage& a = memory.keyImage(from_key);
  const KeyImage& b = memory.keyImage(to_key);
  if (a.path_id != b.path_id) return std::nullopt;
  // The later key image in the earlier one's frame, then inverted if needed.
  const VisualPath& path = memory.path(a.path_id);
  const int lo = std::min(a.index, b.index), hi = std::max(a.index, b.index);
  PlanarPose loPhi;
  double l = 0.0;
  for (int i = lo + 1; i <= hi; ++i) {
    const Eigen::Vector3d& d = memory.keyImage(path.key_ids[i]).odo_from_previous;
    loPhi = compose(loPhi, PlanarPose{d.x(), d.y(), d.z()});
    l += d.head<2>().norm();
  }
  if (length) *length = l;
  return a.index <= b.index ? loPhi : inverse(loPhi);
}

void CarriedPrediction::keep(int key_id, const PlanarState& state, const Odometry& odometry, double travel) {
  valid_ = true;
  key_id_ = key_id;
  state_ = state;
  odometry_ = odometry;
  travel_ = travel;
}

std::optional<PlanarState> CarriedPrediction::in(const VisualMemory& memory, int key_id, const Odometry& odometry,
                                                 double* travel) const {
  if (!valid_) return std::nullopt;
  const std::optional<PlanarPose> aPb = taughtPoseBetween(memory, key_id_, key_id);
  if (!aPb) return std::nullopt;
  const PlanarPose moved = between(odometry_.oPr, odometry.oPr);
  const PlanarPose aPr = compose(PlanarPose{state_.s, state_.y, state_.theta}, moved);
  const PlanarPose bPr = compose(inverse(*aPb), aPr);
  if (travel) *travel = travel_ + std::hypot(moved.x, moved.y);
  return PlanarState{bPr.x, bPr.y, bPr.yaw};
}

}  // namespace vmnav
