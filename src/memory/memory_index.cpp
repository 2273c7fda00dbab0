#include "memory/memory_index_internal.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/yaml_reader_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace memory_internal {

using yamlio::fieldName;
using yamlio::YamlFile;

std::string keyFileStem(int id) {
  char b[32];
  std::snprintf(b, sizeof b, "%06d", id);
  return b;
}

std::string indexYaml(const VisualMemory& m) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "vmnav_memory" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "schema_version" << YAML::Value << kMemorySchemaVersion;
  e << YAML::Key << "camera" << YAML::Value << kCameraFile;
  const GlobalDescriptorOptions& g = m.descriptor_options;
  e << YAML::Key << "global_descriptor" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "image_width" << YAML::Value << g.image_width;
  e << YAML::Key << "image_height" << YAML::Value << g.image_height;
  e << YAML::Key << "panorama_cols" << YAML::Value << g.panorama_cols;
  e << YAML::Key << "panorama_rows" << YAML::Value << g.panorama_rows;
  e << YAML::Key << "min_elevation" << YAML::Value << g.min_elevation;
  e << YAML::Key << "max_elevation" << YAML::Value << g.max_elevation;
  e << YAML::Key << "elevation_margin" << YAML::Value << g.elevation_margin;
  e << YAML::Key << "samples_per_cell" << YAML::Value << g.samples_per_cell;
  e << YAML::Key << "blur_sigma" << YAML::Value << g.blur_sigma;
  e << YAML::EndMap;

  e << YAML::Key << "paths" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : m.paths()) {
    e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << p.id;
    e << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << p.name;
    e << YAML::Key << "key_ids" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int id : p.key_ids) e << id;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;

  e << YAML::Key << "key_images" << YAML::Value << YAML::BeginSeq;
  for (const auto& k : m.keyImages()) {
    const std::string stem = keyFileStem(k.id);
    e << YAML::BeginMap;
    e << YAML::Key << "id" << YAML::Value << k.id;
    e << YAML::Key << "path" << YAML::Value << k.path_id;
    e << YAML::Key << "index" << YAML::Value << k.index;
    e << YAML::Key << "image" << YAML::Value << "keys/" + stem + ".png";
    e << YAML::Key << "features" << YAML::Value << "features/" + stem + ".bin";
    e << YAML::Key << "odo_from_previous" << YAML::Value << YAML::Flow << YAML::BeginSeq << k.odo_from_previous[0]
      << k.odo_from_previous[1] << k.odo_from_previous[2] << YAML::EndSeq;
    e << YAML::Key << "dk" << YAML::Value << k.dk;
    e << YAML::Key << "dk_estimated" << YAML::Value << k.dk_estimated;
    if (!k.nk.isZero())
      e << YAML::Key << "plane_normal" << YAML::Value << YAML::Flow << YAML::BeginSeq << k.nk[0] << k.nk[1]
        << k.nk[2] << YAML::EndSeq;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;

  e << YAML::Key << "junctions" << YAML::Value << YAML::BeginSeq;
  for (const auto& j : m.junctions()) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "from" << YAML::Value << j.from;
    e << YAML::Key << "to" << YAML::Value << j.to;
    e << YAML::Key << "weight" << YAML::Value << j.weight;
    e << YAML::Key << "automatic" << YAML::Value << j.automatic;
    e << YAML::Key << "matches" << YAML::Value << j.matches;
    e << YAML::Key << "inliers" << YAML::Value << j.inliers;
    e << YAML::Key << "s" << YAML::Value << j.s;
    e << YAML::Key << "y" << YAML::Value << j.y;
    e << YAML::Key << "theta" << YAML::Value << j.theta;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap << YAML::EndMap;
  if (!e.good()) throw InputError("", "memory.yaml", "cannot emit the index: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

namespace {

// A relative file name inside the memory directory (no absolute path, no "..").
fs::path memberFile(const fs::path& dir, const std::string& rel, const YamlFile& y, const YAML::Node& n,
                    const std::string& field) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute()) y.fail(n, field, "must be a relative file name, got '" + rel + "'");
  for (const auto& part : p)
    if (part == "..") y.fail(n, field, "must stay inside the memory directory, got '" + rel + "'");
  return dir / p;
}

/// `key` of `map` (named `parent`) as an int.
int integerAt(const YamlFile& y, const YAML::Node& map, const char* key, const std::string& parent) {
  return y.integer<int>(y.require(map, key, parent), fieldName(parent, key));
}

/// `key` of `map` as a finite number (NaN too with `allow_nan`).
double numberAt(const YamlFile& y, const YAML::Node& map, const char* key, const std::string& parent,
                bool allow_nan = false) {
  return y.number(y.require(map, key, parent), fieldName(parent, key), allow_nan);
}

/// `key` of `map` as a string.
std::string textAt(const YamlFile& y, const YAML::Node& map, const char* key, const std::string& parent) {
  return y.string(y.require(map, key, parent), fieldName(parent, key));
}

/// Three finite numbers, `what` describing them ("[dx, dy, dyaw]").
Eigen::Vector3d triple(const YamlFile& y, const YAML::Node& n, const std::string& field, const char* what) {
  if (!n.IsSequence() || n.size() != 3) y.fail(n, field, std::string("expected ") + what);
  Eigen::Vector3d out;
  for (int j = 0; j < 3; ++j) {
    const double v = y.scalar<double>(n[j], field, "a number");
    if (!std::isfinite(v)) y.fail(n, field, "component " + std::to_string(j) + " is " + formatValue(v));
    out[j] = v;
  }
  return out;
}

/// The `vmnav_memory` map of a supported schema version.
YAML::Node indexRoot(const YamlFile& y) {
  const YAML::Node& doc = y.root();
  if (!doc.IsMap() || !doc["vmnav_memory"].IsMap())
    throw InputError(y.path(), "vmnav_memory", "missing: not a vmnav memory index");
  const YAML::Node root = doc["vmnav_memory"];
  const int version = integerAt(y, root, "schema_version", "");
  if (version != kMemorySchemaVersion)
    y.fail(root["schema_version"], "schema_version",
           "unsupported version " + std::to_string(version) + " (this build reads " +
               std::to_string(kMemorySchemaVersion) + ")");
  y.checkKeys(doc, {"vmnav_memory"}, "");
  y.checkKeys(root, {"schema_version", "camera", "global_descriptor", "paths", "key_images", "junctions"}, "");
  return root;
}

/// The validated `global_descriptor` options.
GlobalDescriptorOptions readDescriptorOptions(const YamlFile& y, const YAML::Node& root) {
  const YAML::Node g = y.require(root, "global_descriptor", "");
  const std::string pre = "global_descriptor";
  y.checkKeys(g, {"image_width", "image_height", "panorama_cols", "panorama_rows", "min_elevation", "max_elevation",
                  "elevation_margin", "samples_per_cell", "blur_sigma"}, pre);
  GlobalDescriptorOptions o;
  o.image_width = integerAt(y, g, "image_width", pre);
  o.image_height = integerAt(y, g, "image_height", pre);
  o.panorama_cols = integerAt(y, g, "panorama_cols", pre);
  o.panorama_rows = integerAt(y, g, "panorama_rows", pre);
  o.min_elevation = numberAt(y, g, "min_elevation", pre);
  o.max_elevation = numberAt(y, g, "max_elevation", pre);
  o.elevation_margin = numberAt(y, g, "elevation_margin", pre);
  o.samples_per_cell = integerAt(y, g, "samples_per_cell", pre);
  o.blur_sigma = numberAt(y, g, "blur_sigma", pre);
  try {
    o.validate();
  } catch (const InputError& e) {
    throw InputError(y.path() + ": " + e.what());
  }
  return o;
}

/// Key image entry `n` (named `f`) as far as its id.
IndexedKeyImage readKeyEntry(const YamlFile& y, const YAML::Node& n, const std::string& f) {
  if (!n.IsMap()) y.fail(n, f, "expected a map");
  y.checkKeys(n, {"id", "path", "index", "image", "features", "odo_from_previous", "dk", "dk_estimated",
                  "plane_normal"}, f);
  IndexedKeyImage e;
  e.node = n;
  e.field = f;
  e.key.id = integerAt(y, n, "id", f);
  if (e.key.id < 0) y.fail(n["id"], f + ".id", "must be >= 0, got " + std::to_string(e.key.id));
  return e;
}

/// Reads the fields of key image entry `e` after its id.
void readKeyFields(const YamlFile& y, IndexedKeyImage& e, const fs::path& dir) {
  const YAML::Node& n = e.node;
  const std::string& f = e.field;
  e.key.path_id = integerAt(y, n, "path", f);
  e.key.index = integerAt(y, n, "index", f);
  e.image = memberFile(dir, textAt(y, n, "image", f), y, n["image"], f + ".image");
  e.features = memberFile(dir, textAt(y, n, "features", f), y, n["features"], f + ".features");
  const Eigen::Vector3d odo = triple(y, y.require(n, "odo_from_previous", f), f + ".odo_from_previous",
                                     "[dx, dy, dyaw]");
  for (int j = 0; j < 3; ++j) e.key.odo_from_previous[j] = odo[j];
  e.key.dk = numberAt(y, n, "dk", f);
  if (e.key.dk <= 0) y.fail(n["dk"], f + ".dk", "must be > 0, got " + formatValue(e.key.dk));
  e.key.dk_estimated = y.boolean(y.require(n, "dk_estimated", f), f + ".dk_estimated");
  if (n["plane_normal"]) {
    // Optional: unit normal of the dk plane in the key camera frame.
    const YAML::Node pn = n["plane_normal"];
    e.key.nk = triple(y, pn, f + ".plane_normal", "[nx, ny, nz]");
    if (std::abs(e.key.nk.norm() - 1.0) > 1e-3)
      y.fail(pn, f + ".plane_normal", "must be a unit vector, norm is " + formatValue(e.key.nk.norm()));
  }
}

/// The `key_images` entries, ids unique.
void readKeyImages(const YamlFile& y, const YAML::Node& root, const fs::path& dir, MemoryIndex& index) {
  const YAML::Node keys = y.require(root, "key_images", "");
  if (!keys.IsSequence()) y.fail(keys, "key_images", "expected a list");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    IndexedKeyImage e = readKeyEntry(y, keys[i], "key_images[" + std::to_string(i) + "]");
    if (!index.by_id.emplace(e.key.id, index.keys.size()).second)
      y.fail(e.node["id"], e.field + ".id", "duplicate key image id " + std::to_string(e.key.id));
    readKeyFields(y, e, dir);
    index.keys.push_back(std::move(e));
  }
}

