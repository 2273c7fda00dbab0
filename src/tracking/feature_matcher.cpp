#include "vmnav/tracking/feature_matcher.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "core/option_errors_internal.h"

namespace vmnav {

void FeatureMatchOptions::validate() const {
  internal::OptionErrors e("FeatureMatchOptions");
  e.require(ratio > 0.0 && ratio <= 1.0, "ratio", ratio, "must be in (0, 1]");
  e.require(max_distance >= 0, "max_distance", max_distance, "must be >= 0");
  e.require(mode == MatchMode::kNone || mode == MatchMode::kCrossCheck || mode == MatchMode::kUniqueTrain, "mode",
            static_cast<int>(mode), "must be kNone, kCrossCheck or kUniqueTrain");
  e.throwIfAny();
}

namespace {

// Rows copied into 64-bit words (zero padded), so that any byte width works.
std::vector<std::uint64_t> packRows(const cv::Mat& m, int words) {
  std::vector<std::uint64_t> out(static_cast<std::size_t>(m.rows) * words, 0);
  const int bytes = m.cols * static_cast<int>(m.elemSize());
  if (bytes == 0) return out;  // zero-width rows: every distance is 0
  for (int r = 0; r < m.rows; ++r) std::memcpy(&out[static_cast<std::size_t>(r) * words], m.ptr(r), bytes);
  return out;
}

// For each query row: the nearest train row (-1 if none; the first of equals), its
// distance and the second best distance (INT_MAX with a single train row). With
// kTrainBest, for each train row also the nearest query row (the first of equals).
struct Nearest {
  std::vector<int> best, d1, d2;
  std::vector<int> train_best, train_d;
};

// The distance loop, unrolled for 32-byte (ORB) descriptors.
#define VMNAV_NEAREST_BODY                                                                  \
  for (int i = 0; i < nq; ++i) {                                                            \
    const std::uint64_t* qi = q + static_cast<std::size_t>(i) * words;                      \
    int b1 = std::numeric_limits<int>::max(), b2 = b1, j1 = -1;                             \
    const std::uint64_t q0 = words > 0 ? qi[0] : 0, q1 = words > 1 ? qi[1] : 0,                \
                        q2 = words > 2 ? qi[2] : 0, q3 = words > 3 ? qi[3] : 0;             \
    for (int j = 0; j < nt; ++j) {                                                          \
      const std::uint64_t* tj = t + static_cast<std::size_t>(j) * words;                    \
      int d;                                                                                \
      if (words == 4) {                                                                     \
        d = __builtin_popcountll(q0 ^ tj[0]) + __builtin_popcountll(q1 ^ tj[1]) +           \
            __builtin_popcountll(q2 ^ tj[2]) + __builtin_popcountll(q3 ^ tj[3]);            \
      } else {                                                                              \
        d = 0;                                                                              \
        for (int w = 0; w < words; ++w) d += __builtin_popcountll(qi[w] ^ tj[w]);           \
      }                                                                                     \
      if (d < b2) {                                                                         \
        if (d < b1) {                                                                       \
          b2 = b1;                                                                          \
          b1 = d;                                                                           \
          j1 = j;                                                                           \
        } else {                                                                            \
          b2 = d;                                                                           \
        }                                                                                   \
      }                                                                                     \
      if (kTrainBest && d < r.train_d[j]) {                                                 \
        r.train_d[j] = d;                                                                   \
        r.train_best[j] = i;                                                                \
      }                                                                                     \
    }                                                                                       \
    r.best[i] = j1;                                                                         \
    r.d1[i] = b1;                                                                           \
    r.d2[i] = b2;                                                                           \
  }

template <bool kTrainBest>
void nearestGeneric(const std::uint64_t* q, int nq, const std::uint64_t* t, int nt, int words, Nearest& r) {
  VMNAV_NEAREST_BODY
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// Same loop compiled for the POPCNT instruction (chosen at run time).
template <bool kTrainBest>
__attribute__((target("popcnt"))) void nearestPopcnt(const std::uint64_t* q, int nq, const std::uint64_t* t, int nt,
                                                     int words, Nearest& r) {
  VMNAV_NEAREST_BODY
}
bool cpuHasPopcnt() {
  static const bool has = __builtin_cpu_supports("popcnt");
  return has;
}
#endif
#undef VMNAV_NEAREST_BODY

template <bool kTrainBest>
void nearest(const std::uint64_t* q, int nq, const std::uint64_t* t, int nt, int words, Nearest& r) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (cpuHasPopcnt()) {
    nearestPopcnt<kTrainBest>(q, nq, t, nt, words, r);
    return;
  }
#endif
  nearestGeneric<kTrainBest>(q, nq, t, nt, words, r);
}

// The matching proper, on checked non-empty CV_8UC1 matrices of the same width.
std::vector<cv::DMatch> match(const cv::Mat& query, const cv::Mat& train, const FeatureMatchOptions& o) {
  const int nq = query.rows, nt = train.rows;
  const int words = (query.cols + 7) / 8;
  const std::vector<std::uint64_t> q = packRows(query, words), t = packRows(train, words);
  Nearest nn;
  nn.best.assign(nq, -1);
  nn.d1.assign(nq, 0);
  nn.d2.assign(nq, 0);
  if (o.mode == MatchMode::kCrossCheck) {
    nn.train_best.assign(nt, -1);
    nn.train_d.assign(nt, std::numeric_limits<int>::max());
    nearest<true>(q.data(), nq, t.data(), nt, words, nn);
  } else {
    nearest<false>(q.data(), nq, t.data(), nt, words, nn);
  }

  std::vector<cv::DMatch> out;
  std::vector<int> slot_of_train;  // kUniqueTrain: position in `out` of each train row's match (-1: none)
  if (o.mode == MatchMode::kUniqueTrain) slot_of_train.assign(nt, -1);
  for (int i = 0; i < nq; ++i) {
    const int j1 = nn.best[i], b1 = nn.d1[i], b2 = nn.d2[i];
    if (j1 < 0 || b1 > o.max_distance) continue;
    if (nt > 1 && !(b1 < o.ratio * b2)) continue;
    const cv::DMatch m(i, j1, static_cast<float>(b1));
    switch (o.mode) {
      case MatchMode::kNone:
        out.push_back(m);
        break;
      case MatchMode::kCrossCheck:
        if (nn.train_best[j1] == i) out.push_back(m);
        break;
      case MatchMode::kUniqueTrain: {
        int& slot = slot_of_train[j1];
        if (slot < 0) {
          slot = static_cast<int>(out.size());
          out.push_back(m);
        } else if (m.distance < out[slot].distance) {
          out[slot] = m;
        }
        break;
      }
    }
  }
  return out;
}

void checkFeatures(const KeyFeatures& f, const char* which) {
  if (!f.consistent())
    throw InputError("", which, "matchFeatures: keypoint and descriptor counts differ");
  if (!f.descriptors.empty() && f.descriptors.type() != CV_8UC1)
    throw InputError("", which, "matchFeatures: descriptors must be CV_8U (binary)");
}

}  // namespace

std::vector<cv::DMatch> matchFeatures(const KeyFeatures& query, const KeyFeatures& train,
                                      const FeatureMatchOptions& options) {
  options.validate();
  checkFeatures(query, "query");
  checkFeatures(train, "train");
  if (query.descriptors.rows == 0 || train.descriptors.rows == 0) return {};
  if (query.descriptors.cols != train.descriptors.cols)
    throw InputError("", "descriptors", "matchFeatures: descriptor lengths differ");
  return match(query.descriptors, train.descriptors, options);
}

std::vector<cv::DMatch> matchDescriptors(const cv::Mat& query, const cv::Mat& train,
                                         const FeatureMatchOptions& options) {
  options.validate();
  if (query.rows == 0 || train.rows == 0) return {};
  if (query.depth() != CV_8U || train.depth() != CV_8U || query.cols != train.cols || query.channels() != 1 ||
      train.channels() != 1)
    throw InputError("", "descriptors", "binary descriptors must be CV_8U with the same number of columns (" +
                                            std::to_string(query.cols) + " vs " + std::to_string(train.cols) + ")");
  return match(query, train, options);
}

}  // namespace vmnav
