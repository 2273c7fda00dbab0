// Goal acceptance: the tolerances, the image check and the retries on
// synthetic inputs; the floor check on views rendered by the simulator (0 at the
// key pose whatever the calibration error, about the translation elsewhere; a
// failed check registers the floor); measure or defer on synthetic floor views
// (a check that cannot measure defers to the estimate, one that measures and
// disagrees still vetoes).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/eval/trials.h"
#include "vmnav/geometry/floor_motion.h"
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

/// The repeat check's estimates: `n` estimates of measured range at `state`,
/// within +-1 mm of it (a steady robot), all at the same odometry.
void repeatEstimate(GoalAcceptance& goal, const PlanarState& state, int n = 15) {
  goal.clearEstimates();
  for (int i = 0; i < n; ++i)
    goal.observeEstimate({state.s + 0.001 * ((i % 3) - 1), state.y - 0.001 * ((i % 3) - 1), state.theta}, {});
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
  // No floor check (no floor features) and no estimate of measured range yet:
  // the goal pose is not measured, more estimates may come.
  const GoalVerdict none = goal.check({0.01, -0.015, 0.0});
  EXPECT_FALSE(none.accepted);
  EXPECT_TRUE(none.unmeasured);
  EXPECT_TRUE(none.wait);
  EXPECT_EQ(none.decidedBy(), "unmeasured");
  EXPECT_NE(goal.describe({}).find("the goal pose is not measured"), std::string::npos) << goal.describe({});
  repeatEstimate(goal, {0.01, -0.015, 0.0});
  EXPECT_TRUE(goal.check({0.01, -0.015, 0.0}).accepted);
  repeatEstimate(goal, {0.03, 0.0, 0.0});
  EXPECT_FALSE(goal.check({0.03, 0.0, 0.0}).accepted);
  repeatEstimate(goal, {0.0, -0.021, 0.0});
  EXPECT_FALSE(goal.check({0.0, -0.021, 0.0}).accepted);
  repeatEstimate(goal, {0.0, 0.0, 0.0});
  goal.observe(offFloorPairs(10, 25.0f), view);  // the view disagrees with the goal key image
  EXPECT_FALSE(goal.check({0.0, 0.0, 0.0}).accepted);
  EXPECT_NE(goal.describe({0.0, 0.0, 0.0}).find("image shift off the floor 25 px"), std::string::npos)
      << goal.describe({0.0, 0.0, 0.0});
  goal.observe(offFloorPairs(7, 25.0f), view);  // too few pairs to judge: deferred to the estimate
  const GoalVerdict few = goal.check({0.0, 0.0, 0.0});
  EXPECT_TRUE(few.accepted);
  EXPECT_EQ(few.image, CheckOutcome::kDeferred);
  EXPECT_NE(few.deferred.find("7 pairs off the floor"), std::string::npos) << few.deferred;
  EXPECT_NE(goal.describe({0.0, 0.0, 0.0}).find("deferred to the estimate"), std::string::npos);
  EXPECT_TRUE(goal.canRetry());
  goal.startRetry();
  EXPECT_TRUE(goal.check({0.0, 0.0, 0.0}).wait);  // a new approach: its own estimates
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

namespace {

/// A robot pose on the floor of the synthetic views (m, m, rad).
struct FloorPose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// A floor texture: `stddev` gray levels of blurred noise about 128 (0: flat),
/// 3 mm texels over 6 m x 6 m centred on the origin.
cv::Mat floorTexture(double stddev, int seed = 7) {
  cv::Mat t(2000, 2000, CV_32F);
  cv::RNG rng(seed);
  rng.fill(t, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(t, t, cv::Size(0, 0), 1.2);
  cv::Scalar mean, sd;
  cv::meanStdDev(t, mean, sd);
  cv::Mat out;
  t.convertTo(out, CV_8U, sd[0] > 0 ? stddev / sd[0] : 0.0, 128.0);
  return out;
}

/// The view of the floor (z = 0, textured by `texture`) by `rig` from `pose`,
/// 2 x 2 samples per pixel; a uniform gray above the horizon.
cv::Mat floorView(const CameraRig& rig, const FloorPose& pose, const cv::Mat& texture) {
  constexpr double kTexel = 0.003;  // (m)
  cv::Mat img(rig.camera.height(), rig.camera.width(), CV_8UC1, cv::Scalar(128));
  const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  Eigen::Vector2d p;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      double sum = 0.0;
      int n = 0;
      for (double du : {-0.25, 0.25})
        for (double dv : {-0.25, 0.25}) {
          const auto ray = rig.camera.lift(Eigen::Vector2d(u + du, v + dv));
          if (!ray || !floorPoint(*ray, rig.rMc, 0.02, p)) continue;
          const double wx = pose.x + c * p.x() - sn * p.y(), wy = pose.y + sn * p.x() + c * p.y();
          const double tu = wx / kTexel + texture.cols / 2.0, tv = wy / kTexel + texture.rows / 2.0;
          const int iu = static_cast<int>(std::floor(tu)), iv = static_cast<int>(std::floor(tv));
          if (iu < 0 || iv < 0 || iu + 1 >= texture.cols || iv + 1 >= texture.rows) continue;
          const double fu = tu - iu, fv = tv - iv;
          sum += (1 - fu) * (1 - fv) * texture.at<uchar>(iv, iu) + fu * (1 - fv) * texture.at<uchar>(iv, iu + 1) +
                 (1 - fu) * fv * texture.at<uchar>(iv + 1, iu) + fu * fv * texture.at<uchar>(iv + 1, iu + 1);
          ++n;
        }
      if (n > 0) img.at<uchar>(v, u) = cv::saturate_cast<uchar>(sum / n);
    }
  return img;
}

/// The goal key image at the origin of the synthetic floor, with its features.
KeyImage floorKey(const CameraRig& rig, const cv::Mat& texture) {
  KeyImage key;
  key.image = floorView(rig, {}, texture);
  key.features = detectFeatures(key.image, rig.camera.fieldOfViewMask());
  return key;
}

}  // namespace

TEST(GoalAcceptance, AFloorCheckThatMeasuresAndDisagreesVetoes) {
  const CameraRig rig = loadCameraRig("perspective");
  const cv::Mat texture = floorTexture(30.0);
  const KeyImage key = floorKey(rig, texture);
  GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, KeyStateEstimatorOptions{}.floor);
  goal.setGoal(&key);
  // At the key pose: measured, agrees.
  goal.observe(Correspondences{}, key.image);
  GoalVerdict v = goal.check({0.005, 0.0, 0.0});
  EXPECT_TRUE(v.accepted) << goal.describe({});
  EXPECT_EQ(v.floor, CheckOutcome::kAgrees) << v.deferred;
  EXPECT_EQ(v.decidedBy(), "floor_check");
  // 6 cm to the right while the estimate claims the key pose: measured, disagrees, registered.
  goal.observe(Correspondences{}, floorView(rig, {0.0, -0.06, 0.0}, texture));
  v = goal.check({0.0, 0.0, 0.0});
  std::printf("[figures] synthetic floor, 6 cm off: %s\n", goal.describe({}).c_str());
  EXPECT_FALSE(v.accepted);
  EXPECT_EQ(v.floor, CheckOutcome::kDisagrees) << v.deferred;
  EXPECT_EQ(v.decidedBy(), "floor_check");
  ASSERT_TRUE(v.registered);
  EXPECT_NEAR(v.registration.y, -0.06, 0.01);
  EXPECT_NEAR(v.registration.s, 0.0, 0.01);
  // Measured: a registration far more certain than the tolerance.
  const FloorShift shift = floorShiftFromKey(key.image, floorFeaturePoints(key, rig, 0.09),
                                             floorView(rig, {0.0, -0.06, 0.0}, texture), rig, 0.09);
  EXPECT_GE(shift.motion.std_s, 0.0);
  EXPECT_LT(std::max(shift.motion.std_s, shift.motion.std_y), 0.002);
  EXPECT_LT(shift.residual_median_m, 0.005);
}