/// Paths: membership and order must agree with the key images.
void readPaths(const YamlFile& y, const YAML::Node& root, MemoryIndex& index) {
  const YAML::Node paths = y.require(root, "paths", "");
  if (!paths.IsSequence()) y.fail(paths, "paths", "expected a list");
  std::set<int> path_ids;
  std::vector<int> owner(index.keys.size(), -1);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const YAML::Node n = paths[i];
    const std::string f = "paths[" + std::to_string(i) + "]";
    if (!n.IsMap()) y.fail(n, f, "expected a map");
    y.checkKeys(n, {"id", "name", "key_ids"}, f);
    IndexedPath p;
    p.id = integerAt(y, n, "id", f);
    if (p.id < 0) y.fail(n["id"], f + ".id", "must be >= 0, got " + std::to_string(p.id));
    if (!path_ids.insert(p.id).second) y.fail(n["id"], f + ".id", "duplicate path id " + std::to_string(p.id));
    p.name = n["name"].IsDefined() && !n["name"].IsNull() ? textAt(y, n, "name", f) : std::string();
    const YAML::Node ids = y.require(n, "key_ids", f);
    if (!ids.IsSequence() || ids.size() == 0) y.fail(ids, f + ".key_ids", "expected a non-empty list of key image ids");
    for (std::size_t j = 0; j < ids.size(); ++j) {
      const std::string fj = f + ".key_ids[" + std::to_string(j) + "]";
      const int id = y.scalar<int>(ids[j], fj, "an integer");
      auto it = index.by_id.find(id);
      if (it == index.by_id.end()) y.fail(ids[j], fj, "refers to missing key image " + std::to_string(id));
      if (owner[it->second] != -1)
        y.fail(ids[j], fj, "key image " + std::to_string(id) + " already belongs to path " + std::to_string(owner[it->second]));
      owner[it->second] = p.id;
      const IndexedKeyImage& e = index.keys[it->second];
      if (e.key.path_id != p.id || e.key.index != static_cast<int>(j))
        y.fail(e.node, e.field,
               "says path " + std::to_string(e.key.path_id) + " index " + std::to_string(e.key.index) + " but path " +
                   std::to_string(p.id) + " lists it at index " + std::to_string(j));
      p.members.push_back(it->second);
    }
    index.paths.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < index.keys.size(); ++i)
    if (owner[i] == -1)
      y.fail(index.keys[i].node, index.keys[i].field, "key image " + std::to_string(index.keys[i].key.id) + " is in no path");
}

