#pragma once
// Private helpers to read YAML files with errors that name file, line and field.
// Used inside vmnav's libraries only (yaml-cpp is a private dependency).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "vmnav/core/error.h"

namespace vmnav {
namespace yamlio {

/// Loads a YAML file; throws InputError on missing/unreadable/invalid files.
YAML::Node loadFile(const std::string& path);

/// Reads a whole regular file. Throws InputError naming `path` when it is missing,
/// a directory, a symlink loop, unreadable or fails while reading.
std::string readTextFile(const std::string& path);

/// "file:line" for a node (line is 1-based), or just file when unknown.
std::string where(const std::string& file, const YAML::Node& node);

/// Throws InputError(file:line, field, what).
[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& field,
                       const std::string& what);

/// Required child `key` of map `parent` (field is the dotted path used in errors).
YAML::Node require(const std::string& file, const YAML::Node& parent, const std::string& key,
                   const std::string& field);

/// A finite double; throws naming the field and the value.
double getDouble(const std::string& file, const YAML::Node& node, const std::string& field);
/// An integer.
long long getInt(const std::string& file, const YAML::Node& node, const std::string& field);
/// A string scalar.
std::string getString(const std::string& file, const YAML::Node& node, const std::string& field);
/// A boolean.
bool getBool(const std::string& file, const YAML::Node& node, const std::string& field);
/// A sequence of exactly `n` finite doubles (n < 0: any length).
std::vector<double> getDoubles(const std::string& file, const YAML::Node& node, const std::string& field,
                               int n);

/// Optional double: `fallback` when the key is absent.
double optDouble(const std::string& file, const YAML::Node& parent, const std::string& key,
                 const std::string& field, double fallback);

}  // namespace yamlio
}  // namespace vmnav
