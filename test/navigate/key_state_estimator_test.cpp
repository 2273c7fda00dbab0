// The state (s, y, theta) against a key image, measured on views rendered by the
// simulator at known offsets, compared with the ground truth.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/feature_detector.h"

using namespace vmnav;

namespace {

struct Offset {
  double s, y, theta_deg;
};

/// The key poses of the catadioptric epipolar tests (default world).
const Pose2D kEpipolarKeys[] = {{3.4, 2.4, M_PI / 2}, {6.0, 3.8, 0.0}, {9.5, 5.2, M_PI / 2}};

/// For each key pose of kEpipolarKeys and each offset (s, y in the key robot
/// frame, m; theta, deg): `f(key, offset, correspondences)`, the rendered view
/// from the offset pose tracked against the rendered key image.
template <class F>
void forEachRenderedPair(const CameraRig& rig, const std::vector<Offset>& offsets, F f) {
  const World world = loadWorld(resolveDataFile("default", "worlds", ".yaml"));
  Renderer renderer(world, rig.camera);
  for (const Pose2D& k : kEpipolarKeys) {
    const cv::Mat key_img = renderer.renderGray(toHomogeneous(k) * rig.rMc);
    TrackingTarget target;
    target.key_id = 0;
    target.image = key_img;
    target.features = detectFeatures(key_img, rig.camera.fieldOfViewMask());
    for (const Offset& o : offsets) {
      const double c = std::cos(k.yaw), s = std::sin(k.yaw), th = o.theta_deg * M_PI / 180;
      const Pose2D cur{k.x + c * o.s - s * o.y, k.y + s * o.s + c * o.y, k.yaw + th};
      FeatureCorrespondenceOptions fo;
      fo.output_all_tracked = true;
      FeatureCorrespondenceSource source(rig.camera, fo);
      source.setTarget(target);
      f(k, o, source.update(renderer.renderGray(toHomogeneous(cur) * rig.rMc)));
    }
  }
}

/// The camera centre's displacement (key level axes, m) for the robot at (s, y,
/// theta) in the key robot frame, the camera at `r_tc` on the robot.
Eigen::Vector2d cameraShift(double s, double y, double theta, const Eigen::Vector2d& r_tc) {
  return Eigen::Vector2d(s, y) + Eigen::Rotation2Dd(theta) * r_tc - r_tc;
}

void checkCamera(const std::string& preset, double tol_pos_m, double tol_rel, double tol_theta_deg,
                 double tol_direction_deg, bool refine_epipolar = false) {
  const World world = loadWorld(resolveDataFile("default", "worlds", ".yaml"));
  const CameraRig rig = loadCameraRig(preset);
  Renderer renderer(world, rig.camera);
  KeyStateEstimatorOptions eo;
  eo.refine_epipolar = refine_epipolar;
  KeyStateEstimator estimator(rig, eo);
  // Key poses along the default paths (room A, corridor, room B).
  const Pose2D keys[] = {{3.4, 2.4, M_PI / 2}, {6.0, 3.8, 0.0}, {9.5, 5.2, M_PI / 2}};
  const Offset offsets[] = {{-0.8, 0.0, 0.0},  {-0.5, 0.2, 10.0},  {-0.5, -0.2, -10.0}, {-0.3, 0.1, 15.0},
                            {-1.0, -0.3, 5.0}, {-0.1, 0.05, -3.0}, {0.05, -0.02, 2.0},  {-0.6, 0.0, -15.0}};
  int n = 0, n_floor = 0;
  double worst_pos = 0, worst_theta = 0;
  for (const Pose2D& k : keys) {
    const vpHomogeneousMatrix wMk = toHomogeneous(k);
    const cv::Mat key_img = renderer.renderGray(wMk * rig.rMc);
    TrackingTarget target;
    target.key_id = 0;
    target.image = key_img;
    target.features = detectFeatures(key_img, rig.camera.fieldOfViewMask());
    for (const Offset& o : offsets) {
      const double c = std::cos(k.yaw), s = std::sin(k.yaw);
      const Pose2D cur{k.x + c * o.s - s * o.y, k.y + s * o.s + c * o.y, k.yaw + o.theta_deg * M_PI / 180};
      const cv::Mat cur_img = renderer.renderGray(toHomogeneous(cur) * rig.rMc);
      FeatureCorrespondenceOptions fo;
      fo.output_all_tracked = true;
      FeatureCorrespondenceSource source(rig.camera, fo);
      source.setTarget(target);
      const CorrespondenceResult corr = source.update(cur_img);
      estimator.reset();
      const KeyStateEstimate est = estimator.estimate(corr.pairs, 2.0, false, 0);
      ASSERT_TRUE(est.ok) << preset << " key (" << k.x << "," << k.y << ") offset " << o.s << "," << o.y;
      const double ds = est.state.s - o.s, dy = est.state.y - o.y;
      const double dth = (est.state.theta - o.theta_deg * M_PI / 180) * 180 / M_PI;
      const double dist = std::hypot(o.s, o.y);
      std::printf("[figures] %s key(%.1f,%.1f) offset s=%+.2f y=%+.2f th=%+5.1f: est s=%+.3f y=%+.3f th=%+6.2f "
                  "(err %.1f mm, %.2f deg, floor=%d, inliers=%d, epipolar=%d)\n",
                  preset.c_str(), k.x, k.y, o.s, o.y, o.theta_deg, est.state.s, est.state.y,
                  est.state.theta * 180 / M_PI, 1000 * std::hypot(ds, dy), dth, est.floor_plane, est.inliers,
                  est.epipolar_refined);
      EXPECT_LE(std::abs(dth), tol_theta_deg) << preset;
      if (est.floor_plane) {
        // The floor's distance is the camera height: the estimate is metric.
        EXPECT_LE(std::hypot(ds, dy), tol_pos_m + tol_rel * dist) << preset;
        ++n_floor;
      } else if (dist > 0.15) {
        // Another plane at an unknown distance (dk): the translation is right up
        // to scale, so its direction must be.
        const double dir_err = std::remainder(std::atan2(est.state.y, est.state.s) - std::atan2(o.y, o.s), 2 * M_PI);
        EXPECT_LE(std::abs(dir_err) * 180 / M_PI, tol_direction_deg) << preset << " direction of the translation";
      }
      worst_pos = std::max(worst_pos, std::hypot(ds, dy));
      worst_theta = std::max(worst_theta, std::abs(dth));
      ++n;
    }
  }
  std::printf("[figures] %s: %d views (%d on the floor plane), worst position error %.1f mm, worst heading "
              "error %.2f deg\n",
              preset.c_str(), n, n_floor, 1000 * worst_pos, worst_theta);
}

}  // namespace

