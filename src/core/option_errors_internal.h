#pragma once
// Collects every bad field of an Options struct, then throws one InputError.

#include <string>

#include "vmnav/core/error.h"

namespace vmnav::internal {

/// Accumulates "field = value (requirement)" messages for one Options struct.
class OptionErrors {
 public:
  explicit OptionErrors(std::string options_name) : name_(std::move(options_name)) {}
  /// Records `field` as bad unless `ok`.
  void require(bool ok, const char* field, double value, const char* requirement) {
    if (!ok) add(field, formatValue(value), requirement);
  }
  /// The same for a value that is not one number (a vector, a matrix), given as text.
  void require(bool ok, const char* field, const std::string& value, const std::string& requirement) {
    if (!ok) add(field, value, requirement);
  }
  /// Runs the validate() of nested options `field` and records its message (so
  /// that every bad field of the whole tree is named at once).
  template <class Options>
  void nested(const char* field, const Options& options) {
    try {
      options.validate();
    } catch (const InputError& e) {
      if (!msg_.empty()) msg_ += "; ";
      msg_ += std::string(field) + ": " + e.what();
    }
  }
  /// Throws InputError listing every recorded field (no-op when none).
  void throwIfAny() const {
    if (!msg_.empty()) throw InputError(name_ + ": " + msg_);
  }

 private:
  void add(const char* field, const std::string& value, const std::string& requirement) {
    if (!msg_.empty()) msg_ += "; ";
    msg_ += std::string(field) + " = " + value + " (" + requirement + ")";
  }
  std::string name_;
  std::string msg_;
};

}  // namespace vmnav::internal
