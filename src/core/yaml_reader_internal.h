#pragma once
// Private: the one reader of vmnav's YAML files (cameras, memory indexes, worlds,
// paths; docs/design.md §4-5). Every error is one InputError naming the file, the
// field and the bad value, with the line where yaml-cpp knows it. Used inside
// vmnav's libraries only (yaml-cpp is a private dependency).

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vmnav/core/error.h"

namespace vmnav {
namespace yamlio {

/// Reads a whole regular file. Throws InputError naming `path` when it is missing,
/// a directory, a symlink loop, unreadable or fails while reading.
std::string readTextFile(const std::string& path);

/// The dotted name of field `key` of the map named `parent` ("" for the top level).
std::string fieldName(const std::string& parent, const std::string& key);

/// A parsed YAML file and typed accessors. `field` arguments are dotted paths
/// (`walls[2].from`), used as the InputError's field; the message ends with
/// `(line N)` (1-based) when the node has a line.
class YamlFile {
 public:
  /// Reads and parses `path`. Throws InputError as readTextFile does, or
  /// "invalid YAML at line N: ..." on a syntax error.
  explicit YamlFile(const std::string& path);

  /// The file read.
  const std::string& path() const { return path_; }
  /// The document (any node type).
  const YAML::Node& root() const { return root_; }
  /// The document, which must be a map ("the top level must be a YAML map").
  const YAML::Node& topLevelMap() const;

  /// Throws InputError(file, field, what + " (line N)").
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& what) const;

  /// The value of `key` in the map named `parent`: "expected a map" when `map` is
  /// not one, "missing" (at the map's line) when the key is absent or null.
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& parent) const;
  /// Throws "expected a map" unless `node` is a map.
  void expectMap(const YAML::Node& node, const std::string& field) const;
  /// Throws "expected a list" unless `node` is a sequence.
  void expectSequence(const YAML::Node& node, const std::string& field) const;
  /// Throws for the first key of `map` not in `allowed` (catches typos):
  /// "unknown field 'k' (expected one of: ...)", at the key's line.
  void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                 const std::string& field) const;

  /// A scalar converted by yaml-cpp: "expected <type>" for another node kind,
  /// "expected <type>, got '<text>'" when it does not convert.
  template <class T>
  T scalar(const YAML::Node& node, const std::string& field, const char* type) const {
    if (!node.IsScalar()) fail(node, field, std::string("expected ") + type);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, field, std::string("expected ") + type + ", got '" + node.Scalar() + "'");
    }
  }
  /// A finite number ("must be finite, got <value>"); NaN passes with `allow_nan`.
  double number(const YAML::Node& node, const std::string& field, bool allow_nan = false) const;
  /// number() of `map[key]`, or `fallback` when the key is absent.
  double number(const YAML::Node& map, const std::string& key, const std::string& field, double fallback) const;
  /// A number > 0 ("must be > 0, got <value>").
  double positive(const YAML::Node& node, const std::string& field) const;
  /// An integer of type `Int` ("expected an integer"; out of range does not convert).
  template <class Int = long long>
  Int integer(const YAML::Node& node, const std::string& field) const {
    return scalar<Int>(node, field, "an integer");
  }
  /// integer() of `map[key]`, or `fallback` when the key is absent.
  long long integer(const YAML::Node& map, const std::string& key, const std::string& field,
                    long long fallback) const;
  /// A string scalar.
  std::string string(const YAML::Node& node, const std::string& field) const;
  /// string() of `map[key]`, or `fallback` when the key is absent.
  std::string string(const YAML::Node& map, const std::string& key, const std::string& field,
                     const std::string& fallback) const;
  /// A boolean ("expected true or false").
  bool boolean(const YAML::Node& node, const std::string& field) const;
  /// A list of finite numbers, exactly `n` of them when n >= 0; element i is
  /// named `field[i]`.
  std::vector<double> numbers(const YAML::Node& node, const std::string& field, int n) const;
  /// A list of exactly 2 finite numbers [x, y].
  Eigen::Vector2d vec2(const YAML::Node& node, const std::string& field) const;
  /// A list of exactly 3 finite numbers [x, y, z].
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& field) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace yamlio
}  // namespace vmnav