TEST(KeyStateEstimator, PerspectiveRenderedViews) { checkCamera("perspective", 0.01, 0.03, 3.0, 30.0); }

// Measured worst cases on the default world: up to 2.9 deg of heading
// and a 27 deg error of the translation direction (a wall plane at a grazing
// angle, unknown distance); the bounds are set just above them.
TEST(KeyStateEstimator, CatadioptricRenderedViews) { checkCamera("catadioptric", 0.01, 0.03, 3.0, 30.0); }

// The planar epipolar refinement (off by default): on a perspective camera it
// helps some views (-2.0 -> -0.01 deg) and hurts others (0.01 -> -2.57 deg): with
// a 74 deg field of view, a sideways translation and a rotation about z are
// confused by the epipolar constraint too.
TEST(KeyStateEstimator, PerspectiveRenderedViewsEpipolar) {
  checkCamera("perspective", 0.01, 0.03, 3.0, 30.0, true);
}

// The epipolar refinement of an unknown plane's estimate, as the navigator runs
// it with a catadioptric camera (docs/design.md §2.10.16): the range from a
// prior that is 4 % long (odometric drift), the heading and direction of travel
// from every pair. The estimate's range is the prior's, its direction the true
// one within the bound; the taught plane and the floor are left as measured.
TEST(KeyStateEstimator, CatadioptricUnknownPlaneEpipolarWithTheRangeOfThePrior) {
  const CameraRig rig = loadCameraRig("catadioptric");
  KeyStateEstimatorOptions eo;
  eo.refine_epipolar = true;
  KeyStateEstimator estimator(rig, eo);
  const std::vector<Offset> offsets = {{-0.8, 0.0, 0.0}, {-0.5, 0.2, 10.0}, {-0.5, -0.2, -10.0},
                                       {-0.3, 0.1, 15.0}, {-1.0, -0.3, 5.0}, {-0.6, 0.0, -15.0}};
  const Eigen::Vector2d r_tc(rig.rMc[0][3], rig.rMc[1][3]);
  int refined = 0;
  double worst_dir = 0, worst_range = 0;
  forEachRenderedPair(rig, offsets, [&](const Pose2D& k, const Offset& o, const CorrespondenceResult& corr) {
    const double th = o.theta_deg * M_PI / 180;
    // The camera centres' displacement, true and as the prior has it (4 % long).
    const Eigen::Vector2d p_true = cameraShift(o.s, o.y, th, r_tc);
    const PlanarState prior{o.s * 1.04, o.y * 1.04, th};
    estimator.reset();
    const KeyStateEstimate est = estimator.estimate(corr.pairs, 2.0, false, 0, &prior);
    ASSERT_TRUE(est.ok);
    if (!est.epipolar_refined) return;
    EXPECT_FALSE(est.floor_plane);
    EXPECT_FALSE(est.key_plane);
    ++refined;
    const Eigen::Vector2d p_est = cameraShift(est.state.s, est.state.y, est.state.theta, r_tc);
    const Eigen::Vector2d p_prior = cameraShift(prior.s, prior.y, th, r_tc);
    const double dir_err = std::abs(std::remainder(std::atan2(p_est.y(), p_est.x()) -
                                                        std::atan2(p_true.y(), p_true.x()), 2 * M_PI)) * 180 / M_PI;
    const double range_err = std::abs(p_est.norm() - p_prior.norm());
    std::printf("[figures] key(%.1f,%.1f) offset s=%+.2f y=%+.2f th=%+5.1f: est s=%+.3f y=%+.3f, direction "
                "error %.2f deg, range %.4f m (prior %.4f, true %.4f)\n",
                k.x, k.y, o.s, o.y, o.theta_deg, est.state.s, est.state.y, dir_err, p_est.norm(), p_prior.norm(),
                p_true.norm());
    worst_dir = std::max(worst_dir, dir_err);
    worst_range = std::max(worst_range, range_err);
    EXPECT_LE(dir_err, 0.5);  // measured: at most 0.19 deg
    EXPECT_LE(range_err, 1e-9);
  });
  std::printf("[figures] %d estimates refined, worst direction error %.2f deg, worst range gap to the prior %.1e m\n",
              refined, worst_dir, worst_range);
  EXPECT_GE(refined, 3);
}

