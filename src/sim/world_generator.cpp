#include "vmnav/sim/world_generator.h"

#include "core/option_errors_internal.h"

#include <cstdio>
#include <sstream>

#include "sim/world_generator_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/scene_writer.h"

namespace vmnav {

std::string worldStyleName(WorldStyle style) {
  switch (style) {
    case WorldStyle::kOffice: return "office";
    case WorldStyle::kCorridor: return "corridor";
    case WorldStyle::kLab: return "lab";
    case WorldStyle::kFlat: return "flat";
  }
  return "?";
}

WorldStyle parseWorldStyle(const std::string& name, const std::string& option) {
  for (WorldStyle s : {WorldStyle::kOffice, WorldStyle::kCorridor, WorldStyle::kLab, WorldStyle::kFlat})
    if (worldStyleName(s) == name) return s;
  throw InputError(option, "", "unknown style '" + name + "' (office, corridor, lab, flat)");
}

void WorldGeneratorOptions::validate() const {
  internal::OptionErrors e("WorldGeneratorOptions");
  const int s = static_cast<int>(style);
  e.require(s >= 0 && s <= 3, "style", s, "one of office, corridor, lab, flat");
  e.require(std::isfinite(min_total_length) && min_total_length >= 0 && min_total_length <= 150,
            "min_total_length", min_total_length, "in [0, 150] m");
  e.require(max_attempts >= 1 && max_attempts <= 10000, "max_attempts", max_attempts, "in [1, 10000]");
  e.throwIfAny();
}

double GeneratedWorld::totalLength() const {
  double total = 0.0;
  for (const TaughtPath& p : paths) total += pathLength(p);
  return total;
}

std::string GeneratedWorld::report() const {
  std::ostringstream os;
  char buf[160];
  std::snprintf(buf, sizeof buf, "style %s, seed %llu: %.1f m x %.1f m, %zu walls, %zu boxes, %zu posters, %zu lights\n",
                worldStyleName(options.style).c_str(), static_cast<unsigned long long>(options.seed), size.x(),
                size.y(), world.walls.size(), world.boxes.size(), world.posters.size(), world.lights.size());
  os << buf;
  os << "places visited: " << rooms.size() << "\n";
  for (const std::string& r : rooms) os << "  " << r << "\n";
  for (const TaughtPath& p : paths) {
    std::snprintf(buf, sizeof buf, "  %s: %.1f m, %zu waypoints\n", p.name.c_str(), pathLength(p), p.waypoints.size());
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "total taught length %.1f m in %zu paths (closed chain), clearance %.2f m "
                "(%.2f m in doorways), %zu doorways\n", totalLength(), paths.size(), clearance, doorway_clearance,
                doorways.size());
  os << buf;
  return os.str();
}

namespace internal {

std::vector<TaughtPath> splitTour(const std::vector<Eigen::Vector2d>& tour, const std::vector<std::size_t>& cuts,
                                  double turn_radius) {
  std::vector<TaughtPath> out;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    TaughtPath p;
    p.name = "P" + std::to_string(k);
    p.speed = 0.2;
    p.turn_radius = turn_radius;
    for (std::size_t i = cuts[k]; i <= cuts[k + 1]; ++i) {
      const Eigen::Vector2d q(mm(tour[i].x()), mm(tour[i].y()));
      if (!p.waypoints.empty() && (q - p.waypoints.back()).norm() < 1e-6) continue;
      p.waypoints.push_back(q);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace internal

namespace {

/// Clearances of each style (m), as in the hand-made world of that style.
double clearanceFor(WorldStyle s) {
  switch (s) {
    case WorldStyle::kOffice: return 0.8;
    case WorldStyle::kCorridor: return 0.75;
    case WorldStyle::kLab: return 0.85;
    case WorldStyle::kFlat: return 0.5;
  }
  return 0.5;
}

/// One draw of a whole world; false when it does not pass.
bool drawOnce(const WorldGeneratorOptions& o, internal::GenRng& rng, GeneratedWorld& g) {
  using namespace internal;
  SceneBuilder b;
  b.world.name = "generated " + worldStyleName(o.style) + " (seed " + std::to_string(o.seed) + ")";
  addPalette(o.style, rng, b);
  std::vector<TaughtPath> paths;
  std::vector<Place> places;
  if (!buildLayout(o.style, rng, b, paths, places)) return false;
  try {
    for (const TaughtPath& p : paths) validatePath(p);
  } catch (const InputError&) {
    return false;
  }
  g.paths = paths;
  if (g.totalLength() < o.min_total_length) return false;
  const std::vector<PathSample> samples = samplePaths(paths);
  const double c = clearanceFor(o.style);
  if (!clearanceProblem(b.world, b.doorways, samples, c, g.doorway_clearance, g.doorway_zone).empty()) return false;
  furnish(o.style, rng, b, places, samples, c);
  if (!clearanceProblem(b.world, b.doorways, samples, c, g.doorway_clearance, g.doorway_zone).empty()) return false;
  // Floor and ceiling over the walls' bounding box, plus 0.5 m.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Wall& w : b.world.walls) {
    lo = lo.cwiseMin(w.a).cwiseMin(w.b);
    hi = hi.cwiseMax(w.a).cwiseMax(w.b);
  }
  g.size = hi - lo;
  World& w = b.world;
  w.floor.min = w.ceiling.min = Eigen::Vector2d(internal::mm(lo.x() - 0.5), internal::mm(lo.y() - 0.5));
  w.floor.max = w.ceiling.max = Eigen::Vector2d(internal::mm(hi.x() + 0.5), internal::mm(hi.y() + 0.5));
  w.floor.material.texture = b.tex.floor;
  const bool flat = o.style == WorldStyle::kFlat;
  w.floor.material.tile_width = o.style == WorldStyle::kOffice ? 0.5 : flat ? 1.52 : 1.0;
  w.floor.material.tile_height = o.style == WorldStyle::kOffice ? 0.5 : flat ? 1.28 : 1.0;
  w.ceiling.material.texture = b.tex.ceiling;
  w.ceiling.material.tile_width = w.ceiling.material.tile_height = 1.2;
  w.ceiling.material.brightness = flat ? 1.2 : 1.4;
  w.ceiling.z = b.wall_height;
  const Pose2D start = pathStartPose(paths.front());
  w.spawn = {start.x, start.y, internal::deg(std::round(start.yaw * 180.0 / M_PI))};
  try {
    w.validate();
  } catch (const InputError&) {
    return false;
  }
  g.world = w;
  g.doorways = b.doorways;
  g.clearance = c;
  g.rooms.clear();
  for (const Place& p : places) {
    const char* role = p.role == 0 ? "start" : p.role == 1 ? "far end" : "on the way back";
    g.rooms.push_back(p.kind + " " + p.name + " (" + role + (p.dim ? ", dim: no light of its own" : "") + ")");
  }
  return true;
}

}  // namespace

GeneratedWorld generateWorld(const WorldGeneratorOptions& options) {
  options.validate();
  internal::GenRng rng(options.seed * 4 + static_cast<std::uint64_t>(options.style));
  GeneratedWorld g;
  g.options = options;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    if (!drawOnce(options, rng, g)) continue;
    g.attempts = attempt;
    std::ostringstream head;
    head << "Generated by vmnav-worldgen --style " << worldStyleName(options.style) << " --seed " << options.seed
         << " (share/worlds/README.md, \"Generated worlds\").\n";
    std::string text = g.report();
    g.world_yaml = worldToYaml(g.world, head.str() + text);
    g.paths_yaml = pathsToYaml(g.paths, head.str() + "Chained paths: each ends on the next one's start pose, the last "
                                                     "on the first's (a strongly connected memory).\n" + text);
    return g;
  }
  throw InputError("", "seed", "no " + worldStyleName(options.style) + " layout passed in " +
                                   std::to_string(options.max_attempts) + " draws from seed " +
                                   std::to_string(options.seed));
}

}  // namespace vmnav