TEST(GoalAcceptance, AFloorCheckThatCannotMeasureDefersToTheEstimate) {
  const CameraRig rig = loadCameraRig("perspective");
  const FloorMotionOptions registration = KeyStateEstimatorOptions{}.floor;
  const cv::Mat texture = floorTexture(30.0);
  const KeyImage key = floorKey(rig, texture);
  {
    SCOPED_TRACE("a grain-free floor: the goal key image has no floor features");
    const KeyImage plain = floorKey(rig, floorTexture(1.0));
    GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, registration);
    goal.setGoal(&plain);
    goal.observe(Correspondences{}, plain.image);
    repeatEstimate(goal, {0.004, -0.003, 0.0});
    GoalVerdict v = goal.check({0.004, -0.003, 0.0});
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.floor, CheckOutcome::kDeferred);
    EXPECT_EQ(v.repeat, CheckOutcome::kAgrees);
    EXPECT_EQ(v.decidedBy(), "repeat_check");
    EXPECT_NE(v.deferred.find("floor features"), std::string::npos) << v.deferred;
    // Deferring is not accepting: the estimates still decide.
    repeatEstimate(goal, {0.03, 0.0, 0.0});
    v = goal.check({0.03, 0.0, 0.0});
    EXPECT_FALSE(v.accepted);
    EXPECT_EQ(v.decidedBy(), "repeat_check");
    // The repeat check off: the single estimate decides, as before it.
    GoalAcceptanceOptions single;
    single.repeated.count = 0;
    GoalAcceptance one(rig, single, 0.09, registration);
    one.setGoal(&plain);
    one.observe(Correspondences{}, plain.image);
    v = one.check({0.004, -0.003, 0.0});
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.repeat, CheckOutcome::kOff);
    EXPECT_EQ(v.decidedBy(), "floor_check_deferred");
    EXPECT_EQ(one.check({0.03, 0.0, 0.0}).decidedBy(), "estimate");
  }
  GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, registration);
  goal.setGoal(&key);
  repeatEstimate(goal, {0.004, -0.003, 0.0});
  {
    SCOPED_TRACE("the view's floor is grain-free (washed out): too few patches found");
    goal.observe(Correspondences{}, floorView(rig, {}, floorTexture(1.0, 99)));
    const GoalVerdict v = goal.check({0.004, -0.003, 0.0});
    EXPECT_TRUE(v.accepted) << goal.describe({});
    EXPECT_EQ(v.floor, CheckOutcome::kDeferred);
    EXPECT_EQ(v.decidedBy(), "repeat_check");
    EXPECT_NE(v.deferred.find("floor patches found"), std::string::npos) << v.deferred;
    EXPECT_FALSE(v.registered);
  }
  {
    SCOPED_TRACE("the found patches do not move as one floor");
    // Blocks of the key image moved by different amounts: each patch is found,
    // displaced, but no planar motion of the floor explains them together.
    cv::Mat shuffled(key.image.size(), CV_8UC1, cv::Scalar(128));
    cv::RNG rng(3);
    const int b = 48;
    for (int y0 = 0; y0 < key.image.rows; y0 += b)
      for (int x0 = 0; x0 < key.image.cols; x0 += b) {
        const int dx = rng.uniform(-12, 13), dy = rng.uniform(-12, 13);
        for (int y = y0; y < std::min(y0 + b, key.image.rows); ++y)
          for (int x = x0; x < std::min(x0 + b, key.image.cols); ++x) {
            const int sx = std::clamp(x - dx, 0, key.image.cols - 1), sy = std::clamp(y - dy, 0, key.image.rows - 1);
            shuffled.at<uchar>(y, x) = key.image.at<uchar>(sy, sx);
          }
      }
    goal.observe(Correspondences{}, shuffled);
    const GoalVerdict v = goal.check({0.004, -0.003, 0.0});
    std::printf("[figures] synthetic floor, shuffled blocks: %s\n", goal.describe({}).c_str());
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.floor, CheckOutcome::kDeferred);
    EXPECT_NE(v.deferred.find("one floor motion"), std::string::npos) << v.deferred;
  }
  {
    SCOPED_TRACE("a measurement too noisy for the tolerance");
    // The view of the key pose warped by a smooth random displacement of about
    // 2 px (a floor that is not flat, not where the calibration puts it): the
    // patches are found, they register, but they scatter about the registered
    // motion by more than half of a 1 cm tolerance, and less than half of 2.5 cm.
    cv::Mat dx(key.image.size(), CV_32F), dy(key.image.size(), CV_32F);
    cv::RNG rng(5);
    for (cv::Mat* d : {&dx, &dy}) {
      rng.fill(*d, cv::RNG::NORMAL, 0.0, 1.0);
      cv::GaussianBlur(*d, *d, cv::Size(0, 0), 12.0);
      cv::Scalar mean, sd;
      cv::meanStdDev(*d, mean, sd);
      *d *= 2.0 / sd[0];
    }
    cv::Mat map_x(key.image.size(), CV_32F), map_y(key.image.size(), CV_32F);
    for (int y = 0; y < key.image.rows; ++y)
      for (int x = 0; x < key.image.cols; ++x) {
        map_x.at<float>(y, x) = x + dx.at<float>(y, x);
        map_y.at<float>(y, x) = y + dy.at<float>(y, x);
      }
    cv::Mat warped;
    cv::remap(key.image, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    GoalAcceptanceOptions o;
    o.max_floor_shift = 0.01;
    GoalAcceptance strict(rig, o, 0.09, registration);
    strict.setGoal(&key);
    repeatEstimate(strict, {0.004, -0.003, 0.0});
    strict.observe(Correspondences{}, warped);
    goal.observe(Correspondences{}, warped);
    const GoalVerdict loose = goal.check({0.004, -0.003, 0.0});
    EXPECT_EQ(loose.floor, CheckOutcome::kAgrees) << goal.describe({});  // measures at 2.5 cm
    const GoalVerdict v = strict.check({0.004, -0.003, 0.0});
    std::printf("[figures] synthetic floor, warped view: %s\n", strict.describe({}).c_str());
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.floor, CheckOutcome::kDeferred);
    EXPECT_TRUE(v.deferred.find("scatter") != std::string::npos ||
                v.deferred.find("too uncertain") != std::string::npos)
        << v.deferred;
  }
}

