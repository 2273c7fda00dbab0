// The one feature stack (tracking/feature_detector.h, tracking/feature_matcher.h)
// gives bit for bit the results of the two stacks it replaced: the visual memory's
// (memory/orb_features.{h,cpp}: plain ORB detection, the fast popcount matcher with
// one match per train row) and the tracking's former detector and matcher (grid
// bucketing; a normHamming loop with ratio test and optional cross check).
//
// The former implementations are kept below, unchanged but for their names, as the
// test's oracle; every case compares keypoints (every field), descriptors (every
// byte), detection masks, and match lists (same matches, same order, same
// distances) over seeded random images, masks, options and descriptor sets.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core/hal/hal.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

// ============================================================================
// Former implementations, kept as the test's oracle (do not "fix" them).
// ============================================================================

// ---- Former memory stack: memory/orb_features.{h,cpp} -----------------------
namespace former_memory {

struct OrbOptions {
  int max_features = 600;
  double scale_factor = 1.2;
  int levels = 4;
  int edge_threshold = 19;
  int patch_size = 31;
  int fast_threshold = 12;
  void validate() const;
};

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

struct BinaryMatchOptions {
  double ratio = 0.8;
  int max_distance = 64;
  void validate() const;
};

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
#define FORMER_VMNAV_TWO_NEAREST_BODY                                                     \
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
  FORMER_VMNAV_TWO_NEAREST_BODY
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
__attribute__((target("popcnt"))) void twoNearestPopcnt(const std::uint64_t* q, int nq, const std::uint64_t* t,
                                                        int nt, int words, TwoNearest& r) {
  FORMER_VMNAV_TWO_NEAREST_BODY
}
bool cpuHasPopcnt() {
  static const bool has = __builtin_cpu_supports("popcnt");
  return has;
}
#endif
#undef FORMER_VMNAV_TWO_NEAREST_BODY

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

}  // namespace former_memory

// ---- Former tracking stack: tracking/feature_{detector,matcher}.cpp ---------
namespace former_tracking {

// (the former validators used internal::OptionErrors; same rules here)
void require(std::string& msg, bool ok, const char* field, double value, const char* requirement) {
  if (ok) return;
  if (!msg.empty()) msg += "; ";
  msg += std::string(field) + " = " + formatValue(value) + " (" + requirement + ")";
}

struct FeatureDetectorOptions {
  int max_features = 1000;
  int grid_cols = 8;
  int grid_rows = 6;
  int fast_threshold = 12;
  int pyramid_levels = 4;
  double scale_factor = 1.2;
  int patch_size = 31;
  double oversampling = 4.0;
  void validate() const;
};

void FeatureDetectorOptions::validate() const {
  std::string e;
  require(e, max_features > 0, "max_features", max_features, "must be > 0");
  require(e, grid_cols >= 1, "grid_cols", grid_cols, "must be >= 1");
  require(e, grid_rows >= 1, "grid_rows", grid_rows, "must be >= 1");
  require(e, fast_threshold >= 1 && fast_threshold <= 254, "fast_threshold", fast_threshold, "must be in [1, 254]");
  require(e, pyramid_levels >= 1 && pyramid_levels <= 12, "pyramid_levels", pyramid_levels, "must be in [1, 12]");
  require(e, scale_factor > 1.0 && scale_factor <= 2.0, "scale_factor", scale_factor, "must be in (1, 2]");
  require(e, patch_size >= 7 && patch_size % 2 == 1, "patch_size", patch_size, "must be odd and >= 7");
  require(e, oversampling >= 1.0 && std::isfinite(oversampling), "oversampling", oversampling, "must be >= 1");
  if (!e.empty()) throw InputError("FeatureDetectorOptions: " + e);
}

KeyFeatures detectFeatures(const cv::Mat& gray, const cv::Mat& mask, const FeatureDetectorOptions& options) {
  options.validate();
  if (gray.empty() || gray.type() != CV_8UC1)
    throw InputError("", "image", "detectFeatures needs a non-empty 8-bit gray image");
  if (!mask.empty() && (mask.size() != gray.size() || mask.type() != CV_8UC1))
    throw InputError("", "mask", "detectFeatures: mask must be 8-bit and of the image's size");

  // Erode the field-of-view mask so that descriptor patches stay inside it.
  cv::Mat eroded;
  const int radius = options.patch_size / 2 + 1;
  if (!mask.empty()) {
    cv::erode(mask, eroded, cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                                      cv::Size(2 * radius + 1, 2 * radius + 1)));
  }

