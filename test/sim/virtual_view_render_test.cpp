// Virtual views against the renderer, and the side-by-side measure of two ways
// to find correspondences between a catadioptric and a perspective image
// (docs/design.md §2.11): the default world rendered by both cameras from one
// centre, the perspective robot turned 10 deg, so that every true
// correspondence is known from the rays alone, whatever the depth.
//   direct:  ORB in each camera's own image, matched;
//   virtual: ORB in the virtual view of the other camera's image, matched, the
//            virtual pixels taken back to the source image.
// A match is right when its source pixel lies within 3 px of where the ray of
// its target pixel lands in the source image.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/virtual_view.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/virtual_memory.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/world.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

CameraRig perspectiveAt(const CameraRig& cata) {
  CameraRig p = loadCameraRig("perspective");
  for (int i = 0; i < 3; ++i) p.rMc[i][3] = cata.rMc[i][3];
  return p;
}

/// Zero-mean normalized cross-correlation of two images over `mask`.
double ncc(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat fa, fb;
  a.convertTo(fa, CV_64F);
  b.convertTo(fb, CV_64F);
  const cv::Scalar ma = cv::mean(fa, mask), mb = cv::mean(fb, mask);
  fa -= ma[0];
  fb -= mb[0];
  cv::Mat zero = mask == 0;
  fa.setTo(0, zero);
  fb.setTo(0, zero);
  return fa.dot(fb) / std::sqrt(fa.dot(fa) * fb.dot(fb));
}

struct MatchCount {
  int matches = 0;
  int right = 0;
};

/// Matches features of `source_img` (camera `source`) to `target_img` (camera
/// `target`), either directly or in the virtual view of the source in the
/// target camera; counts the right ones by the rays (`view` maps target to source).
MatchCount countMatches(const cv::Mat& source_img, const cv::Mat& target_img, const VirtualView& view,
                        bool virtual_view) {
  const CentralCamera& source = view.source();
  const CentralCamera& target = view.target();
  const KeyFeatures tf = detectFeatures(target_img, target.fieldOfViewMask());
  KeyFeatures sf;
  if (virtual_view) {
    cv::Mat mask;
    cv::erode(view.validMask(), mask, cv::Mat(), cv::Point(-1, -1), 3);
    sf = detectFeatures(view.warp(source_img), mask & target.fieldOfViewMask());
  } else {
    sf = detectFeatures(source_img, source.fieldOfViewMask());
  }
  const std::vector<cv::DMatch> m = matchFeatures(tf, sf);
  MatchCount c;
  c.matches = static_cast<int>(m.size());
  for (const cv::DMatch& d : m) {
    const cv::Point2f pt = tf.keypoints[d.queryIdx].pt, ps = sf.keypoints[d.trainIdx].pt;
    const auto truth = view.toSource(Eigen::Vector2d(pt.x, pt.y));
    if (!truth) continue;
    Eigen::Vector2d got(ps.x, ps.y);
    if (virtual_view) {
      const auto back = view.toSource(got);  // the virtual pixel's source pixel
      if (!back) continue;
      got = *back;
    }
    // 3 target px of tolerance, in source px.
    if ((got - *truth).norm() <= 3.0 * std::max(1.0, view.scale())) ++c.right;
  }
  return c;
}

class VirtualViewRender : public ::testing::Test {
 protected:
  void SetUp() override {
    world = loadWorld("default");
    cata = loadCameraRig("catadioptric");
    persp = perspectiveAt(cata);
    const Pose2D pose = world.spawn;
    Pose2D turned = pose;
    turned.yaw += 10 * M_PI / 180;
    cata_img = renderView(world, cata, toHomogeneous(pose) * cata.rMc);
    persp_img = renderView(world, persp, toHomogeneous(turned) * persp.rMc);
    Pose2D away = pose;
    away.x += 0.5;
    away.yaw -= 20 * M_PI / 180;
    persp_away = renderView(world, persp, toHomogeneous(away) * persp.rMc);
    // The perspective camera turned 10 deg: the view between the cameras on
    // two robot poses with one centre, tRs = tRr' r'Rr rRs.
    CameraRig cata_turned = cata;
    const vpHomogeneousMatrix rMr2 = toHomogeneous(Pose2D{0.0, 0.0, 10 * M_PI / 180});
    cata_turned.rMc = rMr2.inverse() * cata.rMc;  // the catadioptric camera in the turned robot frame
    for (int i = 0; i < 3; ++i) cata_turned.rMc[i][3] = persp.rMc[i][3];
    c2p = std::make_unique<VirtualView>(VirtualView::betweenRigs(cata_turned, persp));
    p2c = std::make_unique<VirtualView>(VirtualView::betweenRigs(persp, cata_turned));
  }
  World world;
  CameraRig cata, persp;
  cv::Mat cata_img, persp_img, persp_away;
  std::unique_ptr<VirtualView> c2p, p2c;
};

