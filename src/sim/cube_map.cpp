#include "sim/cube_map_internal.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace vmnav {
namespace sim_internal {
namespace {
using Vec3 = Eigen::Vector3d;
}  // namespace

Eigen::Matrix3d cubeFaceRotation(int i) {
  Vec3 x, y, z;
  switch (i) {
    case 0: z = Vec3(1, 0, 0); x = Vec3(0, 0, -1); y = Vec3(0, 1, 0); break;
    case 1: z = Vec3(-1, 0, 0); x = Vec3(0, 0, 1); y = Vec3(0, 1, 0); break;
    case 2: z = Vec3(0, 1, 0); x = Vec3(1, 0, 0); y = Vec3(0, 0, -1); break;
    case 3: z = Vec3(0, -1, 0); x = Vec3(1, 0, 0); y = Vec3(0, 0, 1); break;
    case 4: z = Vec3(0, 0, 1); x = Vec3(1, 0, 0); y = Vec3(0, 1, 0); break;
    default: z = Vec3(0, 0, -1); x = Vec3(-1, 0, 0); y = Vec3(0, 1, 0); break;
  }
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

int cubeFaceOf(const Vec3& r) {
  const Vec3 a = r.cwiseAbs();
  if (a.x() >= a.y() && a.x() >= a.z()) return r.x() >= 0 ? 0 : 1;
  if (a.y() >= a.z()) return r.y() >= 0 ? 2 : 3;
  return r.z() >= 0 ? 4 : 5;
}

/// Normalized coordinates of a camera-frame ray on the plane of face i.
Eigen::Vector2d CubeMapTable::onFace(int i, const Vec3& r) const {
  const Vec3 rf = cRf_[i].transpose() * r;
  return {rf.x() / rf.z(), rf.y() / rf.z()};
}

CubeMapTable::CubeMapTable(const CentralCamera& camera, int face_size, double resolution_scale)
    : width_(camera.width()), height_(camera.height()) {
  const int W = width_, H = height_;
  for (int i = 0; i < 6; ++i) cRf_[i] = cubeFaceRotation(i);
  // Rays of the pixel centres.
  std::vector<Vec3> rays(static_cast<std::size_t>(W) * H, Vec3::Zero());
  std::vector<char> valid(rays.size(), 0);
  std::vector<signed char> fid(rays.size(), -1);
  std::vector<Eigen::Vector2d> m(rays.size(), Eigen::Vector2d::Zero());
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t k = static_cast<std::size_t>(v) * W + u;
      const Eigen::Vector2d px(u, v);
      if (!camera.isVisible(px)) continue;
      const auto r = camera.lift(px);
      if (!r) continue;
      rays[k] = r->normalized();
      valid[k] = 1;
      fid[k] = static_cast<signed char>(cubeFaceOf(rays[k]));
      m[k] = onFace(fid[k], rays[k]);
    }
  // Spacing of neighbouring pixels on their face's normalized plane.
  std::vector<double> spacing(rays.size(), 0.0);
  std::array<double, 6> spacing_min;
  spacing_min.fill(1e9);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t k = static_cast<std::size_t>(v) * W + u;
      if (!valid[k]) continue;
      double sp = 0.0;
      for (const std::size_t n : {k + 1, k + W}) {
        if ((n == k + 1 && u + 1 >= W) || (n == k + W && v + 1 >= H)) continue;
        if (!valid[n]) continue;
        const double d = fid[n] == fid[k] ? (m[n] - m[k]).norm()
                                          : std::acos(std::clamp(rays[k].dot(rays[n]), -1.0, 1.0));
        sp = std::max(sp, d);
        if (fid[n] == fid[k]) spacing_min[fid[k]] = std::min(spacing_min[fid[k]], d);
      }
      spacing[k] = sp;
    }
  sizeFaces(valid, fid, spacing_min, face_size, resolution_scale);
  // Taps: bilinear samples, several per pixel where a pixel covers many face
  // pixels (anti-aliasing).
  tap_start_.assign(rays.size() + 1, 0);
  taps_.reserve(rays.size() * 2);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t k = static_cast<std::size_t>(v) * W + u;
      tap_start_[k] = static_cast<std::int32_t>(taps_.size());
      if (!valid[k]) continue;
      const double foot = spacing[k] * faceFocal(fid[k]);  // face pixels per image pixel
      const int n = std::clamp(static_cast<int>(std::ceil(foot / 2.0)), 1, 3);
      if (n == 1) {
        addTap(rays[k]);
        continue;
      }
      bool ok = true;
      const std::size_t before = taps_.size();
      for (int j = 0; j < n && ok; ++j)
        for (int i = 0; i < n && ok; ++i) {
          const auto r = camera.lift(Eigen::Vector2d(u + (i + 0.5) / n - 0.5, v + (j + 0.5) / n - 0.5));
          if (!r) ok = false;
          else addTap(r->normalized());
        }
      if (!ok) {
        taps_.resize(before);
        addTap(rays[k]);
      }
    }
  tap_start_[rays.size()] = static_cast<std::int32_t>(taps_.size());
  for (int i = 0; i < 6; ++i) {
    face_used_[i] = any_tap_[i];
    face_rect_[i] = any_tap_[i] ? (face_rect_[i] & cv::Rect(0, 0, face_size_[i], face_size_[i])) : cv::Rect();
  }
  findUnreadBlocks();
}