TEST(GoalAcceptance, FewerThanHalfOfThePatchesFoundStillMeasure) {
  // The recorded-sequence failure: fewer than half of the goal's floor patches
  // found (a floor partly washed out), the robot on the goal. The patches that
  // are found register as one floor at the key pose: measured, and it agrees.
  const CameraRig rig = loadCameraRig("perspective");
  const cv::Mat texture = floorTexture(30.0);
  const KeyImage key = floorKey(rig, texture);
  GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, KeyStateEstimatorOptions{}.floor);
  goal.setGoal(&key);
  cv::Mat view = key.image.clone();
  view.colRange(0, view.cols * 3 / 5).setTo(cv::Scalar(128));
  goal.observe(Correspondences{}, view);
  const GoalVerdict v = goal.check({0.0002, 0.0, 0.0});
  const std::string text = goal.describe({});
  std::printf("[figures] synthetic floor, 60 %% of the view flat: %s\n", text.c_str());
  const int found = std::stoi(text.substr(text.find("found ") + 6));
  const int of = std::stoi(text.substr(text.find(" of ", text.find("found ")) + 4));
  EXPECT_LT(2 * found, of);
  EXPECT_TRUE(v.accepted);
  EXPECT_EQ(v.floor, CheckOutcome::kAgrees) << v.deferred;
}