/// Junction entry `n` (named `f`), its ends among the key images.
Junction readJunction(const YamlFile& y, const YAML::Node& n, const std::string& f, const MemoryIndex& index) {
  if (!n.IsMap()) y.fail(n, f, "expected a map");
  y.checkKeys(n, {"from", "to", "weight", "automatic", "matches", "inliers", "s", "y", "theta"}, f);
  Junction j;
  j.from = integerAt(y, n, "from", f);
  j.to = integerAt(y, n, "to", f);
  if (!index.by_id.count(j.from)) y.fail(n["from"], f + ".from", "refers to missing key image " + std::to_string(j.from));
  if (!index.by_id.count(j.to)) y.fail(n["to"], f + ".to", "refers to missing key image " + std::to_string(j.to));
  if (j.from == j.to) y.fail(n, f, "joins key image " + std::to_string(j.from) + " to itself");
  if (n["weight"].IsDefined()) j.weight = numberAt(y, n, "weight", f);
  if (!(j.weight > 0)) y.fail(n["weight"], f + ".weight", "must be > 0, got " + formatValue(j.weight));
  if (n["automatic"].IsDefined()) j.automatic = y.boolean(y.require(n, "automatic", f), f + ".automatic");
  if (n["matches"].IsDefined()) j.matches = integerAt(y, n, "matches", f);
  if (n["inliers"].IsDefined()) j.inliers = integerAt(y, n, "inliers", f);
  if (n["s"].IsDefined()) j.s = numberAt(y, n, "s", f, true);
  if (n["y"].IsDefined()) j.y = numberAt(y, n, "y", f, true);
  if (n["theta"].IsDefined()) j.theta = numberAt(y, n, "theta", f, true);
  return j;
}

