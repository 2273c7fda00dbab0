#include <gtest/gtest.h>

#include <cmath>

#include "tracking_scenes.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/floor_motion.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/feature_detector.h"

namespace vmnav {
namespace {

struct Errors {
  int pairs = 0, wrong = 0;
  double se = 0.0;  // squared error of the right ones (px^2)
  int right() const { return pairs - wrong; }
  double rms() const { return right() ? std::sqrt(se / right()) : 0.0; }
};

// Compares every returned pair with the exact transfer of its key pixel.
// A pair farther than 3 px from the truth (or seeing no scene point) is wrong.
void score(const test::RayCastScene& scene, const CentralCamera& cam,
           const vpHomogeneousMatrix& wMk, const vpHomogeneousMatrix& wMc,
           const Correspondences& c, Errors* e) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    ++e->pairs;
    auto t = test::transfer(scene, cam, wMk, wMc, Eigen::Vector2d(c.key_px[i].x, c.key_px[i].y));
    const double d = t ? std::hypot(t->x() - c.cur_px[i].x, t->y() - c.cur_px[i].y) : 1e9;
    if (d > 3.0)
      ++e->wrong;
    else
      e->se += d * d;
  }
}

TEST(FeatureCorrespondenceSource, OptionsValidation) {
  FeatureCorrespondenceOptions o;
  EXPECT_NO_THROW(o.validate());
  o.klt_window = 4;
  o.min_verified = 1;
  o.guide_max_shift = 0.0;
  o.detector.max_features = -1;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("max_features"), std::string::npos) << m;
  }
  o.detector.max_features = 100;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("klt_window"), std::string::npos) << m;
    EXPECT_NE(m.find("min_verified"), std::string::npos) << m;
    EXPECT_NE(m.find("guide_max_shift"), std::string::npos) << m;
  }
  FeatureCorrespondenceSource src(CentralCamera::pinhole(64, 48, 50));
  EXPECT_TRUE(src.update(cv::Mat(48, 64, CV_8U, cv::Scalar(0))).lost);  // no target yet
  EXPECT_THROW(src.setTarget(TrackingTarget{}), InputError);
}

// Perspective camera, robot-like motion in front of a poster wall: forward,
// sideways, turning. Correspondences are checked against the true projection.
TEST(FeatureCorrespondenceSource, PerspectiveAccurateAgainstGroundTruth) {
  const CameraRig rig = loadCameraRig("perspective");
  const CentralCamera& cam = rig.camera;
  const test::RayCastScene scene = test::posterWall();
  test::RayCastRenderer renderer(cam, 2);
  auto pose = [&](int k) {
    const double t = k / 59.0;
    return test::robotPose(-0.6 + 0.7 * t, 0.25 * std::sin(2.0 * t), 0.12 * std::sin(3.0 * t)) *
           rig.rMc;
  };
  FeatureCorrespondenceSource src(cam);
  const vpHomogeneousMatrix wMk = pose(0);
  const cv::Mat key = renderer.render(scene, wMk);
  src.setTarget(TrackingTarget{0, key, {}});
  Errors all;
  int rematches = 0;
  for (int k = 1; k < 60; ++k) {
    const vpHomogeneousMatrix wMc = pose(k);
    CorrespondenceResult r = src.update(renderer.render(scene, wMc));
    ASSERT_FALSE(r.lost) << "frame " << k << ": " << r.reason;
    ASSERT_TRUE(r.verified);
    EXPECT_GE(r.pairs.size(), 60u) << "frame " << k;
    rematches += r.reinitialized;
    Errors e;
    score(scene, cam, wMk, wMc, r.pairs, &e);
    if (getenv("VMNAV_VERBOSE")) std::printf("frame %d: %d pairs, rms %.3f, anchored %d\n", k, e.pairs, e.rms(), src.stats().anchored);
    EXPECT_GE(e.right(), 0.9 * e.pairs) << "frame " << k;
    EXPECT_LE(e.rms(), 1.0) << "frame " << k;
    all.pairs += e.pairs;
    all.wrong += e.wrong;
    all.se += e.se;
  }
  std::printf("perspective: %d pairs, %.2f %% right, RMS %.3f px, %d re-matches\n", all.pairs,
              100.0 * all.right() / all.pairs, all.rms(), rematches);
  EXPECT_LE(all.rms(), 0.5);
}