  const int raw = static_cast<int>(std::ceil(options.max_features * options.oversampling));
  cv::Ptr<cv::ORB> orb =
      cv::ORB::create(raw, static_cast<float>(options.scale_factor), options.pyramid_levels,
                      options.patch_size, 0, 2, cv::ORB::HARRIS_SCORE, options.patch_size,
                      options.fast_threshold);
  std::vector<cv::KeyPoint> kps;
  orb->detect(gray, kps, eroded);

  // Grid bucketing, round robin: the i-th strongest corner of every cell comes
  // before the (i+1)-th of any cell, so texture-poor cells keep their share.
  const double cw = static_cast<double>(gray.cols) / options.grid_cols;
  const double ch = static_cast<double>(gray.rows) / options.grid_rows;
  std::vector<int> order(kps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return kps[a].response > kps[b].response;
  });
  std::vector<int> cell_count(options.grid_cols * options.grid_rows, 0);
  std::vector<int> rank(kps.size(), 0);
  for (int idx : order) {
    const int cx = std::min(options.grid_cols - 1, static_cast<int>(kps[idx].pt.x / cw));
    const int cy = std::min(options.grid_rows - 1, static_cast<int>(kps[idx].pt.y / ch));
    rank[idx] = cell_count[cy * options.grid_cols + cx]++;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank[a] < rank[b]; });
  if (static_cast<int>(order.size()) > options.max_features) order.resize(options.max_features);
  std::vector<cv::KeyPoint> kept;
  kept.reserve(order.size());
  for (int idx : order) kept.push_back(kps[idx]);

  KeyFeatures out;
  if (kept.empty()) {
    out.descriptors = cv::Mat(0, 32, CV_8U);
    return out;
  }
  orb->compute(gray, kept, out.descriptors);
  out.keypoints = std::move(kept);
  if (out.descriptors.empty()) out.descriptors = cv::Mat(0, 32, CV_8U);
  return out;
}

struct FeatureMatchOptions {
  double ratio = 0.8;
  int max_distance = 80;
  bool cross_check = true;
  void validate() const;
};

void FeatureMatchOptions::validate() const {
  std::string e;
  require(e, ratio > 0.0 && ratio <= 1.0, "ratio", ratio, "must be in (0, 1]");
  require(e, max_distance >= 0 && max_distance <= 256, "max_distance", max_distance, "must be in [0, 256]");
  if (!e.empty()) throw InputError("FeatureMatchOptions: " + e);
}

void checkFeatures(const KeyFeatures& f, const char* which) {
  if (!f.consistent())
    throw InputError("", which, "matchFeatures: keypoint and descriptor counts differ");
  if (!f.descriptors.empty() && f.descriptors.type() != CV_8UC1)
    throw InputError("", which, "matchFeatures: descriptors must be CV_8U (binary)");
}

struct Best2 {
  int best = std::numeric_limits<int>::max();
  int second = std::numeric_limits<int>::max();
  int idx = -1;
};

std::vector<cv::DMatch> matchFeatures(const KeyFeatures& query, const KeyFeatures& train,
                                      const FeatureMatchOptions& options) {
  options.validate();
  checkFeatures(query, "query");
  checkFeatures(train, "train");
  std::vector<cv::DMatch> out;
  const int nq = query.descriptors.rows, nt = train.descriptors.rows;
  if (nq == 0 || nt == 0) return out;
  if (query.descriptors.cols != train.descriptors.cols)
    throw InputError("", "descriptors", "matchFeatures: descriptor lengths differ");
  const int len = query.descriptors.cols;

  // One pass over all pairs gives both directions' nearest neighbours.
  std::vector<Best2> q_best(nq);
  std::vector<int> t_best_dist(nt, std::numeric_limits<int>::max());
  std::vector<int> t_best_idx(nt, -1);
  for (int i = 0; i < nq; ++i) {
    const uchar* a = query.descriptors.ptr<uchar>(i);
    Best2& b = q_best[i];
    for (int j = 0; j < nt; ++j) {
      const int d = cv::hal::normHamming(a, train.descriptors.ptr<uchar>(j), len);
      if (d < b.best) {
        b.second = b.best;
        b.best = d;
        b.idx = j;
      } else if (d < b.second) {
        b.second = d;
      }
      if (d < t_best_dist[j]) {
        t_best_dist[j] = d;
        t_best_idx[j] = i;
      }
    }
  }
  for (int i = 0; i < nq; ++i) {
    const Best2& b = q_best[i];
    if (b.idx < 0 || b.best > options.max_distance) continue;
    if (b.second != std::numeric_limits<int>::max() &&
        !(b.best < options.ratio * b.second))
      continue;
    if (options.cross_check && t_best_idx[b.idx] != i) continue;
    out.emplace_back(i, b.idx, static_cast<float>(b.best));
  }
  return out;
}

}  // namespace former_tracking

