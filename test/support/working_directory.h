#pragma once
/// @file
/// A scoped change of the working directory, for tests of name resolution.

#include <filesystem>

namespace vmnav {
namespace test {

/// Makes `dir` the working directory while alive, then restores the previous one.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const std::filesystem::path& dir) : previous_(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~WorkingDirectory() { std::filesystem::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  std::filesystem::path previous_;
};

}  // namespace test
}  // namespace vmnav
