#include "vmnav/tracking/feature_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core/hal/hal.hpp>

#include "core/option_errors_internal.h"

namespace vmnav {

void FeatureMatchOptions::validate() const {
  internal::OptionErrors e("FeatureMatchOptions");
  e.require(ratio > 0.0 && ratio <= 1.0, "ratio", ratio, "must be in (0, 1]");
  e.require(max_distance >= 0 && max_distance <= 256, "max_distance", max_distance,
            "must be in [0, 256]");
  e.throwIfAny();
}

namespace {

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

}  // namespace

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

}  // namespace vmnav