// ============================================================================
// Comparisons
// ============================================================================

// Bitwise equality of two floats (no tolerance anywhere in this file).
bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

::testing::AssertionResult sameMats(const cv::Mat& a, const cv::Mat& b) {
  if (a.rows != b.rows || a.cols != b.cols || a.type() != b.type())
    return ::testing::AssertionFailure() << "shape " << a.rows << "x" << a.cols << " type " << a.type() << " vs "
                                         << b.rows << "x" << b.cols << " type " << b.type();
  const std::size_t row_bytes = static_cast<std::size_t>(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    if (row_bytes > 0 && std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0)
      return ::testing::AssertionFailure() << "row " << r << " differs";
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameFeatures(const KeyFeatures& expected, const KeyFeatures& actual) {
  if (expected.keypoints.size() != actual.keypoints.size())
    return ::testing::AssertionFailure() << expected.keypoints.size() << " keypoints expected, got "
                                         << actual.keypoints.size();
  for (std::size_t i = 0; i < expected.keypoints.size(); ++i) {
    const cv::KeyPoint &e = expected.keypoints[i], &a = actual.keypoints[i];
    if (!sameBits(e.pt.x, a.pt.x) || !sameBits(e.pt.y, a.pt.y) || !sameBits(e.size, a.size) ||
        !sameBits(e.angle, a.angle) || !sameBits(e.response, a.response) || e.octave != a.octave ||
        e.class_id != a.class_id)
      return ::testing::AssertionFailure() << "keypoint " << i << " differs: " << e.pt << " vs " << a.pt;
  }
  const auto d = sameMats(expected.descriptors, actual.descriptors);
  if (!d) return ::testing::AssertionFailure() << "descriptors: " << d.message();
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameMatches(const std::vector<cv::DMatch>& expected, const std::vector<cv::DMatch>& actual) {
  if (expected.size() != actual.size())
    return ::testing::AssertionFailure() << expected.size() << " matches expected, got " << actual.size();
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const cv::DMatch &e = expected[k], &a = actual[k];
    if (e.queryIdx != a.queryIdx || e.trainIdx != a.trainIdx || e.imgIdx != a.imgIdx ||
        !sameBits(e.distance, a.distance))
      return ::testing::AssertionFailure() << "match " << k << ": (" << e.queryIdx << ", " << e.trainIdx << ", "
                                           << e.distance << ") expected, got (" << a.queryIdx << ", " << a.trainIdx
                                           << ", " << a.distance << ")";
  }
  return ::testing::AssertionSuccess();
}

// Outcome of a call: its value, or that it threw InputError (or cv::Exception:
// ORB on pyramid levels too small for the image, before as now).
template <class T>
struct Outcome {
  bool threw = false;     ///< InputError
  bool cv_threw = false;  ///< cv::Exception
  T value{};
};
template <class F>
auto outcomeOf(F f) -> Outcome<decltype(f())> {
  Outcome<decltype(f())> o;
  try {
    o.value = f();
  } catch (const InputError&) {
    o.threw = true;
  } catch (const cv::Exception&) {
    o.cv_threw = true;
  }
  return o;
}

// ---- Random inputs ------------------------------------------------------------

cv::Mat randomImage(std::mt19937& rng, int w, int h) {
  const int kind = static_cast<int>(rng() % 6);
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(static_cast<int>(rng() % 256)));
  cv::RNG cvrng(rng());
  if (kind == 0) return img;  // blank: no corner at all
  if (kind == 1) {            // pure noise
    cvrng.fill(img, cv::RNG::UNIFORM, 0, 256);
    return img;
  }
  if (kind == 2) {  // gradient with a little noise
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img.at<uchar>(y, x) = static_cast<uchar>((x * 255) / std::max(1, w - 1));
  }
  // Shapes (kinds 2..5), low contrast for kind 5.
  const int amp = kind == 5 ? 20 : 256;
  std::uniform_int_distribution<int> xs(-w / 4, w + w / 4), ys(-h / 4, h + h / 4), gray(0, amp - 1);
  std::uniform_int_distribution<int> rad(1, std::max(2, std::min(w, h) / 4));
  const int n = 5 + static_cast<int>(rng() % 60);
  for (int i = 0; i < n; ++i) {
    switch (rng() % 3) {
      case 0: cv::circle(img, {xs(rng), ys(rng)}, rad(rng), cv::Scalar(gray(rng)), cv::FILLED, cv::LINE_AA); break;
      case 1: cv::rectangle(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), cv::FILLED); break;
      default:
        cv::line(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), 1 + static_cast<int>(rng() % 3));
    }
  }
  cv::Mat noise(h, w, CV_8UC1);
  cvrng.fill(noise, cv::RNG::UNIFORM, 0, 1 + static_cast<int>(rng() % 16));
  img += noise;
  return img;
}

