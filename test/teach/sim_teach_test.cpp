// Key image selection on drives rendered by the simulator (default world: room
// A, corridor, room B, after the paper's Fig. 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#include "vmnav/teach/key_image_selector.h"
#include "vmnav/tracking/feature_correspondence_source.h"

namespace vmnav {
namespace {

int verifiedBetween(const CentralCamera& cam, const KeyFeatures& a, const KeyFeatures& b) {
  const auto m = matchFeatures(a, b);
  std::vector<Eigen::Vector3d> ra, rb;
  for (const auto& d : m) {
    ra.push_back(*cam.lift(Eigen::Vector2d(a.keypoints[d.queryIdx].pt.x, a.keypoints[d.queryIdx].pt.y)));
    rb.push_back(*cam.lift(Eigen::Vector2d(b.keypoints[d.trainIdx].pt.x, b.keypoints[d.trainIdx].pt.y)));
  }
  if (ra.size() < 4) return 0;
  const auto h = estimateRayHomography(rb, ra);
  return h.ok ? h.num_inliers : 0;
}

// Straight 10 m drive from (x0, y) along +x, 4 cm per frame (0.2 m/s at 5
// frames/s), rendered by the simulator.
std::vector<KeyImageDecision> straightDrive(const std::string& world_name, const std::string& camera,
                                            double x0, double y, const KeyImageSelectorOptions& o) {
  const World world = loadWorld(world_name);
  const CameraRig rig = loadCameraRig(camera);
  Renderer renderer(world, rig.camera);
  FeatureCorrespondenceSource src(rig.camera);
  KeyImageSelector sel(rig.camera, src, o);
  std::vector<KeyImageDecision> keys;
  for (int k = 0; k <= 250; ++k) {
    const vpHomogeneousMatrix wMr(x0 + 0.04 * k, y, 0.0, 0.0, 0.0, 0.0);
    Frame f{k, 0.2 * k, renderer.renderGray(wMr * rig.rMc)};
    KeyImageDecision d = sel.process(f);
    if (d.store) keys.push_back(d);
  }
  for (auto& d : sel.finish()) keys.push_back(d);
  return keys;
}

void checkDrive(const std::string& what, const std::vector<KeyImageDecision>& keys,
                const KeyImageSelectorOptions& o, const CentralCamera& cam) {
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys.front().frame_index, 0);
  EXPECT_EQ(keys.back().frame_index, 250);
  std::printf("simulated straight 10 m drive, %s: %zu key images at frames", what.c_str(),
              keys.size());
  for (const auto& k : keys) std::printf(" %d", k.frame_index);
  std::printf("\n  verified matches with the previous key image:");
  for (std::size_t i = 1; i < keys.size(); ++i) {
    EXPECT_GT(keys[i].frame_index, keys[i - 1].frame_index);
    EXPECT_TRUE(keys[i].hypothesis2) << "key image " << i;
    const int v = verifiedBetween(cam, keys[i - 1].features, keys[i].features);
    std::printf(" %d", v);
    EXPECT_GE(v, o.min_count) << "key images " << i - 1 << " and " << i;
  }
  std::printf("\n");
}

// The long corridor world (14 m × 2.2 m), along its middle line.
TEST(SimTeach, StraightCorridorPerspective) {
  KeyImageSelectorOptions o;
  const auto keys = straightDrive("long_corridor", "perspective", 1.5, 1.1, o);
  checkDrive("long corridor, perspective camera", keys, o, loadCameraRig("perspective").camera);
  // The paper stored 15 key images over about 10 m.
  EXPECT_GE(keys.size(), 5u);
  EXPECT_LE(keys.size(), 50u);
}

// The default world, from room A through the corridor into room B (y = 4 m).
TEST(SimTeach, StraightDriveThroughRoomsCatadioptric) {
  KeyImageSelectorOptions o;
  const auto keys = straightDrive("default", "catadioptric", 0.8, 4.0, o);
  checkDrive("rooms and corridor, catadioptric camera", keys, o, loadCameraRig("catadioptric").camera);
  EXPECT_GE(keys.size(), 2u);
  EXPECT_LE(keys.size(), 50u);
}

}  // namespace
}  // namespace vmnav
