#include "core/yaml_reader_internal.h"

#include <filesystem>
#include <fstream>
#include <system_error>
#include <sstream>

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

YAML::Node loadFile(const std::string& path) {
  const std::string text = readTextFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "", "file is empty");
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) throw InputError(path, "", "top level must be a YAML map");
    return n;
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), "", "invalid YAML: " + e.msg);
  }
}

std::string where(const std::string& file, const YAML::Node& node) {
  if (node && node.Mark().line >= 0) return file + ":" + std::to_string(node.Mark().line + 1);
  return file;
}

void fail(const std::string& file, const YAML::Node& node, const std::string& field, const std::string& what) {
  throw InputError(where(file, node), field, what);
}

YAML::Node require(const std::string& file, const YAML::Node& parent, const std::string& key,
                   const std::string& field) {
  if (!parent.IsMap()) fail(file, parent, field, "expected a map");
  YAML::Node n = parent[key];
  if (!n) fail(file, parent, field, "missing required field");
  return n;
}

double getDouble(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(file, node, field, "expected a number");
  const std::string s = node.Scalar();
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::out_of_range&) {
    fail(file, node, field, "number out of range: '" + s + "'");
  } catch (const std::exception&) {
    fail(file, node, field, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) fail(file, node, field, "must be finite, got " + formatValue(v));
  return v;
}

long long getInt(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(file, node, field, "expected an integer");
  const std::string s = node.Scalar();
  try {
    std::size_t used = 0;
    long long v = std::stoll(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    fail(file, node, field, "expected an integer, got '" + s + "'");
  }
}

std::string getString(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(file, node, field, "expected a string");
  return node.Scalar();
}

bool getBool(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(file, node, field, "expected true or false");
  const std::string s = node.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "1") return true;
  if (s == "false" || s == "False" || s == "no" || s == "0") return false;
  fail(file, node, field, "expected true or false, got '" + s + "'");
}

std::vector<double> getDoubles(const std::string& file, const YAML::Node& node, const std::string& field,
                               int n) {
  if (!node.IsSequence()) fail(file, node, field, "expected a list of numbers");
  if (n >= 0 && static_cast<int>(node.size()) != n)
    fail(file, node, field,
         "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(getDouble(file, node[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

double optDouble(const std::string& file, const YAML::Node& parent, const std::string& key,
                 const std::string& field, double fallback) {
  YAML::Node n = parent[key];
  if (!n) return fallback;
  return getDouble(file, n, field);
}

}  // namespace yamlio
}  // namespace vmnav