TEST(GoalAcceptance, TheRepeatCheckStandsInForTheFloorCheckOnly) {
  const CameraRig rig = loadCameraRig("perspective");
  const FloorMotionOptions registration = KeyStateEstimatorOptions{}.floor;
  {
    SCOPED_TRACE("no floor to check: estimates that scatter more than the tolerances allow measure nothing");
    const KeyImage plain = floorKey(rig, floorTexture(1.0));
    GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, registration);
    goal.setGoal(&plain);
    goal.observe(Correspondences{}, plain.image);
    // The lab's goal of seed 2 (docs/design.md §2.10.18): estimates of the
    // taught plane scattered by 2 cm about a pose 6 cm off, one of them on
    // the goal.
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int i = 0; i < 15; ++i) goal.observeEstimate({noise(rng), 0.04 + noise(rng), 0.0}, {});
    const GoalVerdict v = goal.check({0.004, 0.007, 0.0});
    std::printf("[figures] scattered estimates: %s\n", goal.describe({0.004, 0.007, 0.0}).c_str());
    EXPECT_FALSE(v.accepted);
    EXPECT_TRUE(v.unmeasured);
    EXPECT_FALSE(v.wait);  // there were enough: more of the same would not help
    EXPECT_EQ(v.repeat, CheckOutcome::kDeferred);
    EXPECT_EQ(v.decidedBy(), "unmeasured");
    EXPECT_NE(v.deferred.find("scatter"), std::string::npos) << v.deferred;
    // A looser tolerance on the scatter lets the median decide: 4 cm off, vetoed.
    GoalAcceptanceOptions loose;
    loose.max_repeat_scatter = 1.0;
    loose.lateral_tolerance = loose.longitudinal_tolerance = 0.04;
    GoalAcceptance wide(rig, loose, 0.09, registration);
    wide.setGoal(&plain);
    wide.observe(Correspondences{}, plain.image);
    for (int i = 0; i < 15; ++i) wide.observeEstimate({0.001 * (i % 5), 0.05 + 0.001 * (i % 3), 0.0}, {});
    EXPECT_EQ(wide.check({0.004, 0.007, 0.0}).decidedBy(), "repeat_check");
    EXPECT_FALSE(wide.lastVerdict().accepted);
  }
  {
    SCOPED_TRACE("the floor check measures: it decides, the repeat check is not consulted");
    const KeyImage key = floorKey(rig, floorTexture(30.0));
    GoalAcceptance goal(rig, GoalAcceptanceOptions{}, 0.09, registration);
    goal.setGoal(&key);
    goal.observe(Correspondences{}, key.image);
    repeatEstimate(goal, {0.03, 0.0, 0.0});  // estimates off, of a wrong scale say
    const GoalVerdict v = goal.check({0.005, 0.0, 0.0});
    EXPECT_TRUE(v.accepted) << goal.describe({});
    EXPECT_EQ(v.floor, CheckOutcome::kAgrees);
    EXPECT_EQ(v.repeat, CheckOutcome::kOff);
    EXPECT_EQ(v.decidedBy(), "floor_check");
    // The estimates are forgotten with another goal, kept with the same one.
    goal.setGoal(&key);
    EXPECT_EQ(goal.check({0.005, 0.0, 0.0}).floor, CheckOutcome::kAgrees);
    const KeyImage other = floorKey(rig, floorTexture(1.0));
    goal.setGoal(&other);
    goal.observe(Correspondences{}, other.image);
    EXPECT_TRUE(goal.check({0.005, 0.0, 0.0}).wait);
  }
  GoalAcceptanceOptions bad;
  bad.max_repeat_scatter = 0.0;
  bad.repeated.min_count = 0;
  try {
    GoalAcceptance(rig, bad, 0.09, registration);
    ADD_FAILURE() << "bad options accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("max_repeat_scatter = 0"), std::string::npos) << what;
    EXPECT_NE(what.find("repeated: repeated estimates options: min_count = 0"), std::string::npos) << what;
  }
}
