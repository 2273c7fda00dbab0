#include "vmnav/camera/pinhole_calibration.h"

#include <cmath>

#include "vmnav/core/error.h"

namespace vmnav {

CentralCamera cameraFromPinhole(const PinholeCalibration& c, const std::string& source) {
  const std::array<double, 9>& K = c.K;
  if (!(K[3] == 0.0 && K[6] == 0.0 && K[7] == 0.0 && K[8] == 1.0))
    throw InputError(source, "K", "must be [fx s u0; 0 fy v0; 0 0 1], got row 2 = (" + formatValue(K[3]) + ", " +
                                      formatValue(K[4]) + ", " + formatValue(K[5]) + "), row 3 = (" +
                                      formatValue(K[6]) + ", " + formatValue(K[7]) + ", " + formatValue(K[8]) + ")");
  if (c.binning_x > 1 || c.binning_y > 1)
    throw InputError(source, "binning", std::to_string(c.binning_x) + "x" + std::to_string(c.binning_y) +
                                           " is not supported (give full-resolution images)");
  const bool no_roi = c.roi_x_offset == 0 && c.roi_y_offset == 0 && c.roi_width == 0 && c.roi_height == 0;
  const bool full_roi = c.roi_x_offset == 0 && c.roi_y_offset == 0 && c.roi_width == c.width &&
                        c.roi_height == c.height;
  if (!no_roi && !full_roi)
    throw InputError(source, "roi", "a region of interest other than the full image is not supported");

  bool zero = true;
  for (const double d : c.D) zero = zero && d == 0.0;
  const std::string& model = c.distortion_model;
  if (!(model == "plumb_bob" || model == "rational_polynomial" || (model.empty() && zero)))
    throw InputError(source, "distortion_model",
                     "'" + model + "' is not supported (plumb_bob, rational_polynomial; a fisheye or "
                     "omnidirectional camera needs a vmnav camera file)");
  const std::size_t most = model == "rational_polynomial" ? 8 : 5;
  if (c.D.size() > most)
    throw InputError(source, "D", std::to_string(c.D.size()) + " coefficients for " + model + " (at most " +
                                      std::to_string(most) + ")");
  for (std::size_t i = 0; i < c.D.size(); ++i) {
    if (!std::isfinite(c.D[i])) throw InputError(source, "D[" + std::to_string(i) + "]", "must be finite");
    if (i >= 4 && c.D[i] != 0.0)
      throw InputError(source, "D[" + std::to_string(i) + "]",
                       formatValue(c.D[i]) + ": vmnav's distortion has k1, k2, p1, p2 only; k3 and above must be 0 "
                       "(recalibrate without them, or give a vmnav camera file)");
  }

  CentralCameraParameters p;
  p.width = c.width;
  p.height = c.height;
  p.xi = 0.0;
  p.gx = K[0];
  p.s = K[1];
  p.u0 = K[2];
  p.gy = K[4];
  p.v0 = K[5];
  const auto d = [&](std::size_t i) { return i < c.D.size() ? c.D[i] : 0.0; };
  p.distortion = Distortion{d(0), d(1), d(2), d(3)};
  return CentralCamera(p, source);
}

}  // namespace vmnav
