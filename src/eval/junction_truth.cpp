#include "vmnav/eval/junction_truth.h"

#include <cmath>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {
namespace {

std::string endLabel(const VisualMemory& memory, int key_id) {
  const KeyImage& k = memory.keyImage(key_id);
  const VisualPath& p = memory.path(k.path_id);
  return (p.name.empty() ? "path" + std::to_string(p.id) : p.name) + "[" + std::to_string(k.index) + "]";
}

}  // namespace

void JunctionTruthOptions::validate() const {
  internal::OptionErrors e("junction truth options");
  e.require(std::isfinite(max_distance) && max_distance > 0, "max_distance", max_distance, "must be > 0");
  e.require(std::isfinite(max_heading) && max_heading > 0 && max_heading <= M_PI, "max_heading", max_heading,
            "must be in (0, pi]");
  e.throwIfAny();
}

std::vector<JunctionTruth> checkJunctions(const VisualMemory& memory, const TeachGroundTruth& truth,
                                          const JunctionTruthOptions& options) {
  options.validate();
  std::vector<JunctionTruth> out;
  for (const Junction& j : memory.junctions()) {
    JunctionTruth t;
    t.junction = j;
    t.label = endLabel(memory, j.from) + " -> " + endLabel(memory, j.to);
    const auto a = truth.key_images.find(j.from), b = truth.key_images.find(j.to);
    if (a != truth.key_images.end() && b != truth.key_images.end()) {
      const Pose2D& f = a->second.wPr;
      const Pose2D& g = b->second.wPr;
      const double dx = f.x - g.x, dy = f.y - g.y;
      t.known = true;
      t.distance_m = std::hypot(dx, dy);
      t.heading_rad = wrapAngle(f.yaw - g.yaw);
      t.true_s = std::cos(g.yaw) * dx + std::sin(g.yaw) * dy;
      t.true_y = -std::sin(g.yaw) * dx + std::cos(g.yaw) * dy;
      t.wrong = t.distance_m > options.max_distance || std::abs(t.heading_rad) > options.max_heading;
    }
    out.push_back(t);
  }
  return out;
}

int countWrongJunctions(const std::vector<JunctionTruth>& checks) {
  int n = 0;
  for (const JunctionTruth& c : checks) n += c.wrong;
  return n;
}

}  // namespace vmnav
