#include "sim/scene_visibility_internal.h"

#include <algorithm>
#include <cmath>

namespace vmnav {
namespace sim_internal {
namespace {

using Vec3 = Eigen::Vector3d;

/// True when the segment from c to p crosses the centre plane of a wall (within
/// its length and height) strictly before p.
bool blocked(const Wall& w, const Vec3& c, const Vec3& p) {
  const Eigen::Vector2d c2(c.x(), c.y()), d2(p.x() - c.x(), p.y() - c.y()), e = w.b - w.a;
  const double den = d2.x() * e.y() - d2.y() * e.x();
  if (std::abs(den) < 1e-12) return false;
  const Eigen::Vector2d ac = w.a - c2;
  const double t = (ac.x() * e.y() - ac.y() * e.x()) / den;   // along c -> p
  const double u = (ac.x() * d2.y() - ac.y() * d2.x()) / den;  // along a -> b
  if (!(t > 1e-6 && t < 1.0 - 1e-6 && u > 1e-6 && u < 1.0 - 1e-6)) return false;
  const double z = c.z() + t * (p.z() - c.z());
  return z > 1e-6 && z < w.height - 1e-6;
}

/// Corner k (0-7) of an item's bounding box.
Vec3 corner(const SceneItem& it, int k) {
  return Vec3((k & 1) ? it.hi.x() : it.lo.x(), (k & 2) ? it.hi.y() : it.lo.y(), (k & 4) ? it.hi.z() : it.lo.z());
}

}  // namespace

void hiddenBehindWalls(const std::vector<SceneItem>& items, const std::vector<Wall>& walls, const Vec3& wtc,
                       std::vector<char>& hidden) {
  hidden.assign(items.size(), 0);
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (const Wall& w : walls) {
      bool all = true;
      for (int k = 0; k < 8 && all; ++k) all = blocked(w, wtc, corner(items[i], k));
      if (all) {
        hidden[i] = 1;
        break;
      }
    }
  }
}

void frontToBack(const std::vector<SceneItem>& items, const std::vector<char>& hidden, const Eigen::Matrix3d& cRw,
                 const Vec3& ctw, double xmax, double ymax, double near_clip,
                 std::vector<std::pair<double, int>>& order) {
  const Vec3 wtc = -cRw.transpose() * ctw;
  order.clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const SceneItem& it = items[i];
    if (hidden[i]) continue;
    int out_l = 0, out_r = 0, out_t = 0, out_b = 0, out_n = 0;
    for (int k = 0; k < 8; ++k) {
      const Vec3 c = cRw * corner(it, k) + ctw;
      out_n += c.z() < near_clip;
      out_l += c.x() < -xmax * c.z();
      out_r += c.x() > xmax * c.z();
      out_t += c.y() < -ymax * c.z();
      out_b += c.y() > ymax * c.z();
    }
    if (out_n == 8 || out_l == 8 || out_r == 8 || out_t == 8 || out_b == 8) continue;
    const Vec3 closest = wtc.cwiseMax(it.lo).cwiseMin(it.hi);
    order.emplace_back((closest - wtc).squaredNorm(), static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
}

}  // namespace sim_internal
}  // namespace vmnav
