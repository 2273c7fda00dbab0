#pragma once
// Small synthetic memories for the memory tests and benchmarks: textured images,
// ORB features, a small pinhole camera.

#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/orb_features.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav::test {

/// A small pinhole rig (w x h px, f px) with the default perspective hand-eye.
inline CameraRig smallPinholeRig(int w = 160, int h = 120, double f = 110.0) {
  CameraRig rig;
  rig.name = "test_pinhole";
  rig.camera = CentralCamera::pinhole(w, h, f);
  rig.rMc = defaultHandEye(false);
  return rig;
}

/// A random textured 8-bit image (blobs, lines and noise): plenty of corners.
inline cv::Mat texturedImage(unsigned seed, int w, int h) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> gray(0, 255), xs(0, w - 1), ys(0, h - 1), rad(2, std::max(3, w / 12));
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(gray(rng)));
  for (int i = 0; i < 60; ++i)
    cv::circle(img, {xs(rng), ys(rng)}, rad(rng), cv::Scalar(gray(rng)), cv::FILLED, cv::LINE_AA);
  for (int i = 0; i < 30; ++i)
    cv::rectangle(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), cv::FILLED);
  for (int i = 0; i < 25; ++i)
    cv::line(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), 1 + static_cast<int>(rng() % 3));
  cv::Mat noise(h, w, CV_8UC1);
  cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, 0, 12);  // seeded: the same seed gives the same image
  img += noise;
  return img;
}

/// A key image of `rig`'s size with ORB features and varied odometry / dk.
inline KeyImage texturedKey(unsigned seed, const CameraRig& rig) {
  KeyImage k;
  k.image = texturedImage(seed, rig.camera.width(), rig.camera.height());
  OrbOptions o;
  o.max_features = 200;
  o.edge_threshold = 8;
  o.patch_size = 15;
  k.features = detectOrbFeatures(k.image, cv::Mat(), o);
  std::mt19937 rng(seed * 7 + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  k.odo_from_previous = Eigen::Vector3d(0.3 + 0.2 * u(rng), 0.05 * u(rng), 0.1 * u(rng));
  k.dk = 1.0 + 0.5 * (u(rng) + 1.0);
  k.dk_estimated = (seed % 2) == 0;
  if (k.dk_estimated) k.nk = Eigen::Vector3d(0.3 * u(rng), 0.1 * u(rng), 1.0).normalized();
  return k;
}

/// A memory of `path_lengths.size()` paths of textured key images, with a
/// junction from each path's end to the next path's start (and back to the first).
inline VisualMemory texturedMemory(const CameraRig& rig, const std::vector<int>& path_lengths, unsigned seed = 1) {
  VisualMemory m(rig);
  unsigned s = seed * 1000;
  for (std::size_t p = 0; p < path_lengths.size(); ++p) {
    std::vector<KeyImage> keys;
    for (int i = 0; i < path_lengths[p]; ++i) keys.push_back(texturedKey(++s, rig));
    m.addPath("path " + std::to_string(p), std::move(keys));
  }
  for (std::size_t p = 0; p < m.paths().size(); ++p) {
    Junction j;
    j.from = m.paths()[p].key_ids.back();
    j.to = m.paths()[(p + 1) % m.paths().size()].key_ids.front();
    j.automatic = p % 2 == 0;
    j.matches = 40 + static_cast<int>(p);
    j.inliers = 30 + static_cast<int>(p);
    if (j.automatic) {
      j.s = -0.4 - 0.1 * p;
      j.y = 0.05;
      j.theta = 0.2;
    }
    if (j.from != j.to) m.addJunction(j);
  }
  return m;
}

}  // namespace vmnav::test