TEST_F(VirtualViewRender, TheWarpedPanoramaLooksLikeThePerspectiveRender) {
  const cv::Mat warped = c2p->warp(cata_img);
  cv::Mat mask;
  cv::erode(c2p->validMask(), mask, cv::Mat(), cv::Point(-1, -1), 2);
  // Compared at the panorama's resolution: both low-passed alike.
  cv::Mat a, b, c;
  const double sigma = 0.5 / c2p->scale();
  cv::GaussianBlur(warped, a, cv::Size(0, 0), sigma);
  cv::GaussianBlur(persp_img, b, cv::Size(0, 0), sigma);
  cv::GaussianBlur(persp_away, c, cv::Size(0, 0), sigma);
  const double same = ncc(a, b, mask), other = ncc(a, c, mask);
  std::printf("catadioptric warped to perspective: NCC %.3f with the perspective render from the same centre, "
              "%.3f with one 0.5 m and 20 deg away\n",
              same, other);
  EXPECT_GT(same, 0.8);
  EXPECT_LT(other, same - 0.3);
}

TEST_F(VirtualViewRender, VirtualViewsGiveMoreRightCorrespondencesThanDirectMatching) {
  // Perspective robot on a catadioptric memory: the key image (panorama) seen
  // as the perspective camera would.
  const MatchCount c2p_direct = countMatches(cata_img, persp_img, *c2p, false);
  const MatchCount c2p_virtual = countMatches(cata_img, persp_img, *c2p, true);
  // Catadioptric robot on a perspective memory.
  const MatchCount p2c_direct = countMatches(persp_img, cata_img, *p2c, false);
  const MatchCount p2c_virtual = countMatches(persp_img, cata_img, *p2c, true);
  std::printf("catadioptric key, perspective view: direct %d right of %d matches, virtual view %d right of %d\n",
              c2p_direct.right, c2p_direct.matches, c2p_virtual.right, c2p_virtual.matches);
  std::printf("perspective key, catadioptric view: direct %d right of %d matches, virtual view %d right of %d\n",
              p2c_direct.right, p2c_direct.matches, p2c_virtual.right, p2c_virtual.matches);
  EXPECT_GT(c2p_virtual.right, 2 * c2p_direct.right);
  EXPECT_GT(p2c_virtual.right, 2 * p2c_direct.right);
  EXPECT_GE(c2p_virtual.right, 20);
  EXPECT_GE(p2c_virtual.right, 20);
}

