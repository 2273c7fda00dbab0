// The cube-map lookup table of the renderer, without GL: every tap of every
// pixel samples the face and texel that a direct projection of the pixel's ray
// (computed here, independently of the table) gives, and resampling a cube buffer
// painted with a function of the direction gives that function of each pixel's
// ray. Masked pixels have no tap and come out black.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "sim/cube_map_internal.h"
#include "vmnav/camera/central_camera.h"

namespace vmnav {
namespace {

using sim_internal::CubeMapTable;
using Vec3 = Eigen::Vector3d;

/// A face of the cube as the renderer's documentation defines it: the axis it
/// looks along, and the directions of its image's right and down.
struct FaceAxes {
  Vec3 axis, right, down;
};

/// +X, -X, +Y, -Y, +Z, -Z, written out here rather than taken from the table.
const std::array<FaceAxes, 6> kFaces = {{
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
    {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
}};

/// The face a ray crosses: its largest component (ties towards x, then y).
int directFace(const Vec3& r) {
  const Vec3 a = r.cwiseAbs();
  if (a.x() >= a.y() && a.x() >= a.z()) return r.x() >= 0 ? 0 : 1;
  if (a.y() >= a.z()) return r.y() >= 0 ? 2 : 3;
  return r.z() >= 0 ? 4 : 5;
}

/// Where ray `r` meets face `i` (px, face coordinates, clamped like the table).
Eigen::Vector2d directTexel(const CubeMapTable& t, int i, const Vec3& r) {
  const FaceAxes& f = kFaces[i];
  const double n = t.faceSize(i), focal = (n - 2) / 2.0, c = (n - 1) / 2.0;
  const double x = focal * r.dot(f.right) / r.dot(f.axis) + c, y = focal * r.dot(f.down) / r.dot(f.axis) + c;
  return {std::clamp(x, 0.0, n - 1.001), std::clamp(y, 0.0, n - 1.001)};
}

/// The camera's catadioptric preset at a quarter of its resolution.
CentralCamera catadioptric() {
  CentralCameraParameters p;
  p.width = p.height = 160;
  p.xi = 1.0;
  p.gx = p.gy = 173.2 / 4;
  p.u0 = p.v0 = 79.5;
  p.has_elevation_limits = true;
  p.min_elevation = -55.0 * M_PI / 180;
  p.max_elevation = 30.0 * M_PI / 180;
  return CentralCamera(p);
}

/// A pinhole (about 67 x 53 deg) with barrel distortion.
CentralCamera distortedPinhole() {
  CentralCameraParameters p;
  p.width = 200;
  p.height = 150;
  p.gx = p.gy = 150;
  p.u0 = 99.5;
  p.v0 = 74.5;
  p.distortion = Distortion{-0.05, 0.01, 0.001, -0.001};
  return CentralCamera(p);
}

/// A fisheye-like unified camera (xi = 0.9) seeing more than a hemisphere.
CentralCamera wideUnified() {
  CentralCameraParameters p;
  p.width = p.height = 180;
  p.xi = 0.9;
  p.gx = p.gy = 45;
  p.u0 = p.v0 = 89.5;
  return CentralCamera(p);
}

/// The rays the taps of pixel (u, v) sample: the centre's for one tap, the n x n
/// sub-pixel ones for n^2 taps.
std::vector<Vec3> sampledRays(const CentralCamera& cam, int u, int v, std::size_t taps) {
  std::vector<Vec3> rays;
  if (taps == 1) {
    rays.push_back(cam.lift(Eigen::Vector2d(u, v))->normalized());
    return rays;
  }
  const int n = taps == 4 ? 2 : 3;
  EXPECT_EQ(static_cast<std::size_t>(n * n), taps) << "pixel " << u << ", " << v;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto r = cam.lift(Eigen::Vector2d(u + (i + 0.5) / n - 0.5, v + (j + 0.5) / n - 0.5));
      rays.push_back(r ? r->normalized() : Vec3::Zero());
    }
  return rays;
}

/// Checks every tap of every pixel against the direct projection of its ray.
void expectTapsMatchDirectProjection(const CentralCamera& cam) {
  const CubeMapTable t(cam, 0, 0.75);
  int checked = 0;
  for (int v = 0; v < cam.height(); ++v)
    for (int u = 0; u < cam.width(); ++u) {
      const auto [first, last] = t.taps(u, v);
      const std::size_t n = static_cast<std::size_t>(last - first);
      const bool seen = cam.isVisible(Eigen::Vector2d(u, v)) && cam.lift(Eigen::Vector2d(u, v));
      ASSERT_EQ(n > 0, seen) << "pixel " << u << ", " << v;
      if (!seen) continue;
      const std::vector<Vec3> rays = sampledRays(cam, u, v, n);
      for (std::size_t k = 0; k < n; ++k) {
        const CubeMapTable::Tap& tap = first[k];
        const int face = directFace(rays[k]);
        ASSERT_TRUE(t.faceUsed(face)) << "pixel " << u << ", " << v;
        const int row = tap.offset / t.bufferWidth(), x0 = tap.offset % t.bufferWidth();
        const int y0 = row - t.faceOffset(face);
        ASSERT_GE(y0, 0);
        ASSERT_LT(y0, t.faceSize(face)) << "tap on another face than face " << face;
        const Eigen::Vector2d want = directTexel(t, face, rays[k]);
        const Eigen::Vector2d got(x0 + tap.fx / 256.0, y0 + tap.fy / 256.0);
        EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 0.5 / 256 + 1e-9)
            << "pixel " << u << ", " << v << " face " << face << ": " << got.transpose() << " vs "
            << want.transpose();
        EXPECT_TRUE(t.faceRect(face).contains(cv::Point(x0, y0)) &&
                    t.faceRect(face).contains(cv::Point(x0 + 1, y0 + 1)));
        ++checked;
      }
    }
  EXPECT_GT(checked, cam.width() * cam.height() / 3);
}

TEST(CubeMapTable, TapsSampleTheDirectProjectionOfEachPixelsRay) {
  for (const CentralCamera& cam : {catadioptric(), distortedPinhole(), wideUnified()}) {
    SCOPED_TRACE(cam.xi());
    expectTapsMatchDirectProjection(cam);
  }
}

TEST(CubeMapTable, FacesAreStackedInOneBuffer) {
  for (const CentralCamera& cam : {catadioptric(), distortedPinhole(), wideUnified()}) {
    const CubeMapTable t(cam, 0, 0.75);
    int rows = 0, widest = 0;
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(t.faceOffset(i), rows) << "face " << i;
      rows += t.faceSize(i);
      widest = std::max(widest, t.faceSize(i));
      EXPECT_TRUE(t.faceRotation(i).isApprox(sim_internal::cubeFaceRotation(i)));
      EXPECT_TRUE(t.faceRotation(i).col(2).isApprox(kFaces[i].axis)) << "face " << i;
      if (t.faceSize(i) > 0) {
        EXPECT_EQ(t.faceSize(i) % 4, 0);
      }
    }
    EXPECT_EQ(t.bufferRows(), rows);
    EXPECT_EQ(t.bufferWidth(), widest);
    EXPECT_EQ(t.largestFace(), widest);
  }
  // A distorted pinhole sees only the +Z face; the catadioptric camera, looking
  // down at the floor, never the -Z one (behind its axis).
  EXPECT_EQ(CubeMapTable(distortedPinhole(), 0, 0.75).facesUsed(), 1);
  EXPECT_TRUE(CubeMapTable(distortedPinhole(), 0, 0.75).faceUsed(4));
  EXPECT_FALSE(CubeMapTable(catadioptric(), 0, 0.75).faceUsed(5));
  // A fixed face size is used as given.
  const CubeMapTable fixed(catadioptric(), 64, 0.75);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(fixed.faceSize(i), fixed.faceUsed(i) ? 64 : 0);
}