/// Marks the 4 x 4 buffer blocks holding a pixel that some tap reads (each tap
/// reads 2 x 2 pixels), then collects, per face and per block row, the runs of
/// unmarked blocks within the face's read rectangle.
void CubeMapTable::findUnreadBlocks() {
  constexpr int kB = 4;
  const int bw = (buf_stride_ + kB - 1) / kB, bh = (buf_rows_ + kB - 1) / kB;
  std::vector<char> read(static_cast<std::size_t>(bw) * bh, 0);
  for (const Tap& t : taps_) {
    const int y = t.offset / buf_stride_, x = t.offset % buf_stride_;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int yy = std::min(y + dy, buf_rows_ - 1), xx = std::min(x + dx, buf_stride_ - 1);
        read[static_cast<std::size_t>(yy / kB) * bw + xx / kB] = 1;
      }
  }
  for (int i = 0; i < 6; ++i) {
    unread_[i].clear();
    if (!face_used_[i]) continue;
    const cv::Rect r(face_rect_[i].x, face_off_[i] + face_rect_[i].y, face_rect_[i].width, face_rect_[i].height);
    for (int by = r.y / kB; by * kB < r.y + r.height; ++by) {
      const int y0 = std::max(r.y, by * kB), y1 = std::min(r.y + r.height, (by + 1) * kB);
      int run = -1;  // first block of the current run of unread blocks
      const int bx_end = (r.x + r.width + kB - 1) / kB;
      for (int bx = r.x / kB; bx <= bx_end; ++bx) {
        const bool unread = bx < bx_end && !read[static_cast<std::size_t>(by) * bw + bx];
        if (unread && run < 0) run = bx;
        if (!unread && run >= 0) {
          const int x0 = std::max(r.x, run * kB), x1 = std::min(r.x + r.width, bx * kB);
          if (x1 > x0) unread_[i].emplace_back(x0, y0, x1 - x0, y1 - y0);
          run = -1;
        }
      }
    }
  }
}

/// Each face gets the focal at which one face pixel is no larger than one image
/// pixel anywhere on it (times the resolution scale), or the size asked for.
void CubeMapTable::sizeFaces(const std::vector<char>& valid, const std::vector<signed char>& fid,
                             const std::array<double, 6>& spacing_min, int face_size, double resolution_scale) {
  face_used_.fill(false);
  for (std::size_t k = 0; k < valid.size(); ++k)
    if (valid[k]) face_used_[fid[k]] = true;
  int offset = 0;
  buf_stride_ = 0;
  for (int i = 0; i < 6; ++i) {
    if (!face_used_[i]) {
      face_size_[i] = 0;
      face_off_[i] = offset;
      continue;
    }
    int n = face_size;
    if (n == 0) {
      const double f = resolution_scale / std::max(spacing_min[i], 1e-4);
      n = std::clamp(static_cast<int>(std::ceil(2 * f + 2)), 16, 2048);
      n = (n + 3) / 4 * 4;
    }
    face_size_[i] = n;
    face_off_[i] = offset;
    offset += n;
    buf_stride_ = std::max(buf_stride_, n);
  }
  buf_rows_ = offset;
  largest_face_ = *std::max_element(face_size_.begin(), face_size_.end());
}

