#include "vmnav/eval/trial_world_change.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "eval/portable_draws_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

using eval_internal::pick;
using eval_internal::splitmix64;
using eval_internal::symmetric;
using eval_internal::unit;

/// The first `k` of a portable Fisher-Yates shuffle of 0..n-1.
std::vector<int> choose(std::mt19937_64& rng, std::size_t n, std::size_t k) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  k = std::min(k, n);
  for (std::size_t i = 0; i < k; ++i) std::swap(all[i], all[i + pick(rng, n - i)]);
  all.resize(k);
  return all;
}

std::size_t share(double fraction, std::size_t n) {
  return static_cast<std::size_t>(std::lround(fraction * static_cast<double>(n)));
}

/// Distance from the footprint of `b` (a rotated rectangle) to the point `p` (m).
double distanceToBox(const Box& b, const Eigen::Vector2d& p) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const Eigen::Vector2d d = p - b.center;
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d out((std::abs(local.x()) - 0.5 * b.size.x()), (std::abs(local.y()) - 0.5 * b.size.y()));
  return Eigen::Vector2d(std::max(out.x(), 0.0), std::max(out.y(), 0.0)).norm();
}

bool clearOfPaths(const Box& b, const TeachGroundTruth& truth, double clearance) {
  for (const auto& [path, poses] : truth.trajectories)
    for (const StampedPose& p : poses)
      if (distanceToBox(b, {p.wMr[0][3], p.wMr[1][3]}) < clearance) return false;
  return true;
}

}  // namespace

std::string toString(ChangeLevel level) {
  switch (level) {
    case ChangeLevel::kNone: return "none";
    case ChangeLevel::kMild: return "mild";
    case ChangeLevel::kModerate: return "moderate";
    case ChangeLevel::kStrong: return "strong";
  }
  return "none";
}

ChangeLevel parseChangeLevel(const std::string& text, const std::string& option) {
  for (ChangeLevel l : {ChangeLevel::kNone, ChangeLevel::kMild, ChangeLevel::kModerate, ChangeLevel::kStrong})
    if (text == toString(l)) return l;
  throw InputError(option, "", "unknown change level '" + text + "' (none, mild, moderate, strong)");
}

ChangeLevelSpec ChangeLevelSpec::of(ChangeLevel level) {
  ChangeLevelSpec s;
  const double deg = M_PI / 180.0;
  switch (level) {
    case ChangeLevel::kNone: break;
    case ChangeLevel::kMild:
      s = {0.1, 0, 0.3, 0.15, 10 * deg, 0, 1, 0.8, 0.9, s.path_clearance};
      break;
    case ChangeLevel::kModerate:
      s = {0.3, 1, 0.6, 0.3, 20 * deg, 1, 1, 0.6, 0.75, s.path_clearance};
      break;
    case ChangeLevel::kStrong:
      s = {0.6, 2, 1.0, 0.5, 45 * deg, 2, 2, 0.5, 0.6, s.path_clearance};
      break;
  }
  return s;
}

std::uint64_t changeSeed(std::uint64_t seed, int index) {
  // The trials' mix (trialSeed) of another base: a stream apart from the draw's.
  return splitmix64(splitmix64(seed ^ 0xC4A3E1B2D5F60789ULL) ^
                    (static_cast<std::uint64_t>(index) * 0xD1B54A32D192ED03ULL));
}

WorldChange drawWorldChange(const World& world, const TeachGroundTruth& truth, ChangeLevel level,
                            std::mt19937_64& rng) {
  WorldChange c;
  c.source = "change level " + toString(level);
  if (level == ChangeLevel::kNone) return c;
  const ChangeLevelSpec s = ChangeLevelSpec::of(level);
  // Posters: some taken down, pairs of the others swapped.
  c.remove_posters = choose(rng, world.posters.size(), share(s.posters_removed, world.posters.size()));
  std::sort(c.remove_posters.begin(), c.remove_posters.end());
  std::vector<int> kept;
  for (int i = 0; i < static_cast<int>(world.posters.size()); ++i)
    if (!std::binary_search(c.remove_posters.begin(), c.remove_posters.end(), i)) kept.push_back(i);
  const std::vector<int> swapped = choose(rng, kept.size(), 2 * static_cast<std::size_t>(s.poster_swaps));
  for (std::size_t i = 0; i + 1 < swapped.size(); i += 2) c.swap_posters.emplace_back(kept[swapped[i]], kept[swapped[i + 1]]);
  // Boxes: some moved and turned, never onto a taught path (up to 10 draws each).
  for (int i : choose(rng, world.boxes.size(), share(s.boxes_moved, world.boxes.size()))) {
    for (int attempt = 0; attempt < 10; ++attempt) {
      BoxMove m;
      m.index = i;
      const double r = s.max_box_shift * std::sqrt(unit(rng)), a = 2 * M_PI * unit(rng);
      m.by = {r * std::cos(a), r * std::sin(a)};
      m.turn = symmetric(rng, s.max_box_turn);
      Box moved = world.boxes[i];
      moved.center += m.by;
      moved.yaw += m.turn;
      if (clearOfPaths(moved, truth, s.path_clearance) || !clearOfPaths(world.boxes[i], truth, s.path_clearance)) {
        c.move_boxes.push_back(m);
        break;
      }
    }
  }
  // Lights: some off, some of the others dimmed; the ambient level lowered.
  const std::vector<int> lights =
      choose(rng, world.lights.size(), static_cast<std::size_t>(s.lights_off + s.lights_dimmed));
  for (std::size_t k = 0; k < lights.size(); ++k) {
    if (static_cast<int>(k) < s.lights_off) c.lights_off.push_back(lights[k]);
    else c.dim_lights.push_back({lights[k], s.dim_factor});
  }
  c.ambient = world.ambient * s.ambient_factor;
  return c;
}

}  // namespace vmnav
