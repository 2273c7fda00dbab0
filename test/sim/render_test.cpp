// Rendering agrees with the camera model: the corners of a checkerboard poster at
// known 3D positions appear where CentralCamera::project puts them. Also: the
// default world's views are richly textured, and the image effects work.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim_test_util.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

constexpr int kCells = 8;

/// The plain room with a black and white checkerboard poster (8 x 8 cells, 0.8 m)
/// on the east wall, centred at (9.945, 3, 0.6), facing -x.
World checkerWorld() {
  World w = test::plainRoom();
  TextureSpec t;
  t.name = "checker";
  t.generator = "checker";
  t.width = t.height = 512;
  t.cells = kCells;
  t.color_a = {{235, 235, 235}};
  t.color_b = {{20, 20, 20}};
  w.textures.push_back(t);
  Poster p;
  p.center = {9.945, 3.0, 0.6};
  p.facing = M_PI;
  p.width = p.height = 0.8;
  p.material.texture = "checker";
  w.posters.push_back(p);
  return w;
}

/// World positions of the 7 x 7 inner corners of the poster.
std::vector<Eigen::Vector3d> checkerCorners(const Poster& p) {
  const Eigen::Vector3d n(std::cos(p.facing), std::sin(p.facing), 0), z(0, 0, 1);
  const Eigen::Vector3d right = z.cross(n);
  std::vector<Eigen::Vector3d> out;
  for (int j = 1; j < kCells; ++j)
    for (int i = 1; i < kCells; ++i)
      out.push_back(p.center + right * (-p.width / 2 + p.width * i / kCells) + z * (p.height / 2 - p.height * j / kCells));
  return out;
}

struct CornerErrors {
  int count = 0;
  double max = 0, mean = 0;
};