// Masks of every kind a caller may pass: none, full (binary or not), discs,
// blobs with several non-zero values, nothing.
cv::Mat randomMask(std::mt19937& rng, int w, int h, int kind) {
  switch (kind) {
    case 0: return cv::Mat();
    case 1: return cv::Mat(h, w, CV_8UC1, cv::Scalar(255));
    case 2: {  // non-zero everywhere, several values (kept as it is by the memory's mask helper)
      cv::Mat m(h, w, CV_8UC1);
      cv::RNG(rng()).fill(m, cv::RNG::UNIFORM, 1, 256);
      return m;
    }
    case 3: {  // field-of-view disc (the catadioptric case)
      cv::Mat m(h, w, CV_8UC1, cv::Scalar(0));
      cv::circle(m, {w / 2, h / 2}, std::max(1, static_cast<int>(std::min(w, h) * (0.3 + 0.25 * (rng() % 5) / 4.0))),
                 cv::Scalar(255), cv::FILLED);
      return m;
    }
    case 4: {  // blobs of several values
      cv::Mat m(h, w, CV_8UC1, cv::Scalar(0));
      for (int i = 0; i < 4; ++i)
        cv::ellipse(m, {static_cast<int>(rng() % w), static_cast<int>(rng() % h)},
                    {1 + static_cast<int>(rng() % w), 1 + static_cast<int>(rng() % h)}, static_cast<double>(rng() % 180),
                    0, 360, cv::Scalar(1 + static_cast<int>(rng() % 255)), cv::FILLED);
      return m;
    }
    default: return cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  }
}

struct CommonDetectorParams {
  int max_features, levels, patch, fast, edge, grid_cols, grid_rows;
  double scale, oversampling;
};

CommonDetectorParams randomDetectorParams(std::mt19937& rng) {
  CommonDetectorParams p;
  p.max_features = 8 + static_cast<int>(rng() % 1500);
  p.levels = 1 + static_cast<int>(rng() % 8);
  p.patch = 7 + 2 * static_cast<int>(rng() % 18);  // odd, 7..41
  p.fast = 1 + static_cast<int>(rng() % 60);
  p.edge = static_cast<int>(rng() % 41);
  p.grid_cols = 1 + static_cast<int>(rng() % 10);
  p.grid_rows = 1 + static_cast<int>(rng() % 10);
  p.scale = rng() % 3 == 0 ? 1.2 : 1.0 + (1 + rng() % 1000) / 1000.0;  // (1, 2]
  p.oversampling = 1.0 + (rng() % 500) / 100.0;
  return p;
}

constexpr int kDetectorCases = 240;
constexpr int kMatcherCases = 3000;

// ============================================================================
// Tests
// ============================================================================

