#pragma once
/// @file
/// The exception vmnav throws for bad user input (files, options).

#include <stdexcept>
#include <string>

namespace vmnav {

/// Bad user input: a missing or corrupt file, a field of the wrong type, a value
/// out of range. The message names the file, the field and the value, on one line,
/// so that apps can print it as is and exit with code 2.
///
/// Expected run-time failures (no homography, tracking lost) are never reported
/// through this exception: they come back in result structs.
class InputError : public std::runtime_error {
 public:
  /// @param file  the file (or option source, e.g. "--start") the input came from;
  ///              may be empty for values that do not come from a file.
  /// @param field the field or option name; may be empty.
  /// @param what  what is wrong, including the offending value.
  InputError(const std::string& file, const std::string& field, const std::string& what);

  /// Builds the error from an already formatted message.
  explicit InputError(const std::string& message);

  /// The file the bad input came from (may be empty).
  const std::string& file() const noexcept { return file_; }
  /// The field or option at fault (may be empty).
  const std::string& field() const noexcept { return field_; }

 private:
  std::string file_;
  std::string field_;
};

/// Formats a double for error messages so that NaN and infinities read as such.
std::string formatValue(double value);

}  // namespace vmnav