/// A memory of two catadioptric key images on one path, with a plane normal and
/// a junction-free graph, seen through the perspective camera.
TEST_F(VirtualViewRender, AMemorySeenThroughAnotherCamera) {
  VisualMemory m(cata);
  std::vector<KeyImage> keys(2);
  Pose2D p = world.spawn;
  for (int i = 0; i < 2; ++i) {
    keys[i].image = renderView(world, cata, toHomogeneous(p) * cata.rMc);
    keys[i].features = detectFeatures(keys[i].image, cata.camera.fieldOfViewMask());
    keys[i].dk = 2.5 + i;
    keys[i].dk_estimated = true;
    keys[i].nk = Eigen::Vector3d(0.0, 0.6, 0.8);
    if (i > 0) keys[i].odo_from_previous = {0.4, 0.0, 0.0};
    p.x += 0.4 * std::cos(p.yaw);
    p.y += 0.4 * std::sin(p.yaw);
  }
  m.addPath("P0", keys);
  const CameraRig robot = loadCameraRig("perspective");
  ASSERT_TRUE(needsVirtualViews(m, robot));
  EXPECT_FALSE(needsVirtualViews(m, cata));
  const VirtualMemory v = viewThrough(m, robot);
  ASSERT_EQ(v.memory.size(), 2u);
  EXPECT_EQ(v.memory.rig.camera.parameters(), robot.camera.parameters());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(v.key_rMc[i][3], cata.rMc[i][3]);  // the key camera's centre
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(v.key_rMc[i][j], robot.rMc[i][j]);  // the robot camera's orientation
  }
  EXPECT_NEAR(v.centre_offset, std::hypot(0.10, 0.15), 1e-12);
  EXPECT_GT(v.overlap, 0.97);
  const VirtualView view = VirtualView::betweenRigs(cata, CameraRig{"", robot.camera, v.key_rMc, ""});
  for (int id : v.memory.path(0).key_ids) {
    const KeyImage& k = v.memory.keyImage(id);
    const KeyImage& o = m.keyImage(id);
    EXPECT_EQ(k.image.cols, robot.camera.width());
    EXPECT_EQ(k.image.rows, robot.camera.height());
    EXPECT_GT(k.features.keypoints.size(), 100u);
    EXPECT_DOUBLE_EQ(k.dk, o.dk);  // the centre does not move: the plane distance stays
    EXPECT_LT((k.nk - view.tRs() * o.nk).norm(), 1e-12);
    EXPECT_EQ(k.odo_from_previous, o.odo_from_previous);
    EXPECT_FALSE(k.global_descriptor.empty());
    // The share of the panorama's taught features in the perspective view: its
    // features mapped one by one.
    std::size_t seen = 0;
    for (const cv::KeyPoint& kp : o.features.keypoints) seen += view.toTarget({kp.pt.x, kp.pt.y}).has_value();
    EXPECT_DOUBLE_EQ(k.view_share, static_cast<double>(seen) / o.features.keypoints.size());
    EXPECT_GT(k.view_share, 0.05);
    EXPECT_LT(k.view_share, 0.6);  // a perspective view sees a part of the panorama
    EXPECT_GE(k.view_share, v.min_view_share);
    EXPECT_EQ(o.view_share, 1.0);  // the memory's own camera sees all of its key images
  }
  // The perspective robot at the first key pose, its camera at the key
  // camera's centre, sees what the virtual key image shows.
  CameraRig at_centre = robot;
  at_centre.rMc = v.key_rMc;
  const cv::Mat seen = renderView(world, at_centre, toHomogeneous(world.spawn) * at_centre.rMc);
  const KeyImage& first = v.memory.keyImage(v.memory.path(0).key_ids[0]);
  cv::Mat a, b;
  cv::GaussianBlur(first.image, a, cv::Size(0, 0), 0.5 / v.scale);
  cv::GaussianBlur(seen, b, cv::Size(0, 0), 0.5 / v.scale);
  EXPECT_GT(ncc(a, b, view.validMask()), 0.8);
  // Bad inputs: no camera, a key image without pixels.
  EXPECT_THROW(viewThrough(VisualMemory(), robot), InputError);
  VisualMemory graph_only(cata);
  keys[0].image = cv::Mat();
  keys[1].image = cv::Mat();
  graph_only.addPath("P0", keys);
  try {
    viewThrough(graph_only, robot);
    ADD_FAILURE() << "a memory without images was seen through another camera";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("image"), std::string::npos) << e.what();
  }
}

TEST_F(VirtualViewRender, TheWarpGoesTheWayThatKeepsTheViewWhole) {
  VisualMemory cata_memory(cata), persp_memory(loadCameraRig("perspective"));
  std::vector<KeyImage> keys(1);
  keys[0].image = cata_img;
  keys[0].features = detectFeatures(cata_img, cata.camera.fieldOfViewMask());
  cata_memory.addPath("P0", keys);
  keys[0].image = persp_img;
  keys[0].features = detectFeatures(persp_img, persp.camera.fieldOfViewMask());
  persp_memory.addPath("P0", keys);
  const CameraRig persp_rig = loadCameraRig("perspective");
  // One camera, or a calibration of it (5 % focal): nothing is warped.
  EXPECT_EQ(planMixedCameras(persp_memory, persp_rig).mode, MixedCameraMode::kNone);
  CameraRig recalibrated = persp_rig;
  recalibrated.camera = persp_rig.camera.perturbed(1.05, 1.05, 3.0, -3.0, 1.0);
  EXPECT_EQ(planMixedCameras(persp_memory, recalibrated).mode, MixedCameraMode::kNone);
  // A panorama covers the perspective view: the robot's frames are warped.
  const MixedCameraPlan p2c = planMixedCameras(persp_memory, cata);
  ASSERT_EQ(p2c.mode, MixedCameraMode::kCurrentViews);
  EXPECT_FALSE(p2c.key_views);
  ASSERT_TRUE(p2c.current_view);
  EXPECT_EQ(p2c.navigator_rig.camera.parameters(), persp_rig.camera.parameters());
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(p2c.navigator_rig.rMc[i][3], cata.rMc[i][3]);  // the robot's centre
  ASSERT_TRUE(p2c.key_rMc);
  EXPECT_DOUBLE_EQ((*p2c.key_rMc)[2][3], persp_rig.rMc[2][3]);  // the memory's camera
  EXPECT_GT(p2c.overlap, 0.98);
  // A perspective view does not cover the panorama: the key images are warped.
  const MixedCameraPlan c2p = planMixedCameras(cata_memory, persp_rig);
  ASSERT_EQ(c2p.mode, MixedCameraMode::kKeyViews);
  ASSERT_TRUE(c2p.key_views);
  EXPECT_FALSE(c2p.current_view);
  EXPECT_EQ(c2p.key_views->memory.size(), 1u);
  EXPECT_NE(c2p.describe().find("key views"), std::string::npos) << c2p.describe();
}

}  // namespace
}  // namespace vmnav
