#pragma once
/// @file
/// Whole-file text helpers shared by the tests that write and corrupt files.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vmnav::test {

/// The whole content of `p` (empty when it cannot be read).
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Replaces the content of `p` with `s`.
inline void writeText(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

}  // namespace vmnav::test
