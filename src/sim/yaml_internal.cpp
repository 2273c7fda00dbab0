#include "sim/yaml_internal.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vmnav/core/error.h"

namespace vmnav {
namespace sim_internal {

std::string lineOf(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return "?";
  return std::to_string(m.line + 1);
}

YamlFile::YamlFile(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  try {
    root_ = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", "line " + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root_.IsMap()) throw InputError(path, "", "line 1: expected a YAML map at the top level");
}

void YamlFile::fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
  throw InputError(path_, field, "line " + lineOf(node) + ": " + what);
}

YAML::Node YamlFile::require(const YAML::Node& map, const std::string& key,
                             const std::string& field) const {
  expectMap(map, field);
  YAML::Node n = map[key];
  if (!n) fail(map, field.empty() ? key : field + "." + key, "missing required field");
  return n;
}

void YamlFile::expectMap(const YAML::Node& node, const std::string& field) const {
  if (!node.IsMap()) fail(node, field, "expected a map");
}

void YamlFile::expectSequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(node, field, "expected a sequence");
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
      fail(kv.first, field.empty() ? key : field + "." + key,
           "unknown field '" + key + "' (expected one of: " + list + ")");
    }
  }
}

double YamlFile::number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, field, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(node, field, "must be a finite number, got " + formatValue(v));
  return v;
}

double YamlFile::number(const YAML::Node& map, const std::string& key, const std::string& field,
                        double fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return number(n, field);
}

long long YamlFile::integer(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected an integer");
  try {
    return node.as<long long>();
  } catch (const YAML::Exception&) {
    fail(node, field, "expected an integer, got '" + node.Scalar() + "'");
  }
}

long long YamlFile::integer(const YAML::Node& map, const std::string& key,
                            const std::string& field, long long fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return integer(n, field);
}

std::string YamlFile::string(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a string");
  return node.Scalar();
}

std::string YamlFile::string(const YAML::Node& map, const std::string& key,
                             const std::string& field, const std::string& fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  return string(n, field);
}

Eigen::Vector2d YamlFile::vec2(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 2) fail(node, field, "expected a sequence of 2 numbers [x, y]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]")};
}

Eigen::Vector3d YamlFile::vec3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3)
    fail(node, field, "expected a sequence of 3 numbers [x, y, z]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]"),
          number(node[2], field + "[2]")};
}

double YamlFile::positive(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (!(v > 0.0)) fail(node, field, "must be > 0, got " + formatValue(v));
  return v;
}

}  // namespace sim_internal
}  // namespace vmnav
