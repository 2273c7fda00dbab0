#include "vmnav/sim/world_change.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/yaml_reader_internal.h"
#include "sim/world_reader_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

using yamlio::YamlFile;

constexpr double kDeg = M_PI / 180.0;

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

/// An index into a list of `size` entries.
int readIndex(const YamlFile& f, const YAML::Node& n, const std::string& field, std::size_t size,
              const char* list) {
  const long long i = f.integer<long long>(n, field);
  if (i < 0 || i >= static_cast<long long>(size))
    f.fail(n, field, "index " + std::to_string(i) + " is not in the world's " + list + " (0.." +
                         std::to_string(static_cast<long long>(size) - 1) + ")");
  return static_cast<int>(i);
}

/// A list of indices, none twice.
std::vector<int> readIndices(const YamlFile& f, const YAML::Node& n, const std::string& field, std::size_t size,
                             const char* list) {
  f.expectSequence(n, field);
  std::vector<int> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const int v = readIndex(f, n[i], idx(field, i), size, list);
    if (std::find(out.begin(), out.end(), v) != out.end()) f.fail(n[i], idx(field, i), "index given twice");
    out.push_back(v);
  }
  return out;
}

/// Fails when an entry is both removed and changed.
void checkNotRemoved(const YamlFile& f, const YAML::Node& n, const std::string& field, int index,
                     const std::vector<int>& removed) {
  if (std::find(removed.begin(), removed.end(), index) != removed.end())
    f.fail(n, field, "entry " + std::to_string(index) + " is also removed");
}

template <class T, class Read>
std::vector<T> readList(const YamlFile& f, const YAML::Node& n, const std::string& field, Read read) {
  f.expectSequence(n, field);
  std::vector<T> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(read(n[i], idx(field, i)));
  return out;
}

void readPosters(const YamlFile& f, const YAML::Node& n, const World& w, const std::set<std::string>& names,
                 WorldChange& c) {
  f.checkKeys(n, {"remove", "swap", "add"}, "posters");
  if (n["remove"]) c.remove_posters = readIndices(f, n["remove"], "posters.remove", w.posters.size(), "posters");
  if (const YAML::Node s = n["swap"]) {
    f.expectSequence(s, "posters.swap");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string field = idx("posters.swap", i);
      f.expectSequence(s[i], field);
      if (s[i].size() != 2) f.fail(s[i], field, "expected two poster indices");
      const int a = readIndex(f, s[i][0], field + "[0]", w.posters.size(), "posters");
      const int b = readIndex(f, s[i][1], field + "[1]", w.posters.size(), "posters");
      checkNotRemoved(f, s[i], field, a, c.remove_posters);
      checkNotRemoved(f, s[i], field, b, c.remove_posters);
      c.swap_posters.emplace_back(a, b);
    }
  }
  if (n["add"])
    c.add_posters = readList<Poster>(f, n["add"], "posters.add", [&](const YAML::Node& e, const std::string& field) {
      return internal::readPoster(f, e, field, names);
    });
}

void readBoxes(const YamlFile& f, const YAML::Node& n, const World& w, const std::set<std::string>& names,
               WorldChange& c) {
  f.checkKeys(n, {"remove", "move", "add"}, "boxes");
  if (n["remove"]) c.remove_boxes = readIndices(f, n["remove"], "boxes.remove", w.boxes.size(), "boxes");
  if (n["move"])
    c.move_boxes = readList<BoxMove>(f, n["move"], "boxes.move", [&](const YAML::Node& e, const std::string& field) {
      f.checkKeys(e, {"index", "by", "turn_deg"}, field);
      BoxMove m;
      const YAML::Node i = f.require(e, "index", field);
      m.index = readIndex(f, i, field + ".index", w.boxes.size(), "boxes");
      checkNotRemoved(f, i, field + ".index", m.index, c.remove_boxes);
      if (e["by"]) m.by = f.vec2(e["by"], field + ".by");
      m.turn = f.number(e, "turn_deg", field + ".turn_deg", 0.0) * kDeg;
      return m;
    });
  if (n["add"])
    c.add_boxes = readList<Box>(f, n["add"], "boxes.add", [&](const YAML::Node& e, const std::string& field) {
      return internal::readBox(f, e, field, names);
    });
}

void readLights(const YamlFile& f, const YAML::Node& n, const World& w, WorldChange& c) {
  f.checkKeys(n, {"off", "dim", "add"}, "lights");
  if (n["off"]) c.lights_off = readIndices(f, n["off"], "lights.off", w.lights.size(), "lights");
  if (n["dim"])
    c.dim_lights = readList<LightDim>(f, n["dim"], "lights.dim", [&](const YAML::Node& e, const std::string& field) {
      f.checkKeys(e, {"index", "factor"}, field);
      LightDim d;
      const YAML::Node i = f.require(e, "index", field);
      d.index = readIndex(f, i, field + ".index", w.lights.size(), "lights");
      checkNotRemoved(f, i, field + ".index", d.index, c.lights_off);
      const YAML::Node fac = f.require(e, "factor", field);
      d.factor = f.number(fac, field + ".factor");
      if (d.factor < 0 || d.factor > 1) f.fail(fac, field + ".factor", "must be in [0, 1], got " + formatValue(d.factor));
      return d;
    });
  if (n["add"])
    c.add_lights = readList<Light>(f, n["add"], "lights.add", [&](const YAML::Node& e, const std::string& field) {
      return internal::readLight(f, e, field);
    });
}