/// A colour (0-255 per channel) that varies smoothly with the direction `d`.
Vec3 colourOf(const Vec3& d) { return Vec3::Constant(128.0) + 100.0 * d.normalized(); }

TEST(CubeMapTable, ResamplingReproducesAFunctionOfTheRay) {
  for (const CentralCamera& cam : {catadioptric(), distortedPinhole(), wideUnified()}) {
    SCOPED_TRACE(cam.xi());
    CubeMapTable t(cam, 0, 0.75);
    // Paint every face pixel (BGRA) with the colour of the direction it looks along.
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(t.bufferWidth()) * t.bufferRows() * 4, 0);
    for (int i = 0; i < 6; ++i) {
      const double n = t.faceSize(i), f = (n - 2) / 2.0, c = (n - 1) / 2.0;
      for (int y = 0; y < t.faceSize(i); ++y)
        for (int x = 0; x < t.faceSize(i); ++x) {
          const FaceAxes& a = kFaces[i];
          const Vec3 col = colourOf(a.axis + a.right * ((x - c) / f) + a.down * ((y - c) / f));
          std::uint8_t* p = &buffer[(static_cast<std::size_t>(t.faceOffset(i) + y) * t.bufferWidth() + x) * 4];
          for (int ch = 0; ch < 3; ++ch) p[ch] = static_cast<std::uint8_t>(std::lround(col[ch]));
          p[3] = 255;
        }
    }
    const cv::Mat bgr = t.resample(buffer.data(), false);
    const cv::Mat gray = t.resample(buffer.data(), true);
    ASSERT_EQ(bgr.type(), CV_8UC3);
    ASSERT_EQ(gray.type(), CV_8UC1);
    double worst = 0, worst_gray = 0;
    for (int v = 0; v < cam.height(); ++v)
      for (int u = 0; u < cam.width(); ++u) {
        const auto [first, last] = t.taps(u, v);
        const cv::Vec3b got = bgr.at<cv::Vec3b>(v, u);
        if (first == last) {
          EXPECT_EQ(got, cv::Vec3b(0, 0, 0));
          EXPECT_EQ(gray.at<std::uint8_t>(v, u), 0);
          continue;
        }
        const Vec3 want = colourOf(*cam.lift(Eigen::Vector2d(u, v)));
        for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(got[ch] - want[ch]));
        const double want_gray = 0.114 * want[0] + 0.587 * want[1] + 0.299 * want[2];
        worst_gray = std::max(worst_gray, std::abs(gray.at<std::uint8_t>(v, u) - want_gray));
      }
    // Bilinear interpolation of a smooth function, 8-bit rounding and the
    // anti-aliasing taps spread over one pixel.
    EXPECT_LE(worst, 2.5);
    EXPECT_LE(worst_gray, 2.5);
  }
}

TEST(CubeMapTable, FaceOfRaysAndFaceRotations) {
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix3d R = sim_internal::cubeFaceRotation(i);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12) << "face " << i;
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
    EXPECT_TRUE(R.col(0).isApprox(kFaces[i].right) && R.col(1).isApprox(kFaces[i].down)) << "face " << i;
    EXPECT_EQ(sim_internal::cubeFaceOf(kFaces[i].axis + 0.3 * kFaces[i].right - 0.2 * kFaces[i].down), i);
  }
}

}  // namespace
}  // namespace vmnav
