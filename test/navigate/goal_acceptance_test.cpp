// Goal acceptance: the tolerances, the image check and the retries on
// synthetic inputs; the floor check on views rendered by the simulator (0 at the
// key pose whatever the calibration error, about the translation elsewhere; a
// failed check registers the floor).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/eval/trials.h"
#include "vmnav/navigate/goal_acceptance.h"
#include "vmnav/navigate/key_state_estimator.h"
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

TEST(GoalAcceptance, PerspectiveFloorShiftIsTheTranslation) { checkCamera("perspective"); }
TEST(GoalAcceptance, CatadioptricFloorShiftIsTheTranslation) { checkCamera("catadioptric"); }

namespace {

/// Pairs of rays straight ahead (off the floor), the current points shifted by `shift_px`.
Correspondences offFloorPairs(int n, float shift_px) {
  Correspondences c;
  for (int i = 0; i < n; ++i) {
    const cv::Point2f p(100.0f + 10 * i, 100.0f);
    c.key_px.push_back(p);
    c.cur_px.push_back(p + cv::Point2f(shift_px, 0));
    c.key_rays.push_back(Eigen::Vector3d(0, -0.1, 1).normalized());  // above the horizon
    c.cur_rays.push_back(Eigen::Vector3d(0, -0.1, 1).normalized());
  }
  return c;
}

}  // namespace

TEST(GoalAcceptance, TolerancesImageShiftAndRetries) {
  const CameraRig rig = loadCameraRig("perspective");
  GoalAcceptanceOptions o;  // 2 cm, 10 px, 2 retries
  GoalAcceptance goal(rig, o, 0.09, FloorMotionOptions{});
  KeyImage key;  // no features: no floor check
  goal.setGoal(&key);
  const cv::Mat view(480, 640, CV_8UC1, cv::Scalar(128));
  goal.observe(offFloorPairs(10, 2.0f), view);
  EXPECT_TRUE(goal.check({0.01, -0.015, 0.0}).accepted);
  EXPECT_FALSE(goal.check({0.03, 0.0, 0.0}).accepted);
  EXPECT_FALSE(goal.check({0.0, -0.021, 0.0}).accepted);
  goal.observe(offFloorPairs(10, 25.0f), view);  // the view disagrees with the goal key image
  EXPECT_FALSE(goal.check({0.0, 0.0, 0.0}).accepted);
  EXPECT_NE(goal.describe({0.0, 0.0, 0.0}).find("image shift off the floor 25 px"), std::string::npos)
      << goal.describe({0.0, 0.0, 0.0});
  goal.observe(offFloorPairs(7, 25.0f), view);  // too few pairs to judge: skipped
  EXPECT_TRUE(goal.check({0.0, 0.0, 0.0}).accepted);
  EXPECT_TRUE(goal.canRetry());
  goal.startRetry();
  goal.startRetry();
  EXPECT_FALSE(goal.canRetry());
  EXPECT_EQ(goal.attempts(), 2);
  o.enabled = false;  // the paper: the stop on the goal is the goal
  GoalAcceptance off(rig, o, 0.09, FloorMotionOptions{});
  off.setGoal(&key);
  EXPECT_TRUE(off.check({0.3, 0.2, 0.1}).accepted);
  o.retries = -1;
  o.lateral_tolerance = 0.0;
  EXPECT_THROW(GoalAcceptance(rig, o, 0.09, FloorMotionOptions{}), InputError);
}

TEST(GoalAcceptance, FloorCheckAcceptsTheKeyPoseAndRegistersAnOffset) {
  const World world = loadWorld(resolveDataFile("default", "worlds", ".yaml"));
  const CameraRig rig = loadCameraRig("perspective");
  Renderer renderer(world, rig.camera);
  const Pose2D k{3.4, 2.4, M_PI / 2};
  KeyImage key;
  key.image = renderer.renderGray(toHomogeneous(k) * rig.rMc);
  key.features = detectFeatures(key.image, rig.camera.fieldOfViewMask());
  GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, KeyStateEstimatorOptions{}.floor);
  goal.setGoal(&key);
  goal.observe(Correspondences{}, key.image);
  GoalVerdict v = goal.check({0.0, 0.0, 0.0});
  EXPECT_TRUE(v.accepted);
  EXPECT_FALSE(v.registered);
  // 6 cm to the right of the key pose, while the estimate claims the key pose.
  const Pose2D cur{k.x + 0.06, k.y, k.yaw};
  goal.observe(Correspondences{}, renderer.renderGray(toHomogeneous(cur) * rig.rMc));
  v = goal.check({0.0, 0.0, 0.0});
  EXPECT_FALSE(v.accepted);
  ASSERT_TRUE(v.registered);
  std::printf("[figures] registered y = %.4f m (true -0.06 m), s = %.4f m\n", v.registration.y, v.registration.s);
  EXPECT_NEAR(v.registration.y, -0.06, 0.015);
  EXPECT_NEAR(v.registration.s, 0.0, 0.015);
  EXPECT_NE(goal.describe(v.registration).find("floor patches found"), std::string::npos);
}
