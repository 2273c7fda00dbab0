#pragma once
// Private helpers to read human-written YAML with errors that give file, line
// and field (docs/design.md §5).

#include <Eigen/Core>
#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

namespace vmnav {
namespace sim_internal {

/// A parsed YAML file and typed accessors that throw InputError naming the file,
/// the line and the field.
class YamlFile {
 public:
  /// Parses `path`; throws InputError on a missing file or a syntax error.
  explicit YamlFile(const std::string& path);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// Throws InputError for `field`, at the line of `node`.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const;

  /// The value of `key` in map `map`; throws "missing" at the map's line.
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& field) const;
  /// Throws when `node` is not a map / a sequence.
  void expectMap(const YAML::Node& node, const std::string& field) const;
  void expectSequence(const YAML::Node& node, const std::string& field) const;
  /// Throws when `map` has a key that is not in `allowed` (catches typos).
  void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                 const std::string& field) const;

  /// A finite number.
  double number(const YAML::Node& node, const std::string& field) const;
  /// A finite number from `map[key]`, or `fallback` when the key is absent.
  double number(const YAML::Node& map, const std::string& key, const std::string& field,
                double fallback) const;
  /// An integer.
  long long integer(const YAML::Node& node, const std::string& field) const;
  long long integer(const YAML::Node& map, const std::string& key, const std::string& field,
                    long long fallback) const;
  /// A string scalar.
  std::string string(const YAML::Node& node, const std::string& field) const;
  std::string string(const YAML::Node& map, const std::string& key, const std::string& field,
                     const std::string& fallback) const;
  /// A sequence of exactly 2 / 3 finite numbers.
  Eigen::Vector2d vec2(const YAML::Node& node, const std::string& field) const;
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& field) const;
  /// A positive finite number (> 0).
  double positive(const YAML::Node& node, const std::string& field) const;

 private:
  std::string path_;
  YAML::Node root_;
};

/// 1-based line of a node ("?" when unknown).
std::string lineOf(const YAML::Node& node);

}  // namespace sim_internal
}  // namespace vmnav