void readWalls(const YamlFile& f, const YAML::Node& n, const World& w, const std::set<std::string>& names,
               WorldChange& c) {
  f.checkKeys(n, {"remove", "add"}, "walls");
  if (n["remove"]) c.remove_walls = readIndices(f, n["remove"], "walls.remove", w.walls.size(), "walls");
  if (n["add"])
    c.add_walls = readList<Wall>(f, n["add"], "walls.add", [&](const YAML::Node& e, const std::string& field) {
      return internal::readWall(f, e, field, names, 2.5, 0.1);
    });
  if (c.remove_walls.size() == w.walls.size() && c.add_walls.empty())
    f.fail(n, "walls.remove", "removes every wall of the world");
}

/// `v` without the entries at `removed`.
template <class T>
std::vector<T> without(const std::vector<T>& v, const std::vector<int>& removed) {
  std::vector<T> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::find(removed.begin(), removed.end(), static_cast<int>(i)) == removed.end()) out.push_back(v[i]);
  return out;
}

}  // namespace

bool WorldChange::empty() const {
  return remove_posters.empty() && swap_posters.empty() && add_posters.empty() && remove_boxes.empty() &&
         move_boxes.empty() && add_boxes.empty() && lights_off.empty() && dim_lights.empty() &&
         add_lights.empty() && !ambient && remove_walls.empty() && add_walls.empty();
}

WorldChange loadWorldChange(const std::string& path, const World& world) {
  const YamlFile f(path);
  const YAML::Node& root = f.topLevelMap();
  f.checkKeys(root, {"posters", "boxes", "lights", "ambient", "walls"}, "");
  std::set<std::string> names;
  for (const TextureSpec& t : world.textures) names.insert(t.name);
  WorldChange c;
  c.source = path;
  if (root["posters"]) readPosters(f, root["posters"], world, names, c);
  if (root["boxes"]) readBoxes(f, root["boxes"], world, names, c);
  if (root["lights"]) readLights(f, root["lights"], world, c);
  if (const YAML::Node a = root["ambient"]) {
    c.ambient = f.number(a, "ambient");
    if (*c.ambient < 0) f.fail(a, "ambient", "must be >= 0, got " + formatValue(*c.ambient));
  }
  if (root["walls"]) readWalls(f, root["walls"], world, names, c);
  return c;
}

World applyWorldChange(const World& world, const WorldChange& change) {
  auto check = [&](int i, std::size_t size, const char* list) {
    if (i < 0 || i >= static_cast<int>(size))
      throw InputError(change.source, list, "index " + std::to_string(i) + " is not in the world's " + list);
  };
  World w = world;
  for (const auto& [a, b] : change.swap_posters) {
    check(a, w.posters.size(), "posters");
    check(b, w.posters.size(), "posters");
    std::swap(w.posters[a].material, w.posters[b].material);
  }
  for (const BoxMove& m : change.move_boxes) {
    check(m.index, w.boxes.size(), "boxes");
    w.boxes[m.index].center += m.by;
    w.boxes[m.index].yaw = std::remainder(w.boxes[m.index].yaw + m.turn, 2 * M_PI);
  }
  for (int i : change.lights_off) {
    check(i, w.lights.size(), "lights");
    w.lights[i].intensity = 0.0;
  }
  for (const LightDim& d : change.dim_lights) {
    check(d.index, w.lights.size(), "lights");
    w.lights[d.index].intensity *= d.factor;
  }
  if (change.ambient) w.ambient = *change.ambient;
  for (int i : change.remove_posters) check(i, w.posters.size(), "posters");
  for (int i : change.remove_boxes) check(i, w.boxes.size(), "boxes");
  for (int i : change.remove_walls) check(i, w.walls.size(), "walls");
  w.posters = without(w.posters, change.remove_posters);
  w.boxes = without(w.boxes, change.remove_boxes);
  w.walls = without(w.walls, change.remove_walls);
  w.posters.insert(w.posters.end(), change.add_posters.begin(), change.add_posters.end());
  w.boxes.insert(w.boxes.end(), change.add_boxes.begin(), change.add_boxes.end());
  w.lights.insert(w.lights.end(), change.add_lights.begin(), change.add_lights.end());
  w.walls.insert(w.walls.end(), change.add_walls.begin(), change.add_walls.end());
  if (!change.source.empty()) w.name = world.name + " (changed by " + change.source + ")";
  w.validate();
  return w;
}

}  // namespace vmnav
