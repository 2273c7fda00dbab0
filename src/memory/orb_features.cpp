#include "vmnav/memory/orb_features.h"

#include <cmath>
#include <sstream>
#include <cstdint>
#include <cstring>
#include <limits>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace vmnav {

void OrbOptions::validate() const {
  std::ostringstream bad;
  auto add = [&](const char* f, const std::string& v, const char* why) {
    bad << (bad.tellp() > 0 ? "; " : "") << f << " = " << v << " (" << why << ")";
  };
  if (max_features < 8) add("max_features", std::to_string(max_features), "must be >= 8");
  if (!(scale_factor > 1.0 && scale_factor <= 2.0)) add("scale_factor", formatValue(scale_factor), "must be in (1, 2]");
  if (levels < 1) add("levels", std::to_string(levels), "must be >= 1");
  if (edge_threshold < 0) add("edge_threshold", std::to_string(edge_threshold), "must be >= 0");
  if (patch_size < 2) add("patch_size", std::to_string(patch_size), "must be >= 2");
  if (fast_threshold < 1 || fast_threshold > 254) add("fast_threshold", std::to_string(fast_threshold), "must be in [1, 254]");
  if (bad.tellp() > 0) throw InputError("", "OrbOptions", bad.str());
}

void BinaryMatchOptions::validate() const {
  std::ostringstream bad;
  if (!(ratio > 0.0 && ratio <= 1.0)) bad << "ratio = " << formatValue(ratio) << " (must be in (0, 1])";
  if (max_distance < 0) bad << (bad.tellp() > 0 ? "; " : "") << "max_distance = " << max_distance << " (must be >= 0)";
  if (bad.tellp() > 0) throw InputError("", "BinaryMatchOptions", bad.str());
}

KeyFeatures detectOrbFeatures(const cv::Mat& image, const cv::Mat& mask, const OrbOptions& o) {
  o.validate();
  if (image.empty() || image.type() != CV_8UC1)
    throw InputError("", "image", "ORB detection needs a non-empty 8-bit gray (CV_8UC1) image");
  if (!mask.empty() && (mask.size() != image.size() || mask.type() != CV_8UC1))
    throw InputError("", "mask", "must be CV_8UC1 of the image's size");
  auto orb = cv::ORB::create(o.max_features, static_cast<float>(o.scale_factor), o.levels, o.edge_threshold, 0, 2,
                             cv::ORB::HARRIS_SCORE, o.patch_size, o.fast_threshold);
  KeyFeatures f;
  orb->detectAndCompute(image, mask, f.keypoints, f.descriptors);
  if (f.descriptors.empty()) f.descriptors = cv::Mat(0, 32, CV_8U);
  return f;
}