/// Refines each predicted corner from a start offset by more than a pixel and
/// measures the distance to the prediction.
CornerErrors measureCorners(const cv::Mat& gray, const CentralCamera& cam, const vpHomogeneousMatrix& wMc,
                            const std::vector<Eigen::Vector3d>& corners) {
  const vpHomogeneousMatrix cMw = wMc.inverse();
  std::vector<cv::Point2f> start, predicted;
  for (const auto& P : corners) {
    const vpColVector wP({P.x(), P.y(), P.z(), 1.0});
    const vpColVector cP = cMw * wP;
    const auto px = cam.project(Eigen::Vector3d(cP[0], cP[1], cP[2]));
    if (!px) continue;
    predicted.emplace_back(static_cast<float>(px->x()), static_cast<float>(px->y()));
    start.emplace_back(static_cast<float>(px->x() + 1.3), static_cast<float>(px->y() - 1.1));
  }
  CornerErrors e;
  if (start.empty()) return e;
  cv::cornerSubPix(gray, start, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  for (std::size_t i = 0; i < start.size(); ++i) {
    const double d = std::hypot(start[i].x - predicted[i].x, start[i].y - predicted[i].y);
    e.max = std::max(e.max, d);
    e.mean += d;
  }
  e.count = static_cast<int>(start.size());
  e.mean /= e.count;
  return e;
}

TEST(Render, PerspectiveCornersWithinHalfAPixelOfTheModel) {
  const World w = checkerWorld();
  const auto corners = checkerCorners(w.posters[0]);
  CameraRig rig = loadCameraRig("perspective");
  // The preset, and an off-centre principal point with unequal focals.
  CentralCameraParameters q = rig.camera.parameters();
  q.gx = 450;
  q.gy = 430;
  q.u0 = 301.3;
  q.v0 = 251.8;
  for (const CentralCamera& cam : {rig.camera, CentralCamera(q)}) {
    for (const Pose2D& pose : {Pose2D{8.4, 2.9, 8 * M_PI / 180}, Pose2D{8.0, 3.3, -12 * M_PI / 180}}) {
      const vpHomogeneousMatrix wMc = toHomogeneous(pose) * rig.rMc;
      const cv::Mat gray = renderView(w, cam, wMc);
      ASSERT_EQ(gray.type(), CV_8UC1);
      ASSERT_EQ(gray.cols, cam.width());
      const CornerErrors e = measureCorners(gray, cam, wMc, corners);
      std::printf("perspective u0 %.1f: max %.3f px, mean %.3f px\n", cam.parameters().u0, e.max, e.mean);
      EXPECT_EQ(e.count, 49);
      EXPECT_LE(e.max, 0.5) << "u0 " << cam.parameters().u0;
      EXPECT_LE(e.mean, 0.2);
    }
  }
}

TEST(Render, CatadioptricCornersWithinOnePixelOfTheModel) {
  const World w = checkerWorld();
  const auto corners = checkerCorners(w.posters[0]);
  const CameraRig rig = loadCameraRig("catadioptric");
  ASSERT_FALSE(rig.camera.isPerspective());
  for (const Pose2D& pose : {Pose2D{9.0, 3.0, 0.0}, Pose2D{8.9, 2.8, 35 * M_PI / 180}}) {
    const vpHomogeneousMatrix wMc = toHomogeneous(pose) * rig.rMc;
    const cv::Mat gray = renderView(w, rig, wMc);
    ASSERT_EQ(gray.cols, rig.camera.width());
    const CornerErrors e = measureCorners(gray, rig.camera, wMc, corners);
    std::printf("catadioptric: max %.3f px, mean %.3f px\n", e.max, e.mean);
    EXPECT_EQ(e.count, 49);
    EXPECT_LE(e.max, 1.0);
    EXPECT_LE(e.mean, 0.4);
  }
}

TEST(Render, CatadioptricMaskIsDarkOutsideTheFieldOfView) {
  const World w = test::plainRoom();
  const CameraRig rig = loadCameraRig("catadioptric");
  const cv::Mat gray = renderView(w, rig, toHomogeneous(w.spawn) * rig.rMc);
  const cv::Mat mask = rig.camera.fieldOfViewMask();
  double outside_max = 0;
  cv::minMaxLoc(gray, nullptr, &outside_max, nullptr, nullptr, mask == 0);
  EXPECT_EQ(outside_max, 0.0);  // corners and the dark centre
  EXPECT_EQ(gray.at<std::uint8_t>(gray.rows / 2, gray.cols / 2), 0);
  EXPECT_GT(cv::mean(gray, mask)[0], 50.0);  // the scene inside
}

TEST(Render, DefaultWorldViewsAreRichlyTextured) {
  const World w = loadWorld("default");
  const auto paths = loadPaths("default");
  auto orb = cv::ORB::create(1000);
  for (const char* name : {"perspective", "catadioptric"}) {
    const CameraRig rig = loadCameraRig(name);
    for (const auto& path : paths) {
      const auto ref = samplePath(path, 0.1);
      for (double frac : {0.1, 0.5, 0.9}) {
        const PathSample& s = ref[static_cast<std::size_t>(frac * (ref.size() - 1))];
        const cv::Mat gray = renderView(w, rig, toHomogeneous({s.p.x(), s.p.y(), s.heading}) * rig.rMc);
        std::vector<cv::KeyPoint> kp;
        orb->detect(gray, kp, rig.camera.isPerspective() ? cv::noArray() : cv::InputArray(rig.camera.fieldOfViewMask()));
        EXPECT_GE(kp.size(), 400u) << name << " " << path.name << " at " << frac;
        cv::Scalar mean, stddev;
        cv::meanStdDev(gray, mean, stddev);
        EXPECT_GT(stddev[0], 25.0) << name << " " << path.name;
      }
    }
  }
}

TEST(Render, RenderViewCachesItsRenderer) {
  const World w = test::plainRoom();
  const CameraRig rig = loadCameraRig("perspective");
  const vpHomogeneousMatrix wMc = toHomogeneous(w.spawn) * rig.rMc;
  const cv::Mat a = renderView(w, rig, wMc);
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat b = renderView(w, rig, wMc);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_LT(ms, 500.0);  // no new OSMesa context (creation takes far longer than a frame)
  // The cache keys on the whole world: a changed field gets its own renderer.
  World darker = w;
  darker.ambient = 0.25;
  const cv::Mat c = renderView(darker, rig, wMc);
  EXPECT_LT(cv::mean(c)[0], cv::mean(a)[0] - 5.0);
  EXPECT_EQ(cv::norm(renderView(w, rig, wMc), a, cv::NORM_INF), 0.0);
}

TEST(Effects, OccluderEntersAndLeavesTheView) {
  const World w = test::plainRoom();
  const CameraRig rig = loadCameraRig("perspective");
  Simulator::Options o;
  Occluder occ;
  occ.t_start = 0.5;
  occ.t_end = 2.0;
  occ.slide_time = 0.3;
  occ.gray = 30;
  o.effects.occluders = {occ};
  Simulator sim(w, rig, o);
  Simulator plain(w, rig);
  auto at = [&](double t) {
    sim.advance(t - sim.time());
    plain.advance(t - plain.time());
    return std::make_pair(sim.renderGray(), plain.renderGray());
  };
  auto [before, before_plain] = at(0.2);
  EXPECT_EQ(cv::norm(before, before_plain, cv::NORM_INF), 0.0);
  auto [during, during_plain] = at(1.2);
  cv::Mat diff;
  cv::absdiff(during, during_plain, diff);
  EXPECT_GT(cv::countNonZero(diff > 20), during.total() / 10);  // a big dark box in view
  auto [after, after_plain] = at(2.5);
  EXPECT_EQ(cv::norm(after, after_plain, cv::NORM_INF), 0.0);
}

TEST(Effects, GainNoiseBlurAndDrops) {
  const World w = checkerWorld();
  const CameraRig rig = loadCameraRig("perspective");
  const Pose2D pose{8.4, 3.0, 0.0};
  Simulator ref_sim(w, rig);
  ref_sim.reset(pose);
  const cv::Mat ref = ref_sim.renderGray();

  Simulator::Options o;
  o.effects.gain = 0.5;
  Simulator dark(w, rig, o);
  dark.reset(pose);
  EXPECT_NEAR(cv::mean(dark.renderGray())[0], 0.5 * cv::mean(ref)[0], 1.0);

  o = Simulator::Options();
  o.effects.noise_sigma = 4.0;
  Simulator noisy(w, rig, o);
  noisy.reset(pose);
  cv::Mat d;
  cv::Mat n = noisy.renderGray();
  n.convertTo(n, CV_32F);
  cv::Mat r32;
  ref.convertTo(r32, CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(n - r32, mean, sd);
  EXPECT_NEAR(sd[0], 4.0, 0.5);
  EXPECT_NEAR(mean[0], 0.0, 0.3);

  // Motion blur while turning: fewer sharp edges.
  o = Simulator::Options();
  o.effects.exposure_time = 0.06;
  o.effects.blur_samples = 6;
  Simulator blurred(w, rig, o);
  Simulator sharp(w, rig);
  for (Simulator* s : {&blurred, &sharp}) {
    s->reset(pose);
    s->setCommand({0.0, 1.0});
    s->advance(0.5);
  }
  auto sharpness = [](const cv::Mat& g) {
    cv::Mat lap;
    cv::Laplacian(g, lap, CV_32F);
    cv::Scalar m, s;
    cv::meanStdDev(lap, m, s);
    return s[0];
  };
  EXPECT_LT(sharpness(blurred.renderGray()), 0.7 * sharpness(sharp.renderGray()));

  o = Simulator::Options();
  o.effects.drop_probability = 0.3;
  Simulator dropper(w, rig, o);
  int dropped = 0;
  for (int i = 0; i < 200; ++i) dropped += dropper.renderGray().empty();
  EXPECT_GT(dropped, 35);
  EXPECT_LT(dropped, 85);
}

}  // namespace
}  // namespace vmnav
