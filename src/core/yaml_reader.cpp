#include "core/yaml_reader_internal.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace vmnav {
namespace yamlio {

namespace fs = std::filesystem;

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) {
    if (ec == std::errc::no_such_file_or_directory) throw InputError(path, "", "missing: no such file");
    throw InputError(path, "", "cannot open file for reading: " + ec.message());
  }
  if (fs::is_directory(st)) throw InputError(path, "", "is a directory, expected a file");
  if (!fs::is_regular_file(st)) throw InputError(path, "", "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file for reading (permissions?)");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  return ss.str();
}

std::string fieldName(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

YamlFile::YamlFile(const std::string& path) : path_(path) {
  const std::string text = readTextFile(path);
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "", "invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("cannot read: ") + e.what());
  }
}

const YAML::Node& YamlFile::topLevelMap() const {
  if (!root_.IsMap()) throw InputError(path_, "", "the top level must be a YAML map");
  return root_;
}

void YamlFile::fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
  std::string where = what;
  if (node.IsDefined() && node.Mark().line >= 0) where += " (line " + std::to_string(node.Mark().line + 1) + ")";
  throw InputError(path_, field, where);
}

YAML::Node YamlFile::require(const YAML::Node& map, const std::string& key, const std::string& parent) const {
  expectMap(map, parent);
  const YAML::Node c = map[key];
  if (!c.IsDefined() || c.IsNull()) fail(map, fieldName(parent, key), "missing");
  return c;
}

void YamlFile::expectMap(const YAML::Node& node, const std::string& field) const {
  if (!node.IsMap()) fail(node, field, "expected a map");
}

void YamlFile::expectSequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(node, field, "expected a list");
}

void YamlFile::checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                         const std::string& field) const {
  expectMap(map, field);
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, fieldName(field, key), "unknown field '" + key + "' (expected one of: " + list + ")");
    }
  }
}

double YamlFile::number(const YAML::Node& node, const std::string& field, bool allow_nan) const {
  const double v = scalar<double>(node, field, "a number");
  if (!std::isfinite(v) && !(allow_nan && std::isnan(v))) fail(node, field, "must be finite, got " + formatValue(v));
  return v;
}

double YamlFile::number(const YAML::Node& map, const std::string& key, const std::string& field,
                        double fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return number(n, field);
}

double YamlFile::positive(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (!(v > 0.0)) fail(node, field, "must be > 0, got " + formatValue(v));
  return v;
}

long long YamlFile::integer(const YAML::Node& map, const std::string& key, const std::string& field,
                            long long fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return integer(n, field);
}

std::string YamlFile::string(const YAML::Node& node, const std::string& field) const {
  return scalar<std::string>(node, field, "a string");
}

std::string YamlFile::string(const YAML::Node& map, const std::string& key, const std::string& field,
                             const std::string& fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return string(n, field);
}

bool YamlFile::boolean(const YAML::Node& node, const std::string& field) const {
  return scalar<bool>(node, field, "true or false");
}

std::vector<double> YamlFile::numbers(const YAML::Node& node, const std::string& field, int n) const {
  if (!node.IsSequence()) fail(node, field, "expected a list of numbers");
  if (n >= 0 && static_cast<int>(node.size()) != n)
    fail(node, field, "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Vector2d YamlFile::vec2(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 2) fail(node, field, "expected a list of 2 numbers [x, y]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]")};
}

Eigen::Vector3d YamlFile::vec3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected a list of 3 numbers [x, y, z]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]"), number(node[2], field + "[2]")};
}

}  // namespace yamlio
}  // namespace vmnav