TEST(FeatureStackEquivalence, DefaultsAreEachCallersFormerDefaults) {
  const former_memory::OrbOptions orb;
  const FeatureDetectorOptions mem = FeatureDetectorOptions::memoryDefaults();
  EXPECT_EQ(mem.max_features, orb.max_features);
  EXPECT_EQ(mem.scale_factor, orb.scale_factor);
  EXPECT_EQ(mem.pyramid_levels, orb.levels);
  ASSERT_TRUE(mem.edge_threshold.has_value());
  EXPECT_EQ(*mem.edge_threshold, orb.edge_threshold);
  EXPECT_EQ(mem.patch_size, orb.patch_size);
  EXPECT_EQ(mem.fast_threshold, orb.fast_threshold);
  EXPECT_FALSE(mem.bucketing);
  EXPECT_FALSE(mem.erode_mask);

  const former_tracking::FeatureDetectorOptions ft;
  const FeatureDetectorOptions tr;
  EXPECT_EQ(tr.max_features, ft.max_features);
  EXPECT_EQ(tr.grid_cols, ft.grid_cols);
  EXPECT_EQ(tr.grid_rows, ft.grid_rows);
  EXPECT_EQ(tr.fast_threshold, ft.fast_threshold);
  EXPECT_EQ(tr.pyramid_levels, ft.pyramid_levels);
  EXPECT_EQ(tr.scale_factor, ft.scale_factor);
  EXPECT_EQ(tr.patch_size, ft.patch_size);
  EXPECT_EQ(tr.oversampling, ft.oversampling);
  EXPECT_FALSE(tr.edge_threshold.has_value());  // the patch size, as before
  EXPECT_TRUE(tr.bucketing);
  EXPECT_TRUE(tr.erode_mask);

  const former_memory::BinaryMatchOptions bm;
  const FeatureMatchOptions mm = FeatureMatchOptions::memoryDefaults();
  EXPECT_EQ(mm.ratio, bm.ratio);
  EXPECT_EQ(mm.max_distance, bm.max_distance);
  EXPECT_EQ(mm.mode, MatchMode::kUniqueTrain);

  const former_tracking::FeatureMatchOptions fm;
  const FeatureMatchOptions tm;
  EXPECT_EQ(tm.ratio, fm.ratio);
  EXPECT_EQ(tm.max_distance, fm.max_distance);
  EXPECT_EQ(tm.mode, fm.cross_check ? MatchMode::kCrossCheck : MatchMode::kNone);
}

// Detection, both ways, over seeded random images, masks and options.
TEST(FeatureStackEquivalence, DetectionIsBitIdentical) {
  const cv::Size sizes[] = {{64, 48}, {97, 61}, {160, 120}, {320, 240}, {640, 480}, {33, 200}, {321, 97}};
  int memory_cases = 0, tracking_cases = 0, with_features = 0, masked = 0, opencv_errors = 0;
  for (int c = 0; c < kDetectorCases; ++c) {
    SCOPED_TRACE("detection case " + std::to_string(c));
    std::mt19937 rng(1000 + c);
    const cv::Size sz = sizes[rng() % (sizeof sizes / sizeof sizes[0])];
    const cv::Mat img = randomImage(rng, sz.width, sz.height);
    const int mask_kind = c % 6;
    const cv::Mat fov = randomMask(rng, sz.width, sz.height, mask_kind);
    const cv::Mat fov_copy = fov.clone();
    const bool defaults = c % 5 == 0;
    const CommonDetectorParams p = randomDetectorParams(rng);

    // The memory's way: the mask helper once, then plain ORB.
    former_memory::OrbOptions oo;
    FeatureDetectorOptions no = FeatureDetectorOptions::memoryDefaults();
    if (!defaults) {
      oo.max_features = no.max_features = p.max_features;
      oo.scale_factor = no.scale_factor = p.scale;
      oo.levels = no.pyramid_levels = p.levels;
      oo.edge_threshold = p.edge;
      no.edge_threshold = p.edge;
      oo.patch_size = no.patch_size = p.patch;
      oo.fast_threshold = no.fast_threshold = p.fast;
    }
    // The former stacks had no contrast fallback (its own tests: feature_detector_test).
    no.min_fast_threshold = no.fast_threshold;
    const cv::Mat old_mask = former_memory::orbDetectionMask(fov, oo);
    const cv::Mat new_mask = featureDetectionMask(fov, no);
    ASSERT_TRUE(sameMats(old_mask, new_mask));
    EXPECT_EQ(old_mask.data == fov.data, new_mask.data == fov.data);  // the mask itself when nothing to erode
    const auto old_mem = outcomeOf([&] { return former_memory::detectOrbFeatures(img, old_mask, oo); });
    const auto new_mem = outcomeOf([&] { return detectFeatures(img, new_mask, no); });
    ASSERT_FALSE(old_mem.threw || new_mem.threw);
    ASSERT_EQ(old_mem.cv_threw, new_mem.cv_threw) << "memory way";
    ASSERT_TRUE(sameFeatures(old_mem.value, new_mem.value)) << "memory way";
    ++memory_cases;

    // The tracking's way: the field-of-view mask eroded inside, grid bucketing.
    former_tracking::FeatureDetectorOptions ot;
    FeatureDetectorOptions nt;
    if (!defaults) {
      ot.max_features = nt.max_features = p.max_features;
      ot.grid_cols = nt.grid_cols = p.grid_cols;
      ot.grid_rows = nt.grid_rows = p.grid_rows;
      ot.fast_threshold = nt.fast_threshold = p.fast;
      ot.pyramid_levels = nt.pyramid_levels = p.levels;
      ot.scale_factor = nt.scale_factor = p.scale;
      ot.patch_size = nt.patch_size = p.patch;
      ot.oversampling = nt.oversampling = p.oversampling;
    }
    nt.min_fast_threshold = nt.fast_threshold;
    const auto old_tr = outcomeOf([&] { return former_tracking::detectFeatures(img, fov, ot); });
    const auto new_tr = outcomeOf([&] { return detectFeatures(img, fov, nt); });
    ASSERT_FALSE(old_tr.threw || new_tr.threw);
    ASSERT_EQ(old_tr.cv_threw, new_tr.cv_threw) << "tracking way";
    ASSERT_TRUE(sameFeatures(old_tr.value, new_tr.value)) << "tracking way";
    ++tracking_cases;

    EXPECT_TRUE(sameMats(fov, fov_copy));  // the caller's mask is untouched
    if (!old_mem.value.keypoints.empty() && !old_tr.value.keypoints.empty()) ++with_features;
    if (old_mem.cv_threw || old_tr.cv_threw) ++opencv_errors;
    if (!fov.empty()) ++masked;
  }
  std::printf("[coverage] detection: %d memory-way + %d tracking-way cases (%d with features both ways, %d masked, "
              "%d where ORB itself failed both before and now)\n",
              memory_cases, tracking_cases, with_features, masked, opencv_errors);
  EXPECT_GT(with_features, kDetectorCases / 3);  // the cases are not all trivial
}

