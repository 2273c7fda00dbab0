#pragma once
// Small synthetic memories for the memory tests and benchmarks: textured images
// (support/textured_image.h), ORB features, a small pinhole camera.

#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "support/textured_image.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/feature_detector.h"

namespace vmnav::test {

/// A small pinhole rig (w x h px, f px) with the default perspective hand-eye.
inline CameraRig smallPinholeRig(int w = 160, int h = 120, double f = 110.0) {
  CameraRig rig;
  rig.name = "test_pinhole";
  rig.camera = CentralCamera::pinhole(w, h, f);
  rig.rMc = defaultHandEye(false);
  return rig;
}

/// A key image of `rig`'s size with ORB features and varied odometry / dk.
inline KeyImage texturedKey(unsigned seed, const CameraRig& rig) {
  KeyImage k;
  k.image = texturedImage(seed, rig.camera.width(), rig.camera.height());
  FeatureDetectorOptions o = FeatureDetectorOptions::memoryDefaults();
  o.max_features = 200;
  o.edge_threshold = 8;
  o.patch_size = 15;
  k.features = detectFeatures(k.image, cv::Mat(), o);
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
