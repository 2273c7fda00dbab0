// cameraFromPinhole(): a CameraInfo-like calibration to the unified model, and
// every unsupported field named.

#include <gtest/gtest.h>

#include <string>

#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/core/error.h"

using namespace vmnav;

namespace {

PinholeCalibration calibration() {
  PinholeCalibration c;
  c.width = 640;
  c.height = 480;
  c.K = {420.0, 0.5, 320.0, 0.0, 418.0, 240.0, 0.0, 0.0, 1.0};
  c.distortion_model = "plumb_bob";
  c.D = {-0.1, 0.02, 0.001, -0.002, 0.0};
  return c;
}

std::string errorOf(const PinholeCalibration& c) {
  try {
    cameraFromPinhole(c, "info");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PinholeCalibration, KAndDistortionBecomeTheUnifiedModel) {
  const CentralCamera cam = cameraFromPinhole(calibration());
  const CentralCameraParameters& p = cam.parameters();
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  EXPECT_EQ(p.xi, 0.0);
  EXPECT_EQ(p.gx, 420.0);
  EXPECT_EQ(p.gy, 418.0);
  EXPECT_EQ(p.s, 0.5);
  EXPECT_EQ(p.u0, 320.0);
  EXPECT_EQ(p.v0, 240.0);
  EXPECT_EQ(p.distortion, (Distortion{-0.1, 0.02, 0.001, -0.002}));
  PinholeCalibration none = calibration();
  none.distortion_model.clear();
  none.D.clear();
  EXPECT_TRUE(cameraFromPinhole(none).parameters().distortion.isZero());
  none.roi_width = 640;
  none.roi_height = 480;  // the full image
  EXPECT_NO_THROW(cameraFromPinhole(none));
}

TEST(PinholeCalibration, UnsupportedFieldsAreNamed) {
  PinholeCalibration c = calibration();
  c.D[4] = 0.01;
  EXPECT_NE(errorOf(c).find("D[4]"), std::string::npos) << errorOf(c);
  c = calibration();
  c.distortion_model = "equidistant";
  EXPECT_NE(errorOf(c).find("distortion_model"), std::string::npos) << errorOf(c);
  c = calibration();
  c.K[8] = 0.0;
  EXPECT_NE(errorOf(c).find("K"), std::string::npos) << errorOf(c);
  c = calibration();
  c.binning_x = 2;
  EXPECT_NE(errorOf(c).find("binning"), std::string::npos) << errorOf(c);
  c = calibration();
  c.roi_width = 320;
  EXPECT_NE(errorOf(c).find("roi"), std::string::npos) << errorOf(c);
  c = calibration();
  c.K[0] = 0.0;  // invalid focal, found by the camera model's own checks
  EXPECT_FALSE(errorOf(c).empty());
  EXPECT_NE(errorOf(c).find("info"), std::string::npos) << errorOf(c);
}