/// Appends the bilinear tap of ray `r` and grows the read part of its face.
void CubeMapTable::addTap(const Vec3& r) {
  const int fi = cubeFaceOf(r);
  const Eigen::Vector2d q = onFace(fi, r);
  const double f = faceFocal(fi), c = (face_size_[fi] - 1) / 2.0;
  const double x = std::clamp(f * q.x() + c, 0.0, face_size_[fi] - 1.001);
  const double y = std::clamp(f * q.y() + c, 0.0, face_size_[fi] - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const cv::Rect px(x0, y0, 2, 2);
  face_rect_[fi] = any_tap_[fi] ? (face_rect_[fi] | px) : px;
  any_tap_[fi] = true;
  Tap t;
  t.offset = (face_off_[fi] + y0) * buf_stride_ + x0;
  t.fx = static_cast<std::uint16_t>(std::lround((x - x0) * 256));
  t.fy = static_cast<std::uint16_t>(std::lround((y - y0) * 256));
  taps_.push_back(t);
}

int CubeMapTable::facesUsed() const {
  return static_cast<int>(std::count(face_used_.begin(), face_used_.end(), true));
}

std::pair<const CubeMapTable::Tap*, const CubeMapTable::Tap*> CubeMapTable::taps(int u, int v) const {
  const std::size_t k = static_cast<std::size_t>(v) * width_ + u;
  return {taps_.data() + tap_start_[k], taps_.data() + tap_start_[k + 1]};
}

cv::Mat CubeMapTable::resampleReference(const std::uint8_t* bgra, bool gray) {
  const int W = width_, H = height_;
  const std::uint8_t* src = bgra;
  int channels = 3, pixel = 4;
  if (gray) {
    const cv::Mat faces(buf_rows_, buf_stride_, CV_8UC4, const_cast<std::uint8_t*>(bgra));
    cv::cvtColor(faces, gray_faces_, cv::COLOR_BGRA2GRAY);
    src = gray_faces_.data;
    channels = 1;
    pixel = 1;
  }
  cv::Mat out(H, W, gray ? CV_8UC1 : CV_8UC3);
  const int row = buf_stride_ * pixel;
  for (int v = 0; v < H; ++v) {
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    for (int u = 0; u < W; ++u, o += channels) {
      const std::size_t k = static_cast<std::size_t>(v) * W + u;
      const int b = tap_start_[k], e = tap_start_[k + 1];
      if (b == e) {
        for (int ch = 0; ch < channels; ++ch) o[ch] = 0;
        continue;
      }
      std::uint32_t acc[3] = {0, 0, 0};
      for (int t = b; t < e; ++t) {
        const Tap& tp = taps_[t];
        const std::uint8_t* p = src + static_cast<std::size_t>(tp.offset) * pixel;
        const std::uint32_t fx = tp.fx, fy = tp.fy, gx = 256 - fx, gy = 256 - fy;
        for (int ch = 0; ch < channels; ++ch) {
          const std::uint32_t top = p[ch] * gx + p[ch + pixel] * fx;
          const std::uint32_t bot = p[row + ch] * gx + p[row + ch + pixel] * fx;
          acc[ch] += top * gy + bot * fy;
        }
      }
      const std::uint32_t n = static_cast<std::uint32_t>(e - b);
      const std::uint32_t half = n * 32768u;
      for (int ch = 0; ch < channels; ++ch) o[ch] = static_cast<std::uint8_t>((acc[ch] + half) / (n * 65536u));
    }
  }
  return out;
}

namespace {

/// One image row of the resampling, `C` channels of `P` bytes in the source
/// (1 and 1 for gray, 3 and 4 for BGR from BGRA). The same integer arithmetic as
/// resampleReference(): bilinear weights in 1/256, the sum of the taps in
/// 1/65536, rounded half up; (x + n 2^15) / (n 2^16) is computed as
/// ((x + n 2^15) >> 16) / n, equal for non-negative integers.
template <int C, int P>
void resampleRow(const std::uint8_t* src, int row, const CubeMapTable::Tap* taps, const std::int32_t* start,
                 int width, std::uint8_t* out) {
  for (int u = 0; u < width; ++u, out += C) {
    const int b = start[u], e = start[u + 1];
    if (b == e) {
      for (int ch = 0; ch < C; ++ch) out[ch] = 0;
      continue;
    }
    std::uint32_t acc[C] = {};
    for (int t = b; t < e; ++t) {
      const CubeMapTable::Tap& tp = taps[t];
      const std::uint8_t* p = src + static_cast<std::size_t>(tp.offset) * P;
      const std::uint32_t fx = tp.fx, fy = tp.fy, gx = 256 - fx, gy = 256 - fy;
      for (int ch = 0; ch < C; ++ch) {
        const std::uint32_t top = p[ch] * gx + p[ch + P] * fx;
        const std::uint32_t bot = p[row + ch] * gx + p[row + ch + P] * fx;
        acc[ch] += top * gy + bot * fy;
      }
    }
    const std::uint32_t n = static_cast<std::uint32_t>(e - b);
    const std::uint32_t half = n * 32768u;
    if (n == 1) {
      for (int ch = 0; ch < C; ++ch) out[ch] = static_cast<std::uint8_t>((acc[ch] + half) >> 16);
    } else {
      for (int ch = 0; ch < C; ++ch) out[ch] = static_cast<std::uint8_t>(((acc[ch] + half) >> 16) / n);
    }
  }
}

}  // namespace

cv::Mat CubeMapTable::resample(const std::uint8_t* bgra, bool gray) {
  const int W = width_, H = height_;
  const std::uint8_t* src = bgra;
  if (gray) {
    const cv::Mat faces(buf_rows_, buf_stride_, CV_8UC4, const_cast<std::uint8_t*>(bgra));
    cv::cvtColor(faces, gray_faces_, cv::COLOR_BGRA2GRAY);
    src = gray_faces_.data;
  }
  cv::Mat out(H, W, gray ? CV_8UC1 : CV_8UC3);
  const Tap* taps = taps_.data();
  const std::int32_t* start = tap_start_.data();
  const int stride = buf_stride_;
  // Bands of rows, each pixel written by one thread alone: the result does not
  // depend on the split.
  cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const std::int32_t* s = start + static_cast<std::size_t>(v) * W;
      if (gray) resampleRow<1, 1>(src, stride, taps, s, W, out.ptr<std::uint8_t>(v));
      else resampleRow<3, 4>(src, stride * 4, taps, s, W, out.ptr<std::uint8_t>(v));
    }
  }, 8);
  return out;
}

}  // namespace sim_internal
}  // namespace vmnav
