#pragma once
// Test helper: renders scenes of textured rectangles through any CentralCamera by
// casting each pixel's lifted ray, and gives the exact ground-truth transfer of a
// key-image pixel to another view. Independent of the simulator, so that the
// tracking tests have analytic ground truth for perspective and catadioptric
// cameras alike.

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/camera/central_camera.h"

namespace vmnav::test {

/// A textured rectangle: points origin + a * u + b * v, a, b in [0, 1] (world, m).
struct TexturedQuad {
  Eigen::Vector3d origin, u, v;
  std::vector<cv::Mat> mips;  ///< texture pyramid, level 0 = full resolution (8-bit)

  TexturedQuad(const Eigen::Vector3d& o, const Eigen::Vector3d& uu, const Eigen::Vector3d& vv,
               const cv::Mat& texture)
      : origin(o), u(uu), v(vv) {
    mips.push_back(texture);
    while (mips.back().cols > 8 && mips.back().rows > 8) {
      cv::Mat d;
      cv::pyrDown(mips.back(), d);
      mips.push_back(d);
    }
  }
  /// Ray-rectangle intersection: distance along the unit ray, or nullopt.
  std::optional<double> hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* a,
                            double* b) const {
    const Eigen::Vector3d n = u.cross(v);
    const double den = n.dot(d);
    if (std::abs(den) < 1e-12) return std::nullopt;
    const double t = n.dot(origin - o) / den;
    if (t <= 1e-6) return std::nullopt;
    const Eigen::Vector3d p = o + t * d - origin;
    *a = p.dot(u) / u.squaredNorm();
    *b = p.dot(v) / v.squaredNorm();
    if (*a < 0 || *a > 1 || *b < 0 || *b > 1) return std::nullopt;
    return t;
  }
  /// Texture at (a, b) with a footprint of `texels` level-0 texels per pixel.
  float sample(double a, double b, double texels) const {
    int level = 0;
    if (texels > 1.0) level = std::min(static_cast<int>(mips.size()) - 1,
                                       static_cast<int>(std::floor(std::log2(texels))));
    const cv::Mat& t = mips[static_cast<std::size_t>(level)];
    // pyrDown: level-L pixel i sits on level-0 pixel i * 2^L.
    const double f = std::ldexp(1.0, -level);
    const double x = a * (mips[0].cols - 1) * f, y = b * (mips[0].rows - 1) * f;
    const int x0 = std::clamp(static_cast<int>(x), 0, t.cols - 2);
    const int y0 = std::clamp(static_cast<int>(y), 0, t.rows - 2);
    const double ax = x - x0, ay = y - y0;
    const double v00 = t.at<uchar>(y0, x0), v01 = t.at<uchar>(y0, x0 + 1);
    const double v10 = t.at<uchar>(y0 + 1, x0), v11 = t.at<uchar>(y0 + 1, x0 + 1);
    return static_cast<float>((1 - ay) * ((1 - ax) * v00 + ax * v01) + ay * ((1 - ax) * v10 + ax * v11));
  }
  double texelSize() const { return u.norm() / mips[0].cols; }
};

/// A scene: textured rectangles and a background gray level.
struct RayCastScene {
  std::vector<TexturedQuad> quads;
  uchar background = 30;

  /// First hit of the world ray (o, d unit): world point and quad index.
  std::optional<Eigen::Vector3d> cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                      int* quad = nullptr, double* aa = nullptr,
                                      double* bb = nullptr) const {
    double best = 1e30, ba = 0, bb_ = 0;
    int bi = -1;
    for (std::size_t i = 0; i < quads.size(); ++i) {
      double a, b;
      if (auto t = quads[i].hit(o, d, &a, &b); t && *t < best) {
        best = *t;
        bi = static_cast<int>(i);
        ba = a;
        bb_ = b;
      }
    }
    if (bi < 0) return std::nullopt;
    if (quad) *quad = bi;
    if (aa) *aa = ba;
    if (bb) *bb = bb_;
    return o + best * d;
  }
};

inline Eigen::Matrix3d rotationOf(const vpHomogeneousMatrix& M) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = M[i][j];
  return R;
}
inline Eigen::Vector3d translationOf(const vpHomogeneousMatrix& M) {
  return Eigen::Vector3d(M[0][3], M[1][3], M[2][3]);
}