// Descriptor sets with ties: random bytes, low-entropy bytes (many equal
// distances), planted near copies, duplicated rows; sometimes a view into a
// wider matrix (rows not contiguous).
cv::Mat randomDescriptors(std::mt19937& rng, int rows, int cols, int kind, const cv::Mat& copy_from) {
  cv::Mat m;
  const bool view = rows > 0 && cols > 0 && rng() % 4 == 0;
  cv::Mat storage(rows, cols + (view ? 5 : 0), CV_8U);
  m = view ? storage.colRange(2, 2 + cols) : storage;
  cv::RNG cvrng(rng());
  if (rows == 0 || cols == 0) return m;
  switch (kind) {
    case 0: cvrng.fill(m, cv::RNG::UNIFORM, 0, 256); break;
    case 1: cvrng.fill(m, cv::RNG::UNIFORM, 0, 2); break;  // bits 0/1 of each byte: distances tie a lot
    case 2: {  // rows drawn from a few templates: exact ties
      cv::Mat templates(3, cols, CV_8U);
      cvrng.fill(templates, cv::RNG::UNIFORM, 0, 256);
      for (int r = 0; r < rows; ++r) templates.row(static_cast<int>(rng() % 3)).copyTo(m.row(r));
      break;
    }
    default: cvrng.fill(m, cv::RNG::UNIFORM, 0, 256);
  }
  // Planted near copies of the other set's rows, a few bits flipped.
  if (!copy_from.empty() && copy_from.cols == cols) {
    const int n = std::min(rows, copy_from.rows) / 2;
    for (int i = 0; i < n; ++i) {
      const int src = static_cast<int>(rng() % copy_from.rows), dst = static_cast<int>(rng() % rows);
      copy_from.row(src).copyTo(m.row(dst));
      const int flips = static_cast<int>(rng() % 12);
      for (int f = 0; f < flips; ++f) m.at<uchar>(dst, static_cast<int>(rng() % cols)) ^= 1u << (rng() % 8);
    }
  }
  // Duplicated rows.
  if (rows > 1 && rng() % 2 == 0)
    for (int k = 0; k < 1 + rows / 8; ++k) m.row(static_cast<int>(rng() % rows)).copyTo(m.row(static_cast<int>(rng() % rows)));
  return m;
}

KeyFeatures withKeypoints(const cv::Mat& descriptors) {
  KeyFeatures f;
  f.descriptors = descriptors;
  for (int i = 0; i < descriptors.rows; ++i) f.keypoints.emplace_back(static_cast<float>(i), 0.f, 31.f);
  return f;
}

