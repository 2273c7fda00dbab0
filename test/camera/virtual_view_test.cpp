// Virtual views between central cameras, without rendering: the identity for
// one camera, rays mapped exactly between two rigs with one centre, the round
// trip of pixels, the overlap and sampling scale of the shipped cameras, and
// every bad input refused by name.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/virtual_view.h"
#include "vmnav/core/error.h"

using namespace vmnav;

namespace {

/// The perspective rig moved to the catadioptric rig's centre (one centre, two
/// orientations: the warp is exact).
CameraRig perspectiveAtCatadioptricCentre() {
  CameraRig p = loadCameraRig("perspective");
  const CameraRig c = loadCameraRig("catadioptric");
  for (int i = 0; i < 3; ++i) p.rMc[i][3] = c.rMc[i][3];
  return p;
}

Eigen::Vector3d inCamera(const vpHomogeneousMatrix& rMc, const Eigen::Vector3d& rX) {
  const vpHomogeneousMatrix cMr = rMc.inverse();
  const vpColVector p = cMr * vpColVector(std::vector<double>{rX.x(), rX.y(), rX.z(), 1.0});
  return {p[0], p[1], p[2]};
}

}  // namespace

TEST(VirtualView, OneCameraUnturnedIsTheIdentity) {
  const CameraRig rig = loadCameraRig("perspective");
  const VirtualView view(rig.camera, rig.camera, Eigen::Matrix3d::Identity());
  EXPECT_DOUBLE_EQ(view.overlap(), 1.0);
  EXPECT_NEAR(view.scale(), 1.0, 1e-6);
  cv::Mat img(rig.camera.height(), rig.camera.width(), CV_8UC1);
  cv::RNG(3).fill(img, cv::RNG::UNIFORM, 0, 255);
  const cv::Mat out = view.warp(img);
  EXPECT_LE(cv::norm(out, img, cv::NORM_INF), 1.0);  // bilinear at integer pixels
}

TEST(VirtualView, RaysOfOnePointMapBetweenRigsWithOneCentre) {
  const CameraRig cata = loadCameraRig("catadioptric");
  const CameraRig persp = perspectiveAtCatadioptricCentre();
  const VirtualView c2p = VirtualView::betweenRigs(cata, persp);
  const VirtualView p2c = VirtualView::betweenRigs(persp, cata);
  EXPECT_NEAR(c2p.centreOffset(), 0.0, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(1.0, 8.0), uy(-4.0, 4.0), uz(-0.5, 2.5);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d rX(ux(rng), uy(rng), uz(rng));  // a point ahead of the robot (m)
    const auto pc = cata.camera.project(inCamera(cata.rMc, rX));
    const auto pp = persp.camera.project(inCamera(persp.rMc, rX));
    if (!pc || !pp) continue;
    ++checked;
    const auto t = c2p.toTarget(*pc);
    ASSERT_TRUE(t);
    EXPECT_LT((*t - *pp).norm(), 1e-6);
    const auto s = c2p.toSource(*pp);
    ASSERT_TRUE(s);
    EXPECT_LT((*s - *pc).norm(), 1e-6);
    const auto back = p2c.toSource(*pc);  // the same map the other way
    ASSERT_TRUE(back);
    EXPECT_LT((*back - *pp).norm(), 1e-6);
  }
  EXPECT_GT(checked, 500);
}

TEST(VirtualView, OverlapAndScaleOfTheShippedCameras) {
  const CameraRig cata = loadCameraRig("catadioptric");
  const CameraRig persp = loadCameraRig("perspective");
  const VirtualView c2p = VirtualView::betweenRigs(cata, persp);
  const VirtualView p2c = VirtualView::betweenRigs(persp, cata);
  // The perspective view (+-29.6 deg of elevation) lies inside the mirror's
  // (-55 to +30 deg); a ~75 deg wide view is a small sector of the panorama.
  EXPECT_GT(c2p.overlap(), 0.97);
  EXPECT_GT(p2c.overlap(), 0.08);
  EXPECT_LT(p2c.overlap(), 0.3);
  // About 3 panorama px per degree against 7.4 perspective px per degree.
  EXPECT_LT(c2p.scale(), 0.6);
  EXPECT_GT(p2c.scale(), 1.7);
  // 0.1 m forward and 0.15 m lower: the offset the warp ignores is reported.
  EXPECT_NEAR(c2p.centreOffset(), std::hypot(0.10, 0.15), 1e-12);
  std::printf("catadioptric -> perspective: overlap %.3f, scale %.2f; perspective -> catadioptric: overlap %.3f, "
              "scale %.2f\n",
              c2p.overlap(), c2p.scale(), p2c.overlap(), p2c.scale());
}

TEST(VirtualView, PixelsOutsideTheOverlapHaveNoImage) {
  const CameraRig cata = loadCameraRig("catadioptric");
  const CameraRig persp = loadCameraRig("perspective");
  const VirtualView p2c = VirtualView::betweenRigs(persp, cata);
  // Straight behind the robot the perspective camera sees nothing.
  const auto behind = cata.camera.project(inCamera(cata.rMc, Eigen::Vector3d(-3.0, 0.0, 0.45)));
  ASSERT_TRUE(behind);
  EXPECT_FALSE(p2c.toSource(*behind));
  EXPECT_EQ(p2c.validMask().at<unsigned char>(static_cast<int>(std::lround(behind->y())),
                                               static_cast<int>(std::lround(behind->x()))),
            0);
  cv::Mat white(persp.camera.height(), persp.camera.width(), CV_8UC1, cv::Scalar(255));
  const cv::Mat out = p2c.warp(white);
  EXPECT_EQ(cv::countNonZero(out), cv::countNonZero(out & p2c.validMask()));
  EXPECT_GT(cv::countNonZero(out), 0);
}

TEST(VirtualView, BadInputsAreRefusedByName) {
  const CameraRig cata = loadCameraRig("catadioptric");
  const CameraRig persp = loadCameraRig("perspective");
  auto refused = [](auto&& f, const std::string& field) {
    try {
      f();
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([&] { VirtualView(CentralCamera(), persp.camera, Eigen::Matrix3d::Identity()); }, "source camera");
  refused([&] { VirtualView(cata.camera, CentralCamera(), Eigen::Matrix3d::Identity()); }, "target camera");
  refused([&] { VirtualView(cata.camera, persp.camera, 2.0 * Eigen::Matrix3d::Identity()); }, "tRs");
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 0) = NAN;
  refused([&] { VirtualView(cata.camera, persp.camera, nan); }, "tRs");
  const VirtualView view = VirtualView::betweenRigs(cata, persp);
  refused([&] { view.warp(cv::Mat(10, 10, CV_8UC1)); }, "image");
  refused([&] { view.warp(cv::Mat(640, 640, CV_32FC1)); }, "image");
  refused([&] { view.warp(cv::Mat()); }, "image");
}
