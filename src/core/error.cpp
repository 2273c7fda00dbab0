#include "vmnav/core/error.h"

#include <cmath>
#include <sstream>

namespace vmnav {
namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& what) {
  std::string msg;
  if (!file.empty()) msg += file;
  if (!field.empty()) msg += (msg.empty() ? "" : ": ") + std::string("field '") + field + "'";
  if (!what.empty()) msg += (msg.empty() ? "" : ": ") + what;
  return msg;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& field, const std::string& what)
    : std::runtime_error(compose(file, field, what)), file_(file), field_(field) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

std::string formatValue(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

}  // namespace vmnav
