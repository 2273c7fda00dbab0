// The goal check on floor patches, on views rendered by the simulator: 0 at the
// key pose whatever the calibration error, about the translation elsewhere.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/eval/trials.h"
#include "vmnav/navigate/goal_view_check.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#include "vmnav/tracking/feature_detector.h"

using namespace vmnav;

namespace {

void checkCamera(const std::string& preset) {
  const World world = loadWorld(resolveDataFile("default", "worlds", ".yaml"));
  const CameraRig rig = loadCameraRig(preset);
  // The navigator's camera with the largest calibration error of the trials.
  TrialDraw err;
  err.focal_scale = 1.05;
  err.du_px = 5.0;
  err.dv_px = -5.0;
  err.xi_scale = 1.10;
  const CameraRig wrong = perturbedRig(rig, err);
  Renderer renderer(world, rig.camera);
  const Pose2D keys[] = {{3.4, 2.4, M_PI / 2}, {6.0, 3.8, 0.0}, {9.5, 5.2, M_PI / 2}};
  // (s, y) offsets in the key robot frame (m), heading offset (deg).
  const double offsets[][3] = {{0, 0, 0},          {-0.03, 0, 0},  {0, 0.03, 0},
                               {-0.02, -0.02, 0.3}, {-0.09, 0.0, 0}, {-0.05, 0.05, 1.0}};
  for (const Pose2D& k : keys) {
    KeyImage key;
    key.image = renderer.renderGray(toHomogeneous(k) * rig.rMc);
    key.features = detectFeatures(key.image, rig.camera.fieldOfViewMask());
    for (const CameraRig* nav : {&rig, &wrong}) {
      const auto floor_px = floorFeaturePoints(key, *nav, 0.09);
      ASSERT_GE(floor_px.size(), 12u) << preset;
      for (const auto& o : offsets) {
        const double c = std::cos(k.yaw), s = std::sin(k.yaw);
        const Pose2D cur{k.x + c * o[0] - s * o[1], k.y + s * o[0] + c * o[1], k.yaw + o[2] * M_PI / 180};
        const cv::Mat view = renderer.renderGray(toHomogeneous(cur) * rig.rMc);
        const FloorShift shift = floorShiftFromKey(key.image, floor_px, view, *nav, 0.09);
        const double d = std::hypot(o[0], o[1]);
        std::printf("[figures] %s%s key(%.1f,%.1f) offset (%+.2f, %+.2f) m %+.1f deg: %d of %d floor patches, "
                    "median shift %.4f m\n",
                    preset.c_str(), nav == &rig ? "" : " (calibration error)", k.x, k.y, o[0], o[1], o[2],
                    shift.found, shift.candidates, shift.median_m);
        ASSERT_GE(2 * shift.found, shift.candidates) << preset;
        if (d == 0) {
          EXPECT_LE(shift.median_m, 0.002) << preset;
        } else {
          // A rotation of r deg adds about r * pi / 180 * (distance of the floor points ~ 1 m).
          const double rot = std::abs(o[2]) * M_PI / 180;
          EXPECT_GE(shift.median_m, 0.75 * d) << preset;
          EXPECT_LE(shift.median_m, 1.25 * d + 2 * rot) << preset;
        }
      }
    }
  }
}

}  // namespace

TEST(GoalViewCheck, PerspectiveFloorShiftIsTheTranslation) { checkCamera("perspective"); }
TEST(GoalViewCheck, CatadioptricFloorShiftIsTheTranslation) { checkCamera("catadioptric"); }
