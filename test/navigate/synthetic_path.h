#pragma once
// The synthetic world of the navigator's tests without the simulator: a memory
// of one straight visual path (key images `spacing` apart along x, heading 0),
// a scene of wall points at x = 6 m and floor points, and a correspondence
// source that projects that scene from the true key and robot poses, so that
// the navigator's estimates are exact up to its own algebra. Used by
// navigator_state_test and navigation_session_test.

#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/feature_detector.h"

namespace vmnav::test {

/// The homogeneous transform of a planar pose (robot frame in the world, z up).
inline vpHomogeneousMatrix poseOf(const PlanarPose& p) {
  vpHomogeneousMatrix M;
  M.buildFrom(vpTranslationVector(p.x, p.y, 0.0), vpRotationMatrix(vpRxyzVector(0.0, 0.0, p.yaw)));
  return M;
}

/// `M * X` for a 3-D point.
inline Eigen::Vector3d transform(const vpHomogeneousMatrix& M, const Eigen::Vector3d& X) {
  const vpColVector p = M * vpColVector(std::vector<double>{X.x(), X.y(), X.z(), 1.0});
  return {p[0], p[1], p[2]};
}

/// The world: a wall of points at x = 6 m, floor points, and the key poses by id.
struct Scene {
  std::vector<Eigen::Vector3d> points;  ///< (m, world frame)
  std::map<int, PlanarPose> key_pose;   ///< true pose of each key image, by key id
  Scene() {
    for (double y = -3.0; y <= 3.0; y += 0.2)
      for (double z = 0.05; z <= 2.0; z += 0.15) points.emplace_back(6.0, y, z);
    for (double x = 0.0; x <= 6.0; x += 0.25)
      for (double y = -1.5; y <= 1.5; y += 0.25) points.emplace_back(x, y, 0.0);
  }
};

/// What goes wrong in the source, set by a test while the navigator runs.
struct SourceFaults {
  bool fail = false;   ///< update() throws (a tracker's failure)
  bool blind = false;  ///< the source sees nothing
  std::function<bool(const PlanarPose&)> blind_at;  ///< it sees nothing from these robot poses
  /// From these robot poses each frame is seen from the robot moved by a random
  /// offset of up to `scatter` m in x and y (seeded): every frame's pairs are
  /// consistent, the estimates scatter from frame to frame.
  std::function<bool(const PlanarPose&)> scatter_at;
  double scatter = 0.05;  ///< (m)
};

/// Pairs between the target key image and the robot's true view (lost under 8).
class SyntheticSource : public CorrespondenceSource {
 public:
  /// Every argument is referenced and must outlive the source.
  SyntheticSource(const Scene& scene, const CameraRig& rig, const PlanarPose& robot, const SourceFaults& faults)
      : scene_(scene), rig_(rig), robot_(robot), faults_(faults) {}
  void setTarget(const TrackingTarget& target) override { key_ = target.key_id; }
  CorrespondenceResult update(const cv::Mat&) override {
    if (faults_.fail) throw std::runtime_error("tracker failure");
    CorrespondenceResult r;
    if (faults_.blind || (faults_.blind_at && faults_.blind_at(robot_))) {
      r.lost = true;
      return r;
    }
    const vpHomogeneousMatrix kMw = (poseOf(scene_.key_pose.at(key_)) * rig_.rMc).inverse();
    PlanarPose seen_from = robot_;
    if (faults_.scatter_at && faults_.scatter_at(robot_)) {
      std::uniform_real_distribution<double> offset(-faults_.scatter, faults_.scatter);
      seen_from.x += offset(rng_);
      seen_from.y += offset(rng_);
    }
    const vpHomogeneousMatrix cMw = (poseOf(seen_from) * rig_.rMc).inverse();
    for (const Eigen::Vector3d& X : scene_.points) {
      const Eigen::Vector3d Xk = transform(kMw, X), Xc = transform(cMw, X);
      const auto pk = rig_.camera.project(Xk), pc = rig_.camera.project(Xc);
      if (!pk || !pc) continue;
      r.pairs.key_px.emplace_back(static_cast<float>(pk->x()), static_cast<float>(pk->y()));
      r.pairs.cur_px.emplace_back(static_cast<float>(pc->x()), static_cast<float>(pc->y()));
      r.pairs.key_rays.push_back(Xk.normalized());
      r.pairs.cur_rays.push_back(Xc.normalized());
    }
    r.lost = r.pairs.size() < 8;
    return r;
  }

 private:
  const Scene& scene_;
  CameraRig rig_;
  const PlanarPose& robot_;
  const SourceFaults& faults_;
  int key_ = -1;
  std::mt19937 rng_{7};
};

/// Adds to `memory` (its rig set to `rig`) the path "P0" of `keys` key images
/// `spacing` metres apart along x, each a blurred random image (cv::RNG seeded
/// `image_seed + i`, so that every key image is distinct and textured), with the
/// wall's distance as dk and the taught odometry; records their true poses in
/// `scene` and their images in `images` (by key id).
inline void addStraightPath(const CameraRig& rig, int keys, double spacing, int image_seed, VisualMemory& memory,
                            Scene& scene, std::map<int, cv::Mat>& images) {
  std::vector<KeyImage> key_images(keys);
  for (int i = 0; i < keys; ++i) {
    cv::Mat img(rig.camera.height(), rig.camera.width(), CV_8UC1);
    cv::RNG rng(image_seed + i);
    rng.fill(img, cv::RNG::UNIFORM, 0, 255);
    cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
    key_images[i].image = img;
    key_images[i].features = detectFeatures(img, rig.camera.fieldOfViewMask());
    key_images[i].dk = 6.0 - (spacing * i + rig.rMc[0][3]);  // distance of the wall (m)
    key_images[i].dk_estimated = true;
    if (i > 0) key_images[i].odo_from_previous = {spacing, 0.0, 0.0};
  }
  memory.rig = rig;
  const int path = memory.addPath("P0", key_images);
  for (int i = 0; i < keys; ++i) {
    const int id = memory.path(path).key_ids[i];
    scene.key_pose[id] = {spacing * i, 0.0, 0.0};
    images[id] = memory.keyImage(id).image;
  }
}

}  // namespace vmnav::test