cv::Mat orbDetectionMask(const cv::Mat& fov_mask, const OrbOptions& o) {
  if (fov_mask.empty() || static_cast<std::size_t>(cv::countNonZero(fov_mask)) == fov_mask.total()) return fov_mask;
  const int r = o.patch_size / 2 + 1;
  cv::Mat eroded;  // a new buffer: the caller's mask is left as it is
  cv::erode(fov_mask, eroded, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  return eroded;
}

KeyFeatures detectOrbFeatures(const cv::Mat& image, const CentralCamera& camera, const OrbOptions& o) {
  return detectOrbFeatures(image, orbDetectionMask(camera.fieldOfViewMask(), o), o);
}

namespace {

// Rows copied into 64-bit words (zero padded), so that any byte width works.
std::vector<std::uint64_t> packRows(const cv::Mat& m, int words) {
  std::vector<std::uint64_t> out(static_cast<std::size_t>(m.rows) * words, 0);
  const int bytes = m.cols * static_cast<int>(m.elemSize());
  for (int r = 0; r < m.rows; ++r) std::memcpy(&out[static_cast<std::size_t>(r) * words], m.ptr(r), bytes);
  return out;
}

// For each query row: the best train row (-1 if none), its distance and the second best distance.
struct TwoNearest {
  std::vector<int> best, d1, d2;
};

// The distance loop, unrolled for 32-byte (ORB) descriptors.
#define VMNAV_TWO_NEAREST_BODY                                                            \
  for (int i = 0; i < nq; ++i) {                                                          \
    const std::uint64_t* qi = q + static_cast<std::size_t>(i) * words;                    \
    int b1 = std::numeric_limits<int>::max(), b2 = b1, j1 = -1;                           \
    const std::uint64_t q0 = qi[0], q1 = words > 1 ? qi[1] : 0, q2 = words > 2 ? qi[2] : 0, \
                        q3 = words > 3 ? qi[3] : 0;                                       \
    for (int j = 0; j < nt; ++j) {                                                        \
      const std::uint64_t* tj = t + static_cast<std::size_t>(j) * words;                  \
      int d;                                                                              \
      if (words == 4) {                                                                   \
        d = __builtin_popcountll(q0 ^ tj[0]) + __builtin_popcountll(q1 ^ tj[1]) +         \
            __builtin_popcountll(q2 ^ tj[2]) + __builtin_popcountll(q3 ^ tj[3]);          \
      } else {                                                                            \
        d = 0;                                                                            \
        for (int w = 0; w < words; ++w) d += __builtin_popcountll(qi[w] ^ tj[w]);         \
      }                                                                                   \
      if (d < b2) {                                                                       \
        if (d < b1) {                                                                     \
          b2 = b1;                                                                        \
          b1 = d;                                                                         \
          j1 = j;                                                                         \
        } else {                                                                          \
          b2 = d;                                                                         \
        }                                                                                 \
      }                                                                                   \
    }                                                                                     \
    r.best[i] = j1;                                                                       \
    r.d1[i] = b1;                                                                         \
    r.d2[i] = b2;                                                                         \
  }

void twoNearestGeneric(const std::uint64_t* q, int nq, const std::uint64_t* t, int nt, int words, TwoNearest& r) {
  VMNAV_TWO_NEAREST_BODY
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// Same loop compiled for the POPCNT instruction (chosen at run time).
__attribute__((target("popcnt"))) void twoNearestPopcnt(const std::uint64_t* q, int nq, const std::uint64_t* t,
                                                        int nt, int words, TwoNearest& r) {
  VMNAV_TWO_NEAREST_BODY
}
bool cpuHasPopcnt() {
  static const bool has = __builtin_cpu_supports("popcnt");
  return has;
}
#endif
#undef VMNAV_TWO_NEAREST_BODY

TwoNearest twoNearest(const std::vector<std::uint64_t>& q, int nq, const std::vector<std::uint64_t>& t, int nt,
                      int words) {
  TwoNearest r;
  r.best.assign(nq, -1);
  r.d1.assign(nq, 0);
  r.d2.assign(nq, 0);
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (cpuHasPopcnt()) {
    twoNearestPopcnt(q.data(), nq, t.data(), nt, words, r);
    return r;
  }
#endif
  twoNearestGeneric(q.data(), nq, t.data(), nt, words, r);
  return r;
}

}  // namespace

std::vector<cv::DMatch> matchBinaryFeatures(const cv::Mat& query, const cv::Mat& train, const BinaryMatchOptions& o) {
  o.validate();
  std::vector<cv::DMatch> out;
  if (query.rows == 0 || train.rows == 0) return out;
  if (query.depth() != CV_8U || train.depth() != CV_8U || query.cols != train.cols || query.channels() != 1 ||
      train.channels() != 1)
    throw InputError("", "descriptors", "binary descriptors must be CV_8U with the same number of columns (" +
                                            std::to_string(query.cols) + " vs " + std::to_string(train.cols) + ")");
  const int words = (query.cols + 7) / 8;
  const std::vector<std::uint64_t> q = packRows(query, words), t = packRows(train, words);
  const TwoNearest nn = twoNearest(q, query.rows, t, train.rows, words);
  std::vector<int> best_of_train(train.rows, -1);  // position in `out` of the query matched to each train row
  for (int i = 0; i < query.rows; ++i) {
    const int j1 = nn.best[i], b1 = nn.d1[i], b2 = nn.d2[i];
    if (j1 < 0 || b1 > o.max_distance) continue;
    if (train.rows > 1 && !(b1 < o.ratio * b2)) continue;
    const cv::DMatch m(i, j1, static_cast<float>(b1));
    int& slot = best_of_train[j1];
    if (slot < 0) {
      slot = static_cast<int>(out.size());
      out.push_back(m);
    } else if (m.distance < out[slot].distance) {
      out[slot] = m;
    }
  }
  return out;
}

}  // namespace vmnav
