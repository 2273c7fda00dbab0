#include "vmnav/sim/world.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <tuple>

#include "core/yaml_reader_internal.h"
#include "sim/world_reader_internal.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/texture.h"

namespace fs = std::filesystem;

namespace vmnav {

using yamlio::YamlFile;

namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

namespace internal {

/// Reads `texture`, `tile` and `brightness` of a surface entry.
Material readMaterial(const YamlFile& f, const YAML::Node& n, const std::string& field,
                      const std::set<std::string>& textures) {
  Material m;
  const YAML::Node tex = f.require(n, "texture", field);
  m.texture = f.string(tex, field + ".texture");
  if (!textures.count(m.texture)) {
    std::string known;
    for (const auto& t : textures) known += (known.empty() ? "" : ", ") + t;
    f.fail(tex, field + ".texture", "unknown texture '" + m.texture + "' (declared: " + known + ")");
  }
  if (const YAML::Node tile = n["tile"]) {
    if (tile.IsScalar()) {
      m.tile_width = m.tile_height = f.positive(tile, field + ".tile");
    } else {
      const Eigen::Vector2d t = f.vec2(tile, field + ".tile");
      if (!(t.x() > 0 && t.y() > 0)) f.fail(tile, field + ".tile", "tile sizes must be > 0");
      m.tile_width = t.x();
      m.tile_height = t.y();
    }
  }
  if (const YAML::Node b = n["brightness"]) {
    m.brightness = f.number(b, field + ".brightness");
    if (m.brightness < 0) f.fail(b, field + ".brightness", "must be >= 0, got " + formatValue(m.brightness));
  }
  return m;
}

Wall readWall(const YamlFile& f, const YAML::Node& n, const std::string& field, const std::set<std::string>& names,
              double default_height, double default_thickness) {
  f.checkKeys(n, {"from", "to", "height", "thickness", "texture", "tile", "brightness"}, field);
  Wall wall;
  wall.a = f.vec2(f.require(n, "from", field), field + ".from");
  wall.b = f.vec2(f.require(n, "to", field), field + ".to");
  if ((wall.b - wall.a).norm() < 1e-6) f.fail(n, field, "wall of zero length");
  wall.height = n["height"] ? f.positive(n["height"], field + ".height") : default_height;
  wall.thickness = n["thickness"] ? f.positive(n["thickness"], field + ".thickness") : default_thickness;
  wall.material = readMaterial(f, n, field, names);
  return wall;
}

Poster readPoster(const YamlFile& f, const YAML::Node& n, const std::string& field,
                  const std::set<std::string>& names) {
  f.checkKeys(n, {"center", "facing_deg", "size", "texture", "brightness"}, field);
  Poster p;
  p.center = f.vec3(f.require(n, "center", field), field + ".center");
  p.facing = f.number(f.require(n, "facing_deg", field), field + ".facing_deg") * kDeg;
  const YAML::Node size = f.require(n, "size", field);
  const Eigen::Vector2d s = f.vec2(size, field + ".size");
  if (!(s.x() > 0 && s.y() > 0)) f.fail(size, field + ".size", "width and height must be > 0");
  p.width = s.x();
  p.height = s.y();
  p.material = readMaterial(f, n, field, names);
  return p;
}

Box readBox(const YamlFile& f, const YAML::Node& n, const std::string& field, const std::set<std::string>& names) {
  f.checkKeys(n, {"center", "size", "yaw_deg", "texture", "tile", "brightness"}, field);
  Box b;
  b.center = f.vec2(f.require(n, "center", field), field + ".center");
  const YAML::Node size = f.require(n, "size", field);
  b.size = f.vec3(size, field + ".size");
  if (!(b.size.minCoeff() > 0)) f.fail(size, field + ".size", "extents must be > 0");
  b.yaw = f.number(n, "yaw_deg", field + ".yaw_deg", 0.0) * kDeg;
  b.material = readMaterial(f, n, field, names);
  return b;
}

Light readLight(const YamlFile& f, const YAML::Node& n, const std::string& field) {
  f.checkKeys(n, {"position", "intensity", "range"}, field);
  Light l;
  l.position = f.vec3(f.require(n, "position", field), field + ".position");
  l.intensity = f.number(n, "intensity", field + ".intensity", l.intensity);
  if (l.intensity < 0) f.fail(n["intensity"], field + ".intensity", "must be >= 0");
  if (n["range"]) l.range = f.positive(n["range"], field + ".range");
  return l;
}

}  // namespace internal

namespace {
using internal::readMaterial;

std::string idx(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::array<double, 3> readColor(const YamlFile& f, const YAML::Node& n, const std::string& field) {
  const Eigen::Vector3d c = f.vec3(n, field);
  for (int i = 0; i < 3; ++i)
    if (c[i] < 0 || c[i] > 255) f.fail(n, field, "colour components must be in [0, 255]");
  return {{c[0], c[1], c[2]}};
}

TextureSpec readTexture(const YamlFile& f, const std::string& name, const YAML::Node& n,
                        const fs::path& world_dir) {
  const std::string field = "textures." + name;
  f.checkKeys(n, {"file", "generator", "size", "seed", "color_a", "color_b", "scale", "cells"}, field);
  TextureSpec t;
  t.name = name;
  const YAML::Node file = n["file"];
  const YAML::Node gen = n["generator"];
  if (file && gen) f.fail(n, field, "give either 'file' or 'generator', not both");
  if (!file && !gen) f.fail(n, field, "missing required field 'file' or 'generator'");
  if (file) {
    const std::string name_in_file = f.string(file, field + ".file");
    const fs::path beside = world_dir / name_in_file;
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) {
      t.file = beside.string();
    } else {
      try {
        t.file = resolveDataFile(name_in_file, "textures");
      } catch (const InputError&) {
        f.fail(file, field + ".file", "texture file '" + name_in_file + "' not found (looked beside the world and in share/textures)");
      }
    }
    t.generator.clear();
  } else {
    t.generator = f.string(gen, field + ".generator");
    const auto& gens = textureGenerators();
    bool known = false;
    std::string list;
    for (const auto& g : gens) {
      known = known || g == t.generator;
      list += (list.empty() ? "" : ", ") + g;
    }
    if (!known) f.fail(gen, field + ".generator", "unknown generator '" + t.generator + "' (expected one of: " + list + ")");
  }
  if (const YAML::Node s = n["size"]) {
    const Eigen::Vector2d sz = f.vec2(s, field + ".size");
    if (sz.x() < 8 || sz.y() < 8 || sz.x() > 4096 || sz.y() > 4096 || sz.x() != std::floor(sz.x()) ||
        sz.y() != std::floor(sz.y()))
      f.fail(s, field + ".size", "size must be two integers in [8, 4096] (px)");
    t.width = static_cast<int>(sz.x());
    t.height = static_cast<int>(sz.y());
  }
  const long long seed = f.integer(n, "seed", field + ".seed", 1);
  if (seed < 0) f.fail(n["seed"], field + ".seed", "must be >= 0");
  t.seed = static_cast<std::uint64_t>(seed);
  if (n["color_a"]) t.color_a = readColor(f, n["color_a"], field + ".color_a");
  if (n["color_b"]) t.color_b = readColor(f, n["color_b"], field + ".color_b");
  if (const YAML::Node s = n["scale"]) t.feature_scale = f.positive(s, field + ".scale");
  if (const YAML::Node c = n["cells"]) {
    const long long cells = f.integer(c, field + ".cells");
    if (cells < 1 || cells > 1024) f.fail(c, field + ".cells", "must be in [1, 1024]");
    t.cells = static_cast<int>(cells);
  }
  return t;
}

HorizontalSurface readHorizontal(const YamlFile& f, const YAML::Node& n, const std::string& field,
                                 const std::set<std::string>& textures, double default_z,
                                 const Eigen::Vector2d& bb_min, const Eigen::Vector2d& bb_max) {
  f.checkKeys(n, {"texture", "tile", "brightness", "min", "max", "height"}, field);
  HorizontalSurface h;
  h.material = readMaterial(f, n, field, textures);
  h.min = n["min"] ? f.vec2(n["min"], field + ".min") : bb_min;
  h.max = n["max"] ? f.vec2(n["max"], field + ".max") : bb_max;
  if (!(h.max.x() > h.min.x() && h.max.y() > h.min.y())) f.fail(n, field, "max must exceed min");
  h.z = default_z;
  if (n["height"]) h.z = f.positive(n["height"], field + ".height");
  return h;
}

}  // namespace

const TextureSpec* World::findTexture(const std::string& texture_name) const {
  for (const auto& t : textures)
    if (t.name == texture_name) return &t;
  return nullptr;
}

void World::validate() const {
  std::string bad;
  auto add = [&](const std::string& field, const std::string& what) {
    bad += (bad.empty() ? "" : "; ") + field + ": " + what;
  };
  auto finite = [](double v) { return std::isfinite(v); };
  auto checkMaterial = [&](const Material& m, const std::string& field) {
    if (!findTexture(m.texture)) add(field + ".texture", "unknown texture '" + m.texture + "'");
    if (!(m.tile_width > 0 && m.tile_height > 0 && finite(m.tile_width) && finite(m.tile_height)))
      add(field + ".tile", "must be > 0");
    if (!(m.brightness >= 0 && finite(m.brightness))) add(field + ".brightness", "must be >= 0, got " + formatValue(m.brightness));
  };
  std::set<std::string> names;
  for (std::size_t i = 0; i < textures.size(); ++i) {
    const auto& t = textures[i];
    if (t.name.empty()) add(idx("textures", i), "empty name");
    if (!names.insert(t.name).second) add("textures." + t.name, "declared twice");
    if (t.file.empty() && t.generator.empty()) add("textures." + t.name, "neither file nor generator");
    if (t.width < 8 || t.height < 8 || t.width > 4096 || t.height > 4096) add("textures." + t.name + ".size", "must be in [8, 4096] px");
    if (!(t.feature_scale > 0 && finite(t.feature_scale))) add("textures." + t.name + ".scale", "must be > 0");
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const auto& w = walls[i];
    const std::string f = idx("walls", i);
    if (!(w.a.allFinite() && w.b.allFinite())) add(f, "non-finite end point");
    else if ((w.b - w.a).norm() < 1e-6) add(f, "zero length");
    if (!(w.height > 0 && finite(w.height))) add(f + ".height", "must be > 0, got " + formatValue(w.height));
    if (!(w.thickness > 0 && finite(w.thickness))) add(f + ".thickness", "must be > 0, got " + formatValue(w.thickness));
    checkMaterial(w.material, f);
  }
  if (!(floor.min.allFinite() && floor.max.allFinite() && floor.max.x() > floor.min.x() && floor.max.y() > floor.min.y()))
    add("floor", "bad extent");
  checkMaterial(floor.material, "floor");
  if (has_ceiling) {
    if (!(ceiling.min.allFinite() && ceiling.max.allFinite() && ceiling.max.x() > ceiling.min.x() &&
          ceiling.max.y() > ceiling.min.y()))
      add("ceiling", "bad extent");
    if (!(ceiling.z > 0 && finite(ceiling.z))) add("ceiling.height", "must be > 0, got " + formatValue(ceiling.z));
    checkMaterial(ceiling.material, "ceiling");
  }
  for (std::size_t i = 0; i < posters.size(); ++i) {
    const auto& p = posters[i];
    const std::string f = idx("posters", i);
    if (!p.center.allFinite() || !finite(p.facing)) add(f, "non-finite pose");
    if (!(p.width > 0 && p.height > 0 && finite(p.width) && finite(p.height))) add(f + ".size", "must be > 0");
    checkMaterial(p.material, f);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    const std::string f = idx("boxes", i);
    if (!b.center.allFinite() || !finite(b.yaw)) add(f, "non-finite pose");
    if (!(b.size.allFinite() && b.size.minCoeff() > 0)) add(f + ".size", "must be > 0");
    checkMaterial(b.material, f);
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const auto& l = lights[i];
    const std::string f = idx("lights", i);
    if (!l.position.allFinite()) add(f + ".position", "non-finite");
    if (!(l.intensity >= 0 && finite(l.intensity))) add(f + ".intensity", "must be >= 0, got " + formatValue(l.intensity));
    if (!(l.range > 0 && finite(l.range))) add(f + ".range", "must be > 0, got " + formatValue(l.range));
  }
  if (!(ambient >= 0 && finite(ambient))) add("ambient", "must be >= 0, got " + formatValue(ambient));
  if (!(finite(spawn.x) && finite(spawn.y) && finite(spawn.yaw))) add("spawn", "non-finite pose");
  if (!bad.empty()) throw InputError(source, "", "invalid world: " + bad);
}

namespace {

/// The `textures` map (surfaces refer to them by name): appended to `w`, their
/// names returned.
std::set<std::string> readTextures(const YamlFile& f, const YAML::Node& root, const fs::path& world_dir, World& w) {
  const YAML::Node textures = f.require(root, "textures", "");
  f.expectMap(textures, "textures");
  std::set<std::string> names;
  for (const auto& kv : textures) {
    const std::string name = kv.first.Scalar();
    if (!names.insert(name).second) f.fail(kv.first, "textures." + name, "declared twice");
    w.textures.push_back(readTexture(f, name, kv.second, world_dir));
  }
  return names;
}

/// The `walls` list; returns their bounding box grown by 0.5 m (the default
/// extent of the floor and ceiling), as (min, max).
std::pair<Eigen::Vector2d, Eigen::Vector2d> readWalls(const YamlFile& f, const YAML::Node& root,
                                                      const std::set<std::string>& names, World& w) {
  double wall_height = 2.5, wall_thickness = 0.1;
  if (const YAML::Node d = root["defaults"]) {
    f.checkKeys(d, {"wall_height", "wall_thickness"}, "defaults");
    if (d["wall_height"]) wall_height = f.positive(d["wall_height"], "defaults.wall_height");
    if (d["wall_thickness"]) wall_thickness = f.positive(d["wall_thickness"], "defaults.wall_thickness");
  }
  const YAML::Node walls = f.require(root, "walls", "");
  f.expectSequence(walls, "walls");
  Eigen::Vector2d bb_min(1e300, 1e300), bb_max(-1e300, -1e300);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const YAML::Node n = walls[i];
    const std::string field = idx("walls", i);
    const Wall wall = internal::readWall(f, n, field, names, wall_height, wall_thickness);
    bb_min = bb_min.cwiseMin(wall.a).cwiseMin(wall.b);
    bb_max = bb_max.cwiseMax(wall.a).cwiseMax(wall.b);
    w.walls.push_back(wall);
  }
  if (w.walls.empty()) f.fail(walls, "walls", "at least one wall is required");
  const Eigen::Vector2d margin(0.5, 0.5);
  return {bb_min - margin, bb_max + margin};
}

/// The floor and the ceiling (`ceiling: none` for an open scene).
void readFloorAndCeiling(const YamlFile& f, const YAML::Node& root, const std::set<std::string>& names,
                         const std::pair<Eigen::Vector2d, Eigen::Vector2d>& bb, World& w) {
  double max_height = 0.0;
  for (const auto& wall : w.walls) max_height = std::max(max_height, wall.height);
  w.floor = readHorizontal(f, f.require(root, "floor", ""), "floor", names, 0.0, bb.first, bb.second);
  w.floor.z = 0.0;
  if (const YAML::Node c = root["ceiling"]) {
    if (c.IsScalar() && c.Scalar() == "none") {
      w.has_ceiling = false;
    } else {
      w.ceiling = readHorizontal(f, c, "ceiling", names, max_height, bb.first, bb.second);
    }
  } else {
    f.fail(root, "ceiling", "missing required field (use 'ceiling: none' for an open scene)");
  }
}

/// The optional `posters` and `boxes` lists.
void readPostersAndBoxes(const YamlFile& f, const YAML::Node& root, const std::set<std::string>& names, World& w) {
  if (const YAML::Node posters = root["posters"]) {
    f.expectSequence(posters, "posters");
    for (std::size_t i = 0; i < posters.size(); ++i) {
      const YAML::Node n = posters[i];
      const std::string field = idx("posters", i);
      w.posters.push_back(internal::readPoster(f, n, field, names));
    }
  }
  if (const YAML::Node boxes = root["boxes"]) {
    f.expectSequence(boxes, "boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const YAML::Node n = boxes[i];
      const std::string field = idx("boxes", i);
      w.boxes.push_back(internal::readBox(f, n, field, names));
    }
  }
}

/// The optional `lights` and `ambient`, then the required `spawn`.
void readLightsAndSpawn(const YamlFile& f, const YAML::Node& root, World& w) {
  if (const YAML::Node lights = root["lights"]) {
    f.expectSequence(lights, "lights");
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const YAML::Node n = lights[i];
      const std::string field = idx("lights", i);
      w.lights.push_back(internal::readLight(f, n, field));
    }
  }
  if (const YAML::Node a = root["ambient"]) {
    w.ambient = f.number(a, "ambient");
    if (w.ambient < 0) f.fail(a, "ambient", "must be >= 0, got " + formatValue(w.ambient));
  }
  const YAML::Node spawn = f.require(root, "spawn", "");
  f.checkKeys(spawn, {"x", "y", "yaw_deg"}, "spawn");
  w.spawn.x = f.number(f.require(spawn, "x", "spawn"), "spawn.x");
  w.spawn.y = f.number(f.require(spawn, "y", "spawn"), "spawn.y");
  w.spawn.yaw = f.number(spawn, "yaw_deg", "spawn.yaw_deg", 0.0) * kDeg;
}

}  // namespace