// A frame whose pairs fit no plane (here: the homography asks for more inliers
// than there are pairs), as the navigator runs it with a catadioptric camera
// (docs/design.md §2.10.17): the heading and the direction of travel from the
// epipolar constraint alone, the range from a prior that is 4 % long, 4 cm to
// the side and 3 deg turned (odometric drift). The estimate corrects the
// heading and the direction; its range is the prior's. Without a prior, or not
// asked for, there is no estimate.
TEST(KeyStateEstimator, CatadioptricNoPlaneFromTheEpipolarConstraintAlone) {
  const CameraRig rig = loadCameraRig("catadioptric");
  KeyStateEstimatorOptions eo;
  eo.refine_epipolar = true;
  eo.epipolar_without_plane = true;
  eo.min_inliers = 100000;  // no homography
  KeyStateEstimator estimator(rig, eo);
  KeyStateEstimatorOptions off = eo;
  off.epipolar_without_plane = false;
  KeyStateEstimator without(rig, off);
  // The last two within 0.15 m of the key image, where a homography's estimate
  // is not refined: there the sideways error is checked, not the direction.
  const std::vector<Offset> offsets = {{-0.8, 0.0, 0.0},  {-0.5, 0.2, 10.0}, {-0.5, -0.2, -10.0},
                                       {-0.3, 0.1, 15.0}, {-1.0, -0.3, 5.0}, {-0.6, 0.0, -15.0},
                                       {-0.1, 0.03, 5.0}, {-0.07, -0.02, -8.0}};
  const Eigen::Vector2d r_tc(rig.rMc[0][3], rig.rMc[1][3]);
  int estimated = 0, views = 0;
  double worst_dir = 0, worst_theta = 0, prior_dir = 0;
  auto angle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::abs(std::remainder(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x()), 2 * M_PI)) * 180 / M_PI;
  };
  forEachRenderedPair(rig, offsets, [&](const Pose2D& k, const Offset& o, const CorrespondenceResult& corr) {
    ++views;
    const double th = o.theta_deg * M_PI / 180;
    const Eigen::Vector2d p_true = cameraShift(o.s, o.y, th, r_tc);
    const PlanarState prior{o.s * 1.04, o.y * 1.04 + 0.04, th + 3.0 * M_PI / 180};
    const Eigen::Vector2d p_prior = cameraShift(prior.s, prior.y, prior.theta, r_tc);
    EXPECT_FALSE(estimator.estimate(corr.pairs, 2.0, false, 0, nullptr).ok);
    EXPECT_FALSE(without.estimate(corr.pairs, 2.0, false, 0, &prior).ok);
    const KeyStateEstimate est = estimator.estimate(corr.pairs, 2.0, false, 0, &prior);
    if (!est.ok) return;
    ++estimated;
    EXPECT_TRUE(est.epipolar_alone);
    EXPECT_TRUE(est.epipolar_refined);
    EXPECT_FALSE(est.floor_plane || est.key_plane);
    EXPECT_GE(est.inliers, eo.epipolar.min_inliers);
    EXPECT_EQ(static_cast<int>(est.inlier_indices.size()), est.inliers);
    const Eigen::Vector2d p_est = cameraShift(est.state.s, est.state.y, est.state.theta, r_tc);
    const double dir_err = angle(p_est, p_true), theta_err = std::abs(est.state.theta - th) * 180 / M_PI;
    std::printf("[figures] key(%.1f,%.1f) offset s=%+.2f y=%+.2f th=%+5.1f: %d inliers, direction error %.2f deg "
                "(prior %.2f), heading error %.2f deg (prior 3.00)\n",
                k.x, k.y, o.s, o.y, o.theta_deg, est.inliers, dir_err, angle(p_prior, p_true), theta_err);
    worst_theta = std::max(worst_theta, theta_err);
    prior_dir = std::max(prior_dir, angle(p_prior, p_true));
    if (p_true.norm() >= 0.15) {
      worst_dir = std::max(worst_dir, dir_err);
      EXPECT_LE(dir_err, 0.5);
    } else {
      const double side = std::abs(est.state.y - o.y), prior_side = std::abs(prior.y - o.y);
      std::printf("[figures]   near the key image: sideways error %.2f cm (the prior's %.2f cm)\n", 100 * side,
                  100 * prior_side);
      EXPECT_LE(side, 0.03);
    }
    EXPECT_LE(theta_err, 0.3);
    EXPECT_NEAR(p_est.norm(), p_prior.norm(), 1e-9);
  });
  std::printf("[figures] %d of %d views estimated without a plane; worst direction error %.2f deg (the prior's "
              "%.2f), worst heading error %.2f deg (the prior's 3.00)\n",
              estimated, views, worst_dir, prior_dir, worst_theta);
  EXPECT_GE(estimated, views - 2);
}