TEST(FeatureStackEquivalence, MatchingIsBitIdentical) {
  const int widths[] = {32, 32, 32, 32, 1, 7, 8, 16, 31, 33, 61, 64, 128, 1024};
  const int counts[] = {0, 1, 2, 3, 5, 17, 64, 100, 300};
  int cases = 0, empty_cases = 0, single_train = 0, zero_width = 0, with_matches = 0, replaced_in_unique = 0;
  long long compared_matches = 0;
  for (int c = 0; c < kMatcherCases; ++c) {
    SCOPED_TRACE("matching case " + std::to_string(c));
    std::mt19937 rng(5000 + c);
    const int cols = c % 50 == 7 ? 0 : widths[rng() % (sizeof widths / sizeof widths[0])];
    auto count = [&] {
      int n = rng() % 2 ? counts[rng() % (sizeof counts / sizeof counts[0])] : static_cast<int>(rng() % 301);
      if (cols >= 128) n = std::min(n, 40);
      return n;
    };
    const int nq = count(), nt = count();
    const int kind = static_cast<int>(rng() % 4);
    const cv::Mat train = randomDescriptors(rng, nt, cols, kind, cv::Mat());
    const cv::Mat query = randomDescriptors(rng, nq, cols, kind, train);
    const int bits = 8 * std::max(cols, 1);
    double ratio;
    switch (rng() % 4) {
      case 0: ratio = 1.0; break;
      case 1: ratio = 0.8; break;
      default: ratio = (1 + rng() % 1000) / 1000.0;
    }
    int max_distance;
    switch (rng() % 5) {
      case 0: max_distance = 0; break;
      case 1: max_distance = bits; break;
      case 2: max_distance = 64; break;
      default: max_distance = static_cast<int>(rng() % (bits + 1));
    }
    const bool defaults = c % 10 == 3;
    ++cases;
    if (nq == 0 || nt == 0) ++empty_cases;
    if (nt == 1) ++single_train;
    if (cols == 0) ++zero_width;

    // The memory's way: one match per train row.
    if (cols > 0) {  // (the former kernel read past zero-width rows; not an input it was given)
      former_memory::BinaryMatchOptions om;
      FeatureMatchOptions nm = FeatureMatchOptions::memoryDefaults();
      if (!defaults) {
        om.ratio = nm.ratio = ratio;
        om.max_distance = nm.max_distance = max_distance;
      }
      const auto expected = former_memory::matchBinaryFeatures(query, train, om);
      ASSERT_TRUE(sameMatches(expected, matchDescriptors(query, train, nm))) << "kUniqueTrain, matchDescriptors";
      ASSERT_TRUE(sameMatches(expected, matchFeatures(withKeypoints(query), withKeypoints(train), nm)))
          << "kUniqueTrain, matchFeatures";
      compared_matches += static_cast<long long>(expected.size());
      if (!expected.empty()) ++with_matches;
      // Did a later query take a train row over (the case the order rule is about)?
      for (std::size_t k = 1; k < expected.size(); ++k)
        if (expected[k].queryIdx < expected[k - 1].queryIdx) {
          ++replaced_in_unique;
          break;
        }
    }

    // The tracking's way: cross check, or the ratio test and cap alone.
    for (const bool cross : {true, false}) {
      former_tracking::FeatureMatchOptions ot;
      FeatureMatchOptions nm;
      ot.cross_check = cross;
      nm.mode = cross ? MatchMode::kCrossCheck : MatchMode::kNone;
      if (!defaults) {
        ot.ratio = nm.ratio = ratio;
        ot.max_distance = nm.max_distance = std::min(max_distance, 256);  // the former range
      }
      const KeyFeatures qf = withKeypoints(query), tf = withKeypoints(train);
      const auto expected = former_tracking::matchFeatures(qf, tf, ot);
      ASSERT_TRUE(sameMatches(expected, matchFeatures(qf, tf, nm))) << (cross ? "kCrossCheck" : "kNone");
      ASSERT_TRUE(sameMatches(expected, matchDescriptors(query, train, nm)))
          << (cross ? "kCrossCheck" : "kNone") << ", matchDescriptors";
      compared_matches += static_cast<long long>(expected.size());
    }
  }
  std::printf("[coverage] matching: %d cases x 3 modes (%d with an empty side, %d with one train row, %d of zero "
              "width, %d with memory-way matches, %d where a later query took a train row over); %lld matches "
              "compared\n",
              cases, empty_cases, single_train, zero_width, with_matches, replaced_in_unique, compared_matches);
  EXPECT_GT(with_matches, kMatcherCases / 3);
  EXPECT_GT(replaced_in_unique, 0);
}