/// Renders scenes through one camera (rays cached per pixel).
class RayCastRenderer {
 public:
  RayCastRenderer(const CentralCamera& cam, int supersample = 2) : cam_(cam), ss_(supersample) {
    const int w = cam.width(), h = cam.height();
    rays_.resize(static_cast<std::size_t>(w * h * ss_ * ss_));
    valid_.assign(rays_.size(), 0);
    pix_angle_.assign(static_cast<std::size_t>(w * h), 0.f);
    mask_ = cam.fieldOfViewMask();
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        for (int sy = 0; sy < ss_; ++sy)
          for (int sx = 0; sx < ss_; ++sx) {
            const double u = x + (sx + 0.5) / ss_ - 0.5, v = y + (sy + 0.5) / ss_ - 0.5;
            auto r = cam.lift(Eigen::Vector2d(u, v));
            const std::size_t k = index(x, y, sx, sy);
            if (r) {
              rays_[k] = r->normalized();
              valid_[k] = 1;
            }
          }
        auto r0 = cam.lift(Eigen::Vector2d(x, y)), r1 = cam.lift(Eigen::Vector2d(x + 1, y));
        if (r0 && r1)
          pix_angle_[static_cast<std::size_t>(y * w + x)] =
              static_cast<float>(std::acos(std::clamp(r0->normalized().dot(r1->normalized()), -1.0, 1.0)));
      }
  }
  /// 8-bit image of `scene` seen from camera pose wMc; 0 outside the FOV mask.
  cv::Mat render(const RayCastScene& scene, const vpHomogeneousMatrix& wMc) const {
    const int w = cam_.width(), h = cam_.height();
    const Eigen::Matrix3d R = rotationOf(wMc);
    const Eigen::Vector3d o = translationOf(wMc);
    cv::Mat out(h, w, CV_8U, cv::Scalar(0));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!mask_.empty() && mask_.at<uchar>(y, x) == 0) continue;
        double acc = 0;
        int n = 0;
        for (int sy = 0; sy < ss_; ++sy)
          for (int sx = 0; sx < ss_; ++sx) {
            const std::size_t k = index(x, y, sx, sy);
            if (!valid_[k]) continue;
            const Eigen::Vector3d d = R * rays_[k];
            int qi;
            double a, b;
            auto p = scene.cast(o, d, &qi, &a, &b);
            ++n;
            if (!p) {
              acc += scene.background;
              continue;
            }
            const TexturedQuad& q = scene.quads[static_cast<std::size_t>(qi)];
            const double dist = (*p - o).norm();
            const double cosang = std::abs(q.u.cross(q.v).normalized().dot(d));
            const double foot = dist * pix_angle_[static_cast<std::size_t>(y * w + x)] /
                                std::max(0.2, cosang) / ss_;
            acc += q.sample(a, b, foot / q.texelSize());
          }
        if (n) out.at<uchar>(y, x) = cv::saturate_cast<uchar>(acc / n);
      }
    return out;
  }
  const CentralCamera& camera() const { return cam_; }

 private:
  std::size_t index(int x, int y, int sx, int sy) const {
    return ((static_cast<std::size_t>(y) * cam_.width() + x) * ss_ + sy) * ss_ + sx;
  }
  CentralCamera cam_;
  int ss_;
  std::vector<Eigen::Vector3d> rays_;
  std::vector<char> valid_;
  std::vector<float> pix_angle_;
  cv::Mat mask_;
};

/// Ground truth: where the scene point seen at key pixel `kp` (camera pose wMk)
/// appears in the view wMc; nullopt when it is not on a quad, is occluded in the
/// current view or falls outside the current image / FOV.
inline std::optional<Eigen::Vector2d> transfer(const RayCastScene& scene, const CentralCamera& cam,
                                               const vpHomogeneousMatrix& wMk,
                                               const vpHomogeneousMatrix& wMc,
                                               const Eigen::Vector2d& kp) {
  auto r = cam.lift(kp);
  if (!r) return std::nullopt;
  const Eigen::Vector3d ok = translationOf(wMk);
  auto P = scene.cast(ok, rotationOf(wMk) * r->normalized());
  if (!P) return std::nullopt;
  const Eigen::Vector3d oc = translationOf(wMc);
  const Eigen::Vector3d dc = (*P - oc);
  auto first = scene.cast(oc, dc.normalized());
  if (!first || (*first - *P).norm() > 1e-6 * std::max(1.0, dc.norm()) + 1e-6) return std::nullopt;
  const Eigen::Vector3d cX = rotationOf(wMc).transpose() * dc;
  return cam.project(cX);
}

/// Loads a gray texture shipped by visp-images-data ("" when missing).
inline cv::Mat vispImage(const std::string& rel) {
  return cv::imread("/usr/share/visp-images-data/ViSP-images/" + rel, cv::IMREAD_GRAYSCALE);
}

/// Camera pose looking along world direction `fwd` from `pos`, image y along
/// world `-up` (m, rad).
inline vpHomogeneousMatrix lookAlong(const Eigen::Vector3d& pos, const Eigen::Vector3d& fwd,
                                     const Eigen::Vector3d& up = Eigen::Vector3d(0, 0, 1)) {
  const Eigen::Vector3d z = fwd.normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();  // image x: right
  const Eigen::Vector3d y = z.cross(x);                // image y: down
  vpHomogeneousMatrix M;
  for (int i = 0; i < 3; ++i) {
    M[i][0] = x[i];
    M[i][1] = y[i];
    M[i][2] = z[i];
    M[i][3] = pos[i];
  }
  return M;
}

}  // namespace vmnav::test
