#include "vmnav/robot/tum_odometry.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void TumOdometryOptions::validate() const {
  internal::OptionErrors e("TumOdometryOptions");
  e.require(std::isfinite(quaternion_tolerance) && quaternion_tolerance >= 0 && quaternion_tolerance < 1,
            "quaternion_tolerance", quaternion_tolerance, "must be in [0, 1)");
  e.throwIfAny();
}

std::vector<Odometry> loadTumOdometry(const std::string& path, const TumOdometryOptions& options) {
  options.validate();
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open odometry file");
  static const char* const kFields[8] = {"timestamp", "x", "y", "z", "qx", "qy", "qz", "qw"};
  std::vector<Odometry> samples;
  std::string text;
  int line = 0;
  int previous_line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::string where = path + ":" + std::to_string(line);
    std::istringstream fields(text);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty() || tokens.front()[0] == '#') continue;
    if (tokens.size() != 8)
      throw InputError(where, "", "expected 8 fields (timestamp x y z qx qy qz qw), got " +
                                      std::to_string(tokens.size()));
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const char* begin = tokens[i].c_str();
      char* end = nullptr;
      v[i] = std::strtod(begin, &end);
      if (end == begin || *end != '\0')
        throw InputError(where, kFields[i], "not a number: '" + tokens[i] + "'");
      if (!std::isfinite(v[i]))  // nan, inf, or out of range
        throw InputError(where, kFields[i], "must be finite, got " + tokens[i]);
    }
    const double t = v[0], qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    if (!samples.empty() && !(t > samples.back().timestamp))
      throw InputError(where, "timestamp", "must increase: " + formatValue(t) + " s is not after " +
                                               formatValue(samples.back().timestamp) + " s (line " +
                                               std::to_string(previous_line) + ")");
    const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
    if (!(std::abs(norm - 1.0) <= options.quaternion_tolerance))
      throw InputError(where, "qx qy qz qw", "not a unit quaternion: norm " + formatValue(norm));
    Odometry o;
    o.timestamp = t;
    o.oPr.x = v[1];
    o.oPr.y = v[2];
    // Yaw about z of the rotation; the form with squares is independent of the norm.
    o.oPr.yaw = wrapAngle(std::atan2(2 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz));
    samples.push_back(o);
    previous_line = line;
  }
  if (in.bad()) throw InputError(path, "", "read error");
  if (samples.empty()) throw InputError(path, "", "no odometry sample (expected lines 'timestamp x y z qx qy qz qw')");
  return samples;
}

}  // namespace vmnav