// Guided matching: in a corridor whose floor descriptors match poorly, the floor
// key features predicted with the floor's homography for the true motion are
// aligned where the exact transfer puts them.
TEST(FeatureCorrespondenceSource, GuidedMatchingAddsAccurateFloorPairs) {
  const CameraRig rig = loadCameraRig("perspective");
  const CentralCamera& cam = rig.camera;
  const test::RayCastScene scene = test::texturedCorridor();
  test::RayCastRenderer renderer(cam, 2);
  const vpHomogeneousMatrix wMrk = test::robotPose(2.0, 0.0, 0.0), wMrc = test::robotPose(1.75, 0.06, 0.04);
  const vpHomogeneousMatrix wMk = wMrk * rig.rMc, wMc = wMrc * rig.rMc;
  FeatureCorrespondenceOptions o;
  o.output_all_tracked = true;
  FeatureCorrespondenceSource src(cam, o);
  const cv::Mat key = renderer.render(scene, wMk), cur = renderer.render(scene, wMc);
  TrackingTarget target{0, key, detectFeatures(key, src.mask(), o.detector)};
  std::vector<bool> floor(target.features.keypoints.size(), false);
  int floor_features = 0;
  for (std::size_t i = 0; i < floor.size(); ++i) {
    Eigen::Vector2d p;
    const auto ray = cam.lift(Eigen::Vector2d(target.features.keypoints[i].pt.x, target.features.keypoints[i].pt.y));
    floor[i] = ray && floorPoint(*ray, rig.rMc, 0.09, p);
    floor_features += floor[i];
  }
  src.setTarget(target);
  const CorrespondenceResult plain = src.update(cur);
  ASSERT_FALSE(plain.lost) << plain.reason;
  EXPECT_EQ(src.stats().guided, 0);
  // A mask of the wrong size is ignored.
  src.guide(Eigen::Matrix3d::Identity(), std::vector<bool>(3, true));
  src.update(cur);
  EXPECT_EQ(src.stats().guided, 0);

  const vpRotationMatrix R = rig.rMc.getRotationMatrix();
  const Eigen::Vector3d n_k(-R[2][0], -R[2][1], -R[2][2]);
  src.guide(homographyFromMotion(wMrk.inverse() * wMrc, rig.rMc, n_k, rig.rMc[2][3]), floor);
  const CorrespondenceResult guided = src.update(cur);
  ASSERT_FALSE(guided.lost) << guided.reason;
  const int added = src.stats().guided;
  EXPECT_GE(added, 20) << "of " << floor_features << " floor features";
  Errors e;
  score(scene, cam, wMk, wMc, guided.pairs, &e);
  std::printf("[figures] guided floor matching: %zu pairs before, %zu after (%d guided of %d floor features), "
              "%d wrong, RMS %.3f px\n",
              plain.pairs.size(), guided.pairs.size(), added, floor_features, e.wrong, e.rms());
  EXPECT_GT(guided.pairs.size(), plain.pairs.size());
  EXPECT_LE(e.wrong, e.pairs / 10);
  EXPECT_LE(e.rms(), 1.0);

  // A wrong prediction (the robot 5 cm further along, 2 cm aside): guided
  // matching must not pull the floor features where that prediction puts them
  // (they would confirm it); those it adds (where the prediction is within a few
  // pixels of the truth) are at their true positions.
  const vpHomogeneousMatrix wMwrong = test::robotPose(1.80, 0.08, 0.04);
  FeatureCorrespondenceSource src2(cam, o);
  src2.setTarget(target);
  src2.update(cur);
  src2.guide(homographyFromMotion(wMrk.inverse() * wMwrong, rig.rMc, n_k, rig.rMc[2][3]), floor);
  const CorrespondenceResult misled = src2.update(cur);
  Errors e2;
  score(scene, cam, wMk, wMc, misled.pairs, &e2);
  std::printf("[figures] guided floor matching from a prediction 5.4 cm off: %d guided (%d from the true one), "
              "%d wrong of %d pairs\n",
              src2.stats().guided, added, e2.wrong, e2.pairs);
  EXPECT_LT(src2.stats().guided, added);
  EXPECT_LE(e2.wrong, e.wrong + 2);
}

