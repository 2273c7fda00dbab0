#include "tracking/patch_align_internal.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "tracking/sampling_internal.h"

namespace vmnav::internal {

std::optional<cv::Point2f> alignPatch(const cv::Mat& key, const cv::Point2f& key_px,
                                      const Eigen::Matrix2f& J, const cv::Mat& cur,
                                      const cv::Point2f& guess, int half, int iterations,
                                      float max_shift, float min_ncc) {
  const int side = 2 * half + 1, ext = side + 2;  // template with a 1 px border for gradients
  const int n = side * side;
  // Key-image footprint of the extended template must be inside the key image.
  const float rx = (std::abs(J(0, 0)) + std::abs(J(0, 1))) * (half + 1);
  const float ry = (std::abs(J(1, 0)) + std::abs(J(1, 1))) * (half + 1);
  if (key_px.x - rx < 0.f || key_px.y - ry < 0.f || key_px.x + rx >= key.cols - 1.f ||
      key_px.y + ry >= key.rows - 1.f)
    return std::nullopt;
  thread_local std::vector<float> T, G;
  T.resize(static_cast<std::size_t>(ext * ext));
  for (int y = 0; y < ext; ++y)
    for (int x = 0; x < ext; ++x) {
      const float dx = static_cast<float>(x - half - 1), dy = static_cast<float>(y - half - 1);
      T[static_cast<std::size_t>(y * ext + x)] =
          bilinear(key, key_px.x + J(0, 0) * dx + J(0, 1) * dy, key_px.y + J(1, 0) * dx + J(1, 1) * dy);
    }
  // Template (inner part), its mean/std and gradients.
  G.resize(static_cast<std::size_t>(3 * n));
  double sum = 0.0, sum2 = 0.0;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const float t = T[static_cast<std::size_t>((y + 1) * ext + x + 1)];
      sum += t;
      sum2 += static_cast<double>(t) * t;
    }
  const float mean_t = static_cast<float>(sum / n);
  const float std_t = static_cast<float>(std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))));
  if (std_t < 1.0f) return std::nullopt;
  Eigen::Matrix2f H = Eigen::Matrix2f::Zero();
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const std::size_t c = static_cast<std::size_t>((y + 1) * ext + x + 1);
      const float gx = 0.5f * (T[c + 1] - T[c - 1]) / std_t;
      const float gy = 0.5f * (T[c + ext] - T[c - ext]) / std_t;
      const std::size_t k = static_cast<std::size_t>(y * side + x);
      G[3 * k] = (T[c] - mean_t) / std_t;
      G[3 * k + 1] = gx;
      G[3 * k + 2] = gy;
      H(0, 0) += gx * gx;
      H(0, 1) += gx * gy;
      H(1, 1) += gy * gy;
    }
  H(1, 0) = H(0, 1);
  // Weakly constrained patches (an edge, a smooth blob) slide under appearance
  // changes: require both eigenvalues of the normalized Hessian to be large.
  const float tr = H.trace(), det = H.determinant();
  const float lmin = 0.5f * (tr - std::sqrt(std::max(0.f, tr * tr - 4.f * det)));
  if (lmin < 0.01f * n || det < 1e-6f * n * n) return std::nullopt;
  const Eigen::Matrix2f Hinv = H.inverse();

  thread_local std::vector<float> I;
  I.resize(static_cast<std::size_t>(n));
  // Samples the current patch centred at c into I; false when it leaves the image.
  double mean_c = 0.0, std_c = 0.0;
  auto sample = [&](const cv::Point2f& c) {
    if (c.x - half < 0.f || c.y - half < 0.f || c.x + half >= cur.cols - 1.f || c.y + half >= cur.rows - 1.f)
      return false;
    double s = 0.0, s2 = 0.0;
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) {
        const float v = bilinear(cur, c.x + static_cast<float>(x - half), c.y + static_cast<float>(y - half));
        I[static_cast<std::size_t>(y * side + x)] = v;
        s += v;
        s2 += static_cast<double>(v) * v;
      }
    mean_c = s / n;
    std_c = std::sqrt(std::max(0.0, s2 / n - mean_c * mean_c));
    return true;
  };
  cv::Point2f c = guess;
  for (int it = 0; it < iterations; ++it) {
    if (!sample(c)) return std::nullopt;
    const float mean_i = static_cast<float>(mean_c);
    const float std_i = static_cast<float>(std_c);
    if (std_i < 1.0f) return std::nullopt;
    Eigen::Vector2f b = Eigen::Vector2f::Zero();
    for (int k = 0; k < n; ++k) {
      const float e = (I[static_cast<std::size_t>(k)] - mean_i) / std_i - G[3 * static_cast<std::size_t>(k)];
      b.x() += G[3 * static_cast<std::size_t>(k) + 1] * e;
      b.y() += G[3 * static_cast<std::size_t>(k) + 2] * e;
    }
    const Eigen::Vector2f d = Hinv * b;
    c.x -= d.x();
    c.y -= d.y();
    if (std::hypot(c.x - guess.x, c.y - guess.y) > max_shift) return std::nullopt;
    if (d.squaredNorm() < 1e-4f) break;
  }
  if (min_ncc > -1.f) {
    // The correlation of the template with the current patch where it ended.
    if (!sample(c) || std_c < 1.0) return std::nullopt;
    double st = 0.0;
    for (int k = 0; k < n; ++k) st += (I[static_cast<std::size_t>(k)] - mean_c) * G[3 * static_cast<std::size_t>(k)];
    if (st / (n * std_c) < min_ncc) return std::nullopt;
  }
  return c;
}

}  // namespace vmnav::internal
