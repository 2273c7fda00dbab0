// The renderer's paths (docs/design.md §7.2): the default cube-map resampling
// gives the reference loop's pixels bit for bit, gray and colour, on poses of the
// default world, for both cameras; the opt-in nearest-level mip filter stays
// within a few gray levels of the default on average.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/renderer.h"

namespace vmnav {
namespace {

const World& defaultWorld() {
  static const World w = loadWorld("default");
  return w;
}

/// Camera poses every 1.5 m along the default path P0, and one in room B.
std::vector<vpHomogeneousMatrix> poses(const CameraRig& rig) {
  std::vector<vpHomogeneousMatrix> out;
  for (const auto& s : samplePath(loadPaths("default")[0], 1.5))
    out.push_back(toHomogeneous({s.p.x(), s.p.y(), s.heading}) * rig.rMc);
  out.push_back(toHomogeneous({6.0, 3.8, 0.3}) * rig.rMc);
  return out;
}

/// Number of pixels (over all channels) where `a` and `b` differ.
int differing(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::countNonZero(d.reshape(1));
}

void expectSamePixels(const char* camera) {
  const CameraRig rig = loadCameraRig(camera);
  RendererOptions ref_opt;
  ref_opt.reference_path = true;
  Renderer reference(defaultWorld(), rig.camera, ref_opt);
  Renderer current(defaultWorld(), rig.camera);
  const auto ps = poses(rig);
  ASSERT_GE(ps.size(), 5u);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const cv::Mat g0 = reference.renderGray(ps[i]), g1 = current.renderGray(ps[i]);
    ASSERT_EQ(g0.size(), g1.size());
    ASSERT_EQ(g0.type(), g1.type());
    EXPECT_EQ(differing(g0, g1), 0) << camera << " gray, pose " << i;
    const cv::Mat c0 = reference.renderBgr(ps[i]), c1 = current.renderBgr(ps[i]);
    ASSERT_EQ(c0.type(), c1.type());
    EXPECT_EQ(differing(c0, c1), 0) << camera << " colour, pose " << i;
    // Not a blank image: the comparison means something.
    cv::Scalar mean, sd;
    cv::meanStdDev(g1, mean, sd);
    EXPECT_GT(sd[0], 10.0) << camera << " pose " << i;
  }
}

TEST(RenderPaths, PerspectiveDefaultEqualsReferenceBitForBit) { expectSamePixels("perspective"); }

TEST(RenderPaths, CatadioptricDefaultEqualsReferenceBitForBit) { expectSamePixels("catadioptric"); }

/// The nearest-level mip filter against the default trilinear one: the mean
/// absolute difference over the valid pixels (gray levels) stays small; printed
/// with the maximum for the record (docs/design.md §7.2).
void nearestLevelDifference(const char* camera) {
  const CameraRig rig = loadCameraRig(camera);
  RendererOptions fast;
  fast.mip_filter = RendererOptions::MipFilter::nearest_level;
  Renderer trilinear(defaultWorld(), rig.camera);
  Renderer nearest(defaultWorld(), rig.camera, fast);
  const cv::Mat mask = rig.camera.fieldOfViewMask();
  double sum = 0, count = 0, max_all = 0;
  for (const auto& wMc : poses(rig)) {
    const cv::Mat a = trilinear.renderGray(wMc), b = nearest.renderGray(wMc);
    cv::Mat d;
    cv::absdiff(a, b, d);
    double mx = 0;
    cv::minMaxLoc(d, nullptr, &mx, nullptr, nullptr, mask.empty() ? cv::noArray() : mask);
    max_all = std::max(max_all, mx);
    sum += cv::sum(mask.empty() ? d : (d & mask))[0];
    count += mask.empty() ? d.total() : cv::countNonZero(mask);
  }
  const double mean = sum / count;
  std::printf("%s nearest_level vs trilinear: mean |diff| %.2f, max %.0f gray levels\n", camera, mean, max_all);
  EXPECT_LT(mean, 4.0) << camera;
}

TEST(RenderPaths, PerspectiveNearestLevelStaysClose) { nearestLevelDifference("perspective"); }

TEST(RenderPaths, CatadioptricNearestLevelStaysClose) { nearestLevelDifference("catadioptric"); }

TEST(RenderPaths, BadMipFilterIsAnInputError) {
  RendererOptions o;
  o.mip_filter = static_cast<RendererOptions::MipFilter>(7);
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace vmnav