/// The optional `junctions` list.
void readJunctions(const YamlFile& y, const YAML::Node& root, MemoryIndex& index) {
  const YAML::Node js = root["junctions"];
  if (!js.IsDefined() || js.IsNull()) return;
  if (!js.IsSequence()) y.fail(js, "junctions", "expected a list");
  for (std::size_t i = 0; i < js.size(); ++i)
    index.junctions.push_back(readJunction(y, js[i], "junctions[" + std::to_string(i) + "]", index));
}

}  // namespace

MemoryIndex readMemoryIndex(const fs::path& dir) {
  const fs::path index_path = dir / kIndexFile;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(index_path, ec)))
    throw InputError(index_path.string(), "", "missing: not a visual memory");
  const YamlFile y(index_path.string());
  const YAML::Node root = indexRoot(y);
  MemoryIndex index;
  index.file = y.path();
  const std::string cam_rel = textAt(y, root, "camera", "");
  const fs::path cam_path = memberFile(dir, cam_rel, y, root["camera"], "camera");
  if (!fs::is_regular_file(cam_path, ec)) y.fail(root["camera"], "camera", "file '" + cam_path.string() + "' missing");
  index.rig = loadCameraRig(cam_path.string());
  index.descriptor_options = readDescriptorOptions(y, root);
  readKeyImages(y, root, dir, index);
  readPaths(y, root, index);
  readJunctions(y, root, index);
  return index;
}

}  // namespace memory_internal
}  // namespace vmnav