// Each bad option is refused with its name.
TEST(KeyStateEstimator, BadOptionsNameTheirField) {
  auto message = [](const KeyStateEstimatorOptions& o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(message(KeyStateEstimatorOptions{}).empty());
  KeyStateEstimatorOptions o;
  o.epipolar_alone_max_lateral_sigma = 0.0;
  EXPECT_NE(message(o).find("epipolar_alone_max_lateral_sigma"), std::string::npos) << message(o);
  o = {};
  o.epipolar_alone_max_lateral_sigma = std::nan("");
  EXPECT_NE(message(o).find("epipolar_alone_max_lateral_sigma"), std::string::npos);
  o = {};
  o.epipolar_min_baseline = -1.0;
  EXPECT_NE(message(o).find("epipolar_min_baseline"), std::string::npos);
  o = {};
  o.epipolar_max_theta_change = 0.0;
  EXPECT_NE(message(o).find("epipolar_max_theta_change"), std::string::npos);
  o = {};
  o.min_inliers = 3;
  EXPECT_NE(message(o).find("min_inliers"), std::string::npos);
  o = {};
  o.epipolar.min_inliers = 2;
  EXPECT_NE(message(o).find("min_inliers"), std::string::npos);
  const CameraRig rig = loadCameraRig("catadioptric");
  o = {};
  o.max_planes = 0;
  EXPECT_THROW(KeyStateEstimator(rig, o), InputError);
}
