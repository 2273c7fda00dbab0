#pragma once
/// @file
/// An output directory written beside its final place and moved there when
/// complete, so that an existing result is never left half overwritten.

#include <string>

namespace vmnav {

/// Usage: `OutputDir out("out/run"); write files under out.path(); out.commit();`.
/// Until commit(), files go to `<dir>.partial`; commit() replaces `<dir>` by it.
/// Without commit() (an exception, a failure), the destructor removes the partial
/// directory and `<dir>` is untouched.
class OutputDir {
 public:
  /// Creates `<dir>.partial` (throws InputError when it cannot).
  explicit OutputDir(const std::string& dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  /// The directory to write into now.
  const std::string& path() const { return partial_; }
  /// `path()/name`.
  std::string file(const std::string& name) const;
  /// Moves the partial directory into place (throws InputError on failure).
  void commit();
  /// The final directory.
  const std::string& finalPath() const { return final_; }

 private:
  std::string final_;
  std::string partial_;
  bool committed_ = false;
};

}  // namespace vmnav