World loadWorld(const std::string& path_or_name) {
  const std::string path = resolveDataFile(path_or_name, "worlds", ".yaml");
  const YamlFile f(path);
  const YAML::Node& root = f.topLevelMap();
  f.checkKeys(root, {"name", "ambient", "spawn", "textures", "defaults", "walls", "floor", "ceiling",
                     "posters", "boxes", "lights"}, "");
  World w;
  w.source = path;
  w.name = f.string(root, "name", "name", fs::path(path).stem().string());
  const std::set<std::string> names = readTextures(f, root, fs::path(path).parent_path(), w);
  const auto bb = readWalls(f, root, names, w);
  readFloorAndCeiling(f, root, names, bb, w);
  readPostersAndBoxes(f, root, names, w);
  readLightsAndSpawn(f, root, w);
  w.validate();
  return w;
}

// ---- equality ----
//
// Each fields() names every data member through a structured binding, so a
// member added to the struct without being added here fails to compile: the
// render cache (docs/design.md §7) cannot silently reuse a stale renderer.

namespace {

auto fields(const TextureSpec& t) {
  const auto& [name, file, generator, width, height, seed, color_a, color_b, feature_scale, cells] = t;
  return std::tie(name, file, generator, width, height, seed, color_a, color_b, feature_scale, cells);
}

auto fields(const Material& m) {
  const auto& [texture, tile_width, tile_height, brightness] = m;
  return std::tie(texture, tile_width, tile_height, brightness);
}

auto fields(const Wall& w) {
  const auto& [a, b, height, thickness, material] = w;
  return std::tie(a, b, height, thickness, material);
}

auto fields(const Light& l) {
  const auto& [position, intensity, range] = l;
  return std::tie(position, intensity, range);
}

auto fields(const HorizontalSurface& h) {
  const auto& [min, max, z, material] = h;
  return std::tie(min, max, z, material);
}

auto fields(const Box& b) {
  const auto& [center, size, yaw, material] = b;
  return std::tie(center, size, yaw, material);
}

auto fields(const Pose2D& p) {
  const auto& [x, y, yaw] = p;
  return std::tie(x, y, yaw);
}

auto fields(const Poster& p) {
  const auto& [center, facing, width, height, material] = p;
  return std::tie(center, facing, width, height, material);
}

auto fields(const World& w) {
  const auto& [name, source, textures, walls, floor, has_ceiling, ceiling, posters, boxes, lights, ambient,
               spawn] = w;
  return std::tuple_cat(std::tie(name, source, textures, walls, floor, has_ceiling, ceiling, posters, boxes,
                                 lights, ambient),
                        fields(spawn));
}

}  // namespace

bool operator==(const TextureSpec& a, const TextureSpec& b) { return fields(a) == fields(b); }
bool operator==(const Material& a, const Material& b) { return fields(a) == fields(b); }
bool operator==(const Wall& a, const Wall& b) { return fields(a) == fields(b); }
bool operator==(const HorizontalSurface& a, const HorizontalSurface& b) { return fields(a) == fields(b); }
bool operator==(const Poster& a, const Poster& b) { return fields(a) == fields(b); }
bool operator==(const Box& a, const Box& b) { return fields(a) == fields(b); }
bool operator==(const Light& a, const Light& b) { return fields(a) == fields(b); }
bool operator==(const World& a, const World& b) { return fields(a) == fields(b); }

}  // namespace vmnav
