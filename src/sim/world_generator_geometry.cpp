// The scene builder's primitives and the clearance geometry of the world
// generator (world_generator_internal.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "sim/world_generator_internal.h"
#include "vmnav/core/data_dir.h"

namespace vmnav::internal {

void SceneBuilder::wall(double ax, double ay, double bx, double by, const std::string& texture) {
  Wall w;
  w.a = {mm(ax), mm(ay)};
  w.b = {mm(bx), mm(by)};
  w.height = wall_height;
  w.thickness = wall_thickness;
  w.material.texture = texture;
  w.material.tile_width = 4.0;
  w.material.tile_height = wall_height;
  if ((w.b - w.a).norm() > 1e-3) world.walls.push_back(w);
}

void SceneBuilder::box(double cx, double cy, double sx, double sy, double sz, const std::string& texture,
                       double tile) {
  Box bx;
  bx.center = {mm(cx), mm(cy)};
  bx.size = {mm(sx), mm(sy), mm(sz)};
  bx.material.texture = texture;
  bx.material.tile_width = bx.material.tile_height = tile;
  world.boxes.push_back(bx);
}

void SceneBuilder::poster(double x, double y, double z, double facing_deg, double w, double h,
                          const std::string& texture, double brightness) {
  Poster p;
  p.center = {mm(x), mm(y), mm(z)};
  p.facing = deg(facing_deg);
  p.width = mm(w);
  p.height = mm(h);
  p.material.texture = texture;
  p.material.brightness = brightness;
  world.posters.push_back(p);
}

void SceneBuilder::light(double x, double y, double z, double intensity, double range) {
  Light l;
  l.position = {mm(x), mm(y), mm(z)};
  l.intensity = mm(intensity, 0.01);
  l.range = mm(range, 0.1);
  world.lights.push_back(l);
}

void SceneBuilder::texture(const std::string& name, const std::string& generator, std::uint64_t seed, int w,
                           int h, std::array<double, 3> a, std::array<double, 3> c, double scale, int cells) {
  TextureSpec t;
  t.name = name;
  t.generator = generator;
  t.seed = seed;
  t.width = w;
  t.height = h;
  for (int i = 0; i < 3; ++i) {
    a[i] = std::clamp(std::round(a[i]), 0.0, 255.0);
    c[i] = std::clamp(std::round(c[i]), 0.0, 255.0);
  }
  t.color_a = a;
  t.color_b = c;
  t.feature_scale = mm(scale);
  t.cells = cells;
  world.textures.push_back(t);
}

void SceneBuilder::fileTexture(const std::string& name, const std::string& file) {
  TextureSpec t;
  t.name = name;
  // The data directory's texture (share/textures), where the loader finds it for
  // a scene file with none beside it: the generated World renders as its file
  // loads. The scene file keeps the bare name (scene_writer.h).
  t.file = (std::filesystem::path(dataDir()) / "textures" / file).string();
  world.textures.push_back(t);
}

std::vector<PathSample> samplePaths(const std::vector<TaughtPath>& paths, double spacing) {
  std::vector<PathSample> out;
  for (const TaughtPath& p : paths) {
    const std::vector<PathSample> s = samplePath(p, spacing);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

namespace {

/// Distance from `p` to a rectangle centred at `c` with half extents `h` along
/// the unit axes `u` and its left normal (m).
double distanceToRect(const Eigen::Vector2d& p, const Eigen::Vector2d& c, const Eigen::Vector2d& u,
                      const Eigen::Vector2d& h) {
  const Eigen::Vector2d d = p - c;
  const Eigen::Vector2d v(-u.y(), u.x());
  const double dx = std::max(0.0, std::abs(d.dot(u)) - h.x());
  const double dy = std::max(0.0, std::abs(d.dot(v)) - h.y());
  return std::hypot(dx, dy);
}

}  // namespace

double distanceToBox(const Eigen::Vector2d& p, const Box& box) {
  const Eigen::Vector2d u(std::cos(box.yaw), std::sin(box.yaw));
  return distanceToRect(p, box.center, u, box.size.head<2>() / 2);
}

double distanceToWall(const Eigen::Vector2d& p, const Wall& wall) {
  const Eigen::Vector2d d = wall.b - wall.a;
  const double len = d.norm();
  return distanceToRect(p, (wall.a + wall.b) / 2, d / len, {len / 2, wall.thickness / 2});
}

double samplesToBox(const std::vector<PathSample>& samples, const Box& box) {
  double best = std::numeric_limits<double>::infinity();
  for (const PathSample& s : samples) best = std::min(best, distanceToBox(s.p, box));
  return best;
}

std::string clearanceProblem(const World& world, const std::vector<GeneratedDoorway>& doorways,
                             const std::vector<PathSample>& samples, double clearance, double doorway_clearance,
                             double zone) {
  for (const PathSample& s : samples) {
    double d = std::numeric_limits<double>::infinity();
    for (const Wall& w : world.walls) d = std::min(d, distanceToWall(s.p, w));
    for (const Box& b : world.boxes) d = std::min(d, distanceToBox(s.p, b));
    const GeneratedDoorway* door = nullptr;
    for (const GeneratedDoorway& g : doorways)
      if ((s.p - g.center).norm() < zone) door = &g;
    const double need = door ? doorway_clearance : clearance;
    if (d < need - 1e-9)
      return "a path passes " + std::to_string(d) + " m from an obstacle at (" + std::to_string(s.p.x()) + ", " +
             std::to_string(s.p.y()) + "), needs " + std::to_string(need) + " m";
    if (door) {
      const Eigen::Vector2d rel = s.p - door->center;
      const double across = rel.dot(door->normal);
      const double along = rel.dot(Eigen::Vector2d(-door->normal.y(), door->normal.x()));
      if (std::abs(across) <= door->half_depth + 1e-9) {
        const Eigen::Vector2d t(std::cos(s.heading), std::sin(s.heading));
        if (std::abs(along) > 1e-3 || std::abs(t.dot(door->normal)) < std::cos(deg(0.5)))
          return "a path crosses the doorway at (" + std::to_string(door->center.x()) + ", " +
                 std::to_string(door->center.y()) + ") off its centre line or not square to the wall";
      }
    }
  }
  return "";
}

bool placeBox(SceneBuilder& b, const Box& box, const std::vector<PathSample>& samples, double clearance,
              double gap) {
  if (samplesToBox(samples, box) < clearance) return false;
  for (const Box& o : b.world.boxes) {
    const Eigen::Vector2d d = (box.center - o.center).cwiseAbs();
    const Eigen::Vector2d h = (box.size.head<2>() + o.size.head<2>()) / 2;
    if (d.x() < h.x() + gap && d.y() < h.y() + gap) return false;
  }
  b.world.boxes.push_back(box);
  return true;
}

}  // namespace vmnav::internal