// The same inputs are rejected (InputError) or accepted as before.
TEST(FeatureStackEquivalence, BadInputsAreRejectedAsBefore) {
  const cv::Mat d32(4, 32, CV_8U, cv::Scalar(7)), d16(4, 16, CV_8U, cv::Scalar(7));
  const cv::Mat wrong_depth(4, 16, CV_16U, cv::Scalar(7)), two_channels(4, 32, CV_8UC2, cv::Scalar(7));
  const cv::Mat none(0, 32, CV_8U), none_wrong(0, 8, CV_32F);
  const std::vector<std::pair<cv::Mat, cv::Mat>> pairs = {
      {d32, d16},          {d16, d32},        {d32, wrong_depth}, {wrong_depth, wrong_depth}, {two_channels, d32},
      {d32, two_channels}, {none, d16},       {d16, none},        {none_wrong, d32},          {d32, none_wrong},
      {cv::Mat(), d32},    {d32, cv::Mat()},  {d32, d32}};
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    SCOPED_TRACE("pair " + std::to_string(k));
    const cv::Mat &q = pairs[k].first, &t = pairs[k].second;
    const auto a = outcomeOf([&] { return former_memory::matchBinaryFeatures(q, t, {}); });
    const auto b = outcomeOf([&] { return matchDescriptors(q, t, FeatureMatchOptions::memoryDefaults()); });
    EXPECT_EQ(a.threw, b.threw);
    if (!a.threw && !b.threw) {
      EXPECT_TRUE(sameMatches(a.value, b.value));
    }
    // Feature sets: consistent ones, and ones with one keypoint too many.
    for (const int extra : {0, 1}) {
      KeyFeatures qf = withKeypoints(q), tf = withKeypoints(t);
      if (extra) qf.keypoints.emplace_back(0.f, 0.f, 1.f);
      for (const bool cross : {true, false}) {
        former_tracking::FeatureMatchOptions ot;
        ot.cross_check = cross;
        FeatureMatchOptions nm;
        nm.mode = cross ? MatchMode::kCrossCheck : MatchMode::kNone;
        const auto c = outcomeOf([&] { return former_tracking::matchFeatures(qf, tf, ot); });
        const auto d = outcomeOf([&] { return matchFeatures(qf, tf, nm); });
        EXPECT_EQ(c.threw, d.threw) << "extra " << extra << " cross " << cross;
        if (!c.threw && !d.threw) {
      EXPECT_TRUE(sameMatches(c.value, d.value));
    }
      }
    }
  }
  // Detection: bad images and masks.
  const cv::Mat img(60, 80, CV_8UC1, cv::Scalar(3));
  const std::vector<std::pair<cv::Mat, cv::Mat>> images = {
      {cv::Mat(), cv::Mat()},
      {cv::Mat(60, 80, CV_32F, cv::Scalar(0)), cv::Mat()},
      {cv::Mat(60, 80, CV_8UC3, cv::Scalar(0)), cv::Mat()},
      {img, cv::Mat(30, 40, CV_8UC1, cv::Scalar(255))},
      {img, cv::Mat(60, 80, CV_16U, cv::Scalar(255))},
      {img, cv::Mat(60, 80, CV_8UC1, cv::Scalar(255))},
      {img, cv::Mat()}};
  for (std::size_t k = 0; k < images.size(); ++k) {
    SCOPED_TRACE("image " + std::to_string(k));
    const cv::Mat &im = images[k].first, &mask = images[k].second;
    const auto a = outcomeOf([&] { return former_memory::detectOrbFeatures(im, mask, {}); });
    const auto b = outcomeOf([&] { return detectFeatures(im, mask, FeatureDetectorOptions::memoryDefaults()); });
    EXPECT_EQ(a.threw, b.threw);
    EXPECT_EQ(a.cv_threw, b.cv_threw);
    if (!a.threw && !b.threw) {
      EXPECT_TRUE(sameFeatures(a.value, b.value));
    }
    const auto c = outcomeOf([&] { return former_tracking::detectFeatures(im, mask, {}); });
    const auto d = outcomeOf([&] { return detectFeatures(im, mask); });
    EXPECT_EQ(c.threw, d.threw);
    if (!c.threw && !d.threw) {
      EXPECT_TRUE(sameFeatures(c.value, d.value));
    }
  }
}

}  // namespace
}  // namespace vmnav
