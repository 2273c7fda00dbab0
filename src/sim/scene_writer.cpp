#include "vmnav/sim/scene_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace vmnav {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string num(double v) { return formatYamlNumber(v); }

std::string vec2(const Eigen::Vector2d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + "]"; }
std::string vec3(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}
std::string color(const std::array<double, 3>& c) {
  return "[" + num(c[0]) + ", " + num(c[1]) + ", " + num(c[2]) + "]";
}

/// `texture: T, tile: ..., brightness: ...` (tile omitted when `with_tile` is false).
std::string material(const Material& m, bool with_tile) {
  std::string s = "texture: " + m.texture;
  if (with_tile) {
    if (m.tile_width == m.tile_height)
      s += ", tile: " + num(m.tile_width);
    else
      s += ", tile: [" + num(m.tile_width) + ", " + num(m.tile_height) + "]";
  }
  if (m.brightness != 1.0) s += ", brightness: " + num(m.brightness);
  return s;
}

void writeComment(std::ostringstream& os, const std::string& comment) {
  std::istringstream in(comment);
  std::string line;
  while (std::getline(in, line)) os << (line.empty() ? "#" : "# " + line) << "\n";
}

std::string texture(const TextureSpec& t) {
  if (!t.file.empty()) return "{file: " + std::filesystem::path(t.file).filename().string() + "}";
  std::string s = "{generator: " + t.generator;
  s += ", seed: " + std::to_string(t.seed);
  s += ", size: [" + std::to_string(t.width) + ", " + std::to_string(t.height) + "]";
  s += ", color_a: " + color(t.color_a);
  s += ", color_b: " + color(t.color_b);
  if (t.generator == "checker") s += ", cells: " + std::to_string(t.cells);
  if (t.feature_scale != 1.0) s += ", scale: " + num(t.feature_scale);
  return s + "}";
}

}  // namespace

std::string formatYamlNumber(double v) {
  if (v == 0.0) return "0";  // also -0
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string worldToYaml(const World& w, const std::string& comment) {
  std::ostringstream os;
  writeComment(os, comment);
  os << "name: " << w.name << "\n";
  os << "ambient: " << num(w.ambient) << "\n";
  os << "spawn: {x: " << num(w.spawn.x) << ", y: " << num(w.spawn.y)
     << ", yaw_deg: " << num(w.spawn.yaw * kRadToDeg) << "}\n\n";
  os << "textures:\n";
  for (const TextureSpec& t : w.textures) os << "  " << t.name << ": " << texture(t) << "\n";
  os << "\nwalls:\n";
  for (const Wall& wall : w.walls)
    os << "  - {from: " << vec2(wall.a) << ", to: " << vec2(wall.b) << ", height: " << num(wall.height)
       << ", thickness: " << num(wall.thickness) << ", " << material(wall.material, true) << "}\n";
  os << "\nfloor: {" << material(w.floor.material, true) << ", min: " << vec2(w.floor.min)
     << ", max: " << vec2(w.floor.max) << "}\n";
  if (w.has_ceiling)
    os << "ceiling: {" << material(w.ceiling.material, true) << ", height: " << num(w.ceiling.z)
       << ", min: " << vec2(w.ceiling.min) << ", max: " << vec2(w.ceiling.max) << "}\n";
  else
    os << "ceiling: none\n";
  if (!w.posters.empty()) {
    os << "\nposters:\n";
    for (const Poster& p : w.posters)
      os << "  - {" << material(p.material, false) << ", center: " << vec3(p.center)
         << ", facing_deg: " << num(p.facing * kRadToDeg) << ", size: [" << num(p.width) << ", " << num(p.height)
         << "]}\n";
  }
  if (!w.boxes.empty()) {
    os << "\nboxes:\n";
    for (const Box& b : w.boxes) {
      os << "  - {center: " << vec2(b.center) << ", size: " << vec3(b.size);
      if (b.yaw != 0.0) os << ", yaw_deg: " << num(b.yaw * kRadToDeg);
      os << ", " << material(b.material, true) << "}\n";
    }
  }
  if (!w.lights.empty()) {
    os << "\nlights:\n";
    for (const Light& l : w.lights)
      os << "  - {position: " << vec3(l.position) << ", intensity: " << num(l.intensity)
         << ", range: " << num(l.range) << "}\n";
  }
  return os.str();
}

std::string pathsToYaml(const std::vector<TaughtPath>& paths, const std::string& comment) {
  std::ostringstream os;
  writeComment(os, comment);
  os << "paths:\n";
  for (const TaughtPath& p : paths) {
    os << "  - name: " << p.name << "\n";
    if (p.speed > 0) os << "    speed: " << num(p.speed) << "\n";
    os << "    turn_radius: " << num(p.turn_radius) << "\n";
    os << "    waypoints: [";
    for (std::size_t i = 0; i < p.waypoints.size(); ++i) os << (i ? ", " : "") << vec2(p.waypoints[i]);
    os << "]\n";
  }
  return os.str();
}

}  // namespace vmnav
