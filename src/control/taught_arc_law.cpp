#include "vmnav/control/taught_arc_law.h"

#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"

namespace vmnav {

PlanarState relativeToArc(const PlanarState& st, double c) {
  if (c == 0.0) return st;
  const double R = 1.0 / std::abs(c), sgn = c > 0 ? 1.0 : -1.0;
  const double cx = 0.0, cy = sgn * R;  // centre in the key frame
  const double dx = st.s - cx, dy = st.y - cy;
  const double d = std::hypot(dx, dy);
  if (d < 1e-6) return st;  // at the centre: no closest point
  const double alpha = std::atan2(dy, dx);
  const double psi = alpha + sgn * M_PI / 2;  // tangent heading, travelling towards the key
  const double key_alpha = -sgn * M_PI / 2;   // the key on the circle
  const double remaining = R * wrapAngle(sgn * (key_alpha - alpha));
  PlanarState out;
  out.s = -remaining;
  out.y = sgn * (R - d);
  out.theta = wrapAngle(st.theta - psi);
  return out;
}

ControlOutput TaughtArcLaw::steer(const SteeringInput& input) {
  applyConvergence(input);
  return controller_.compute(relativeToArc(input.state, input.curvature), input.final_target, input.dt,
                             input.curvature);
}

RetreatLaw::RetreatLaw(const ChainedFormControllerOptions& options, double distance)
    : ChainedFormLaw(options), distance_(distance) {
  if (!(std::isfinite(distance) && distance > 0))
    throw InputError("", "retreat distance", "must be finite and > 0 m, got " + formatValue(distance));
}

ControlOutput RetreatLaw::steer(const SteeringInput& input) {
  applyConvergence(input);
  PlanarState rel = relativeToArc(input.state, input.curvature);
  rel.s += distance_;  // relative to the pose distance_ before the key pose
  return controller_.computeReverse(rel, input.dt, input.curvature);
}

}  // namespace vmnav