// Catadioptric camera (axis down, floor is the dominant plane) driving through
// a textured room: the FOV mask is respected and pairs are right.
TEST(FeatureCorrespondenceSource, CatadioptricAccurateAndInsideMask) {
  const CameraRig rig = loadCameraRig("catadioptric");
  const CentralCamera& cam = rig.camera;
  const test::RayCastScene scene = test::texturedRoom();
  test::RayCastRenderer renderer(cam, 1);
  auto pose = [&](int k) {
    const double t = k / 39.0;
    return test::robotPose(-1.0 + 1.0 * t, 0.2 * t * t, 0.5 * t) * rig.rMc;
  };
  FeatureCorrespondenceSource src(cam);
  const vpHomogeneousMatrix wMk = pose(0);
  src.setTarget(TrackingTarget{0, renderer.render(scene, wMk), {}});
  const cv::Mat mask = cam.fieldOfViewMask();
  Errors all;
  for (int k = 1; k < 40; ++k) {
    const vpHomogeneousMatrix wMc = pose(k);
    CorrespondenceResult r = src.update(renderer.render(scene, wMc));
    ASSERT_FALSE(r.lost) << "frame " << k << ": " << r.reason;
    EXPECT_GE(r.pairs.size(), 40u) << "frame " << k;
    for (const auto& p : r.pairs.cur_px) ASSERT_GT(mask.at<uchar>(cvRound(p.y), cvRound(p.x)), 0);
    for (std::size_t i = 0; i < r.pairs.size(); ++i) {
      EXPECT_NEAR(r.pairs.cur_rays[i].norm(), 1.0, 1e-9);
      EXPECT_NEAR(r.pairs.key_rays[i].norm(), 1.0, 1e-9);
    }
    Errors e;
    score(scene, cam, wMk, wMc, r.pairs, &e);
    if (getenv("VMNAV_VERBOSE")) std::printf("frame %d: %d pairs, rms %.3f, anchored %d\n", k, e.pairs, e.rms(), src.stats().anchored);
    EXPECT_GE(e.right(), 0.9 * e.pairs) << "frame " << k;
    EXPECT_LE(e.rms(), 1.0) << "frame " << k;
    all.pairs += e.pairs;
    all.wrong += e.wrong;
    all.se += e.se;
  }
  std::printf("catadioptric: %d pairs, %.2f %% right, RMS %.3f px\n", all.pairs,
              100.0 * all.right() / all.pairs, all.rms());
}

// The target switches to a key image far from the current view: matching from
// scratch finds it; an unrelated image reports lost, not an exception.
TEST(FeatureCorrespondenceSource, TargetSwitchAndLost) {
  const CameraRig rig = loadCameraRig("perspective");
  const test::RayCastScene scene = test::posterWall();
  test::RayCastRenderer renderer(rig.camera, 1);
  const vpHomogeneousMatrix wMk = test::robotPose(-0.2, 0.1, 0.05) * rig.rMc;
  const vpHomogeneousMatrix wMc = test::robotPose(-0.7, -0.2, -0.1) * rig.rMc;
  const cv::Mat key = renderer.render(scene, wMk);
  FeatureCorrespondenceSource src(rig.camera);
  src.setTarget(TrackingTarget{3, key, detectFeatures(key, cv::Mat())});
  CorrespondenceResult r = src.update(renderer.render(scene, wMc));
  ASSERT_FALSE(r.lost) << r.reason;
  EXPECT_TRUE(r.reinitialized);
  Errors e;
  score(scene, rig.camera, wMk, wMc, r.pairs, &e);
  EXPECT_GE(e.right(), 0.9 * e.pairs);
  EXPECT_GE(e.pairs, 60);
  cv::Mat noise(key.size(), CV_8U);
  cv::randu(noise, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  CorrespondenceResult lost = src.update(noise);
  EXPECT_TRUE(lost.lost);
  EXPECT_FALSE(lost.reason.empty());
  EXPECT_TRUE(src.update(cv::Mat()).lost);  // dropped frame
}

}  // namespace
}  // namespace vmnav
