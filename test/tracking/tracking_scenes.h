#pragma once
// Test scenes for the tracking module (ray-cast, exact ground truth): a poster
// wall for perspective views, a textured room for the catadioptric camera, a
// textured corridor for teach drives, and the robot poses that go with them.

#include <cmath>

#include "ray_cast_scene.h"
#include "vmnav/camera/camera_rig.h"

namespace vmnav::test {

/// World pose of the robot frame (x forward, z up) at (x, y, yaw) on the floor.
inline vpHomogeneousMatrix robotPose(double x, double y, double yaw) {
  return vpHomogeneousMatrix(x, y, 0.0, 0.0, 0.0, yaw);
}

/// A 3 m × 2 m poster (Solvay photograph) on the wall x = 2 m, centred 1 m high.
inline RayCastScene posterWall() {
  RayCastScene s;
  s.quads.emplace_back(Eigen::Vector3d(2, 1.5, 2.0), Eigen::Vector3d(0, -3.0, 0),
                       Eigen::Vector3d(0, 0, -2.0),
                       vispImage("Solvay/Solvay_conference_1927_Version2_2126x1463.png"));
  return s;
}

/// Tiles `img` n × m times into one texture (keeps a reasonable texel density
/// on large surfaces), mirroring every other tile so edges are continuous.
inline cv::Mat tiled(const cv::Mat& img, int n, int m) {
  cv::Mat row, out, fl;
  cv::flip(img, fl, 1);
  std::vector<cv::Mat> r;
  for (int i = 0; i < n; ++i) r.push_back(i % 2 ? fl : img);
  cv::hconcat(r, row);
  cv::Mat rowf;
  cv::flip(row, rowf, 0);
  std::vector<cv::Mat> c;
  for (int j = 0; j < m; ++j) c.push_back(j % 2 ? rowf : row);
  cv::vconcat(c, out);
  return out;
}

/// A 8 m × 8 m room centred on the origin, 2.5 m high: textured floor, walls
/// and ceiling.
inline RayCastScene texturedRoom() {
  RayCastScene s;
  const cv::Mat solvay = vispImage("Solvay/Solvay_conference_1927_Version2_1280x881.png");
  const cv::Mat klimt = vispImage("Klimt/Klimt.pgm");
  const cv::Mat cube = vispImage("cube/image.0000.pgm");
  s.quads.emplace_back(Eigen::Vector3d(-4, 4, 0), Eigen::Vector3d(8, 0, 0),
                       Eigen::Vector3d(0, -8, 0), tiled(solvay, 3, 4));  // floor
  s.quads.emplace_back(Eigen::Vector3d(4, 4, 2.5), Eigen::Vector3d(0, -8, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(klimt, 4, 1));   // front wall
  s.quads.emplace_back(Eigen::Vector3d(-4, -4, 2.5), Eigen::Vector3d(0, 8, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(cube, 5, 2));    // back wall
  s.quads.emplace_back(Eigen::Vector3d(-4, 4, 2.5), Eigen::Vector3d(8, 0, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(solvay, 3, 1));  // left wall
  s.quads.emplace_back(Eigen::Vector3d(4, -4, 2.5), Eigen::Vector3d(-8, 0, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(klimt, 4, 1));   // right wall
  s.quads.emplace_back(Eigen::Vector3d(-4, 4, 2.5), Eigen::Vector3d(8, 0, 0),
                       Eigen::Vector3d(0, -8, 0), tiled(cube, 4, 4));      // ceiling
  return s;
}

/// A straight corridor along +x from x = -1 to x = 14 m, 2 m wide, 2.5 m high,
/// textured walls, floor and ceiling; an end wall at x = 14 m.
inline RayCastScene texturedCorridor() {
  RayCastScene s;
  const cv::Mat solvay = vispImage("Solvay/Solvay_conference_1927_Version2_1280x881.png");
  const cv::Mat klimt = vispImage("Klimt/Klimt.pgm");
  const cv::Mat cube = vispImage("cube/image.0040.pgm");
  s.quads.emplace_back(Eigen::Vector3d(-1, 1, 2.5), Eigen::Vector3d(15, 0, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(solvay, 6, 1));  // left wall
  s.quads.emplace_back(Eigen::Vector3d(-1, -1, 2.5), Eigen::Vector3d(15, 0, 0),
                       Eigen::Vector3d(0, 0, -2.5), tiled(klimt, 6, 1));   // right wall
  s.quads.emplace_back(Eigen::Vector3d(-1, 1, 0), Eigen::Vector3d(15, 0, 0),
                       Eigen::Vector3d(0, -2, 0), tiled(cube, 8, 1));      // floor
  s.quads.emplace_back(Eigen::Vector3d(-1, 1, 2.5), Eigen::Vector3d(15, 0, 0),
                       Eigen::Vector3d(0, -2, 0), tiled(klimt, 8, 1));     // ceiling
  s.quads.emplace_back(Eigen::Vector3d(14, 1, 2.5), Eigen::Vector3d(0, -2, 0),
                       Eigen::Vector3d(0, 0, -2.5), solvay);               // end wall
  return s;
}

// A poster on a wall 2 m in front of a perspective camera; the camera slides
// parallel to the wall, rolls and approaches: the pattern's image motion is a
// similarity, so the tracked centre has exact ground truth.
struct PosterSequence {
  CentralCamera cam = CentralCamera::pinhole(640, 480, 421.5);
  RayCastScene scene;
  std::vector<vpHomogeneousMatrix> poses;
  std::vector<cv::Mat> images;
  cv::Rect2f window{270.f, 190.f, 100.f, 100.f};

  PosterSequence() {
    cv::Mat tex = vispImage("Solvay/Solvay_conference_1927_Version2_1024x705.png");
    scene.quads.emplace_back(Eigen::Vector3d(2, 1.5, 2.0), Eigen::Vector3d(0, -3.0, 0),
                             Eigen::Vector3d(0, 0, -2.0), tex);
    RayCastRenderer r(cam, 1);
    for (int k = 0; k < 100; ++k) {
      const double t = k / 99.0;
      const Eigen::Vector3d pos(0.25 * t, 0.35 * std::sin(M_PI * t), 1.0 + 0.12 * t);
      vpHomogeneousMatrix M = lookAlong(pos, Eigen::Vector3d(1, 0, 0));
      vpHomogeneousMatrix roll(0, 0, 0, 0, 0, 0.12 * t);
      poses.push_back(M * roll);
      images.push_back(r.render(scene, poses.back()));
    }
  }
  // True image position of the key pattern centre in frame k.
  Eigen::Vector2d truth(int k, cv::Point2f key_px) const {
    auto p = transfer(scene, cam, poses[0], poses[static_cast<std::size_t>(k)],
                      Eigen::Vector2d(key_px.x, key_px.y));
    return p ? *p : Eigen::Vector2d(-1e6, -1e6);
  }
};

}  // namespace vmnav::test
