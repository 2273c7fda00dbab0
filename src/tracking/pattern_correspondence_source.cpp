#include "vmnav/tracking/pattern_correspondence_source.h"

#include <algorithm>
#include <cmath>

#include "tracking/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PatternCorrespondenceOptions::validate() const {
  model.validate();
  tracker.validate();
  homography.validate();
  internal::OptionErrors e("PatternCorrespondenceOptions");
  e.require(num_patterns >= 1, "num_patterns", num_patterns, "must be >= 1");
  e.require(window_size >= 16, "window_size", window_size, "must be >= 16 px");
  e.require(grid_cols >= 1, "grid_cols", grid_cols, "must be >= 1");
  e.require(grid_rows >= 1, "grid_rows", grid_rows, "must be >= 1");
  e.require(points_per_pattern >= 1 && points_per_pattern <= model.num_points, "points_per_pattern",
            points_per_pattern, "must be in [1, model.num_points]");
  e.require(acquire_spread_xy >= 0.0 && std::isfinite(acquire_spread_xy), "acquire_spread_xy",
            acquire_spread_xy, "must be >= 0 px");
  e.require(acquire_spread_theta >= 0.0 && std::isfinite(acquire_spread_theta),
            "acquire_spread_theta", acquire_spread_theta, "must be >= 0 rad");
  e.require(acquire_spread_s >= 0.0 && std::isfinite(acquire_spread_s), "acquire_spread_s",
            acquire_spread_s, "must be >= 0");
  e.require(acquire_iterations >= 1, "acquire_iterations", acquire_iterations, "must be >= 1");
  e.require(min_patterns >= 1 && min_patterns <= num_patterns, "min_patterns", min_patterns,
            "must be in [1, num_patterns]");
  e.throwIfAny();
}

PatternCorrespondenceSource::PatternCorrespondenceSource(const CentralCamera& camera,
                                                         const PatternCorrespondenceOptions& options)
    : camera_(camera), options_(options) {
  options_.validate();
  mask_ = camera_.fieldOfViewMask();
  if (mask_.empty()) mask_ = cv::Mat(camera_.height(), camera_.width(), CV_8U, cv::Scalar(255));
}

void PatternCorrespondenceSource::setTarget(const TrackingTarget& target) {
  const cv::Mat& im = target.image;
  if (im.empty() || im.type() != CV_8UC1 || im.cols != camera_.width() || im.rows != camera_.height())
    throw InputError("", "target.image",
                     "PatternCorrespondenceSource needs the key image, 8-bit gray, of the camera's size");
  trackers_.clear();
  results_.clear();
  chosen_points_.clear();
  // Candidate windows on a grid, inside the field of view; scored by the number
  // of distinctive contour points, then chosen greedily without overlap.
  struct Cand {
    PatternModel model;
    double score;
  };
  std::vector<Cand> cands;
  const float ws = static_cast<float>(options_.window_size);
  for (int gy = 0; gy < options_.grid_rows; ++gy)
    for (int gx = 0; gx < options_.grid_cols; ++gx) {
      const float cx = (gx + 0.5f) * im.cols / options_.grid_cols;
      const float cy = (gy + 0.5f) * im.rows / options_.grid_rows;
      const cv::Rect2f w(cx - ws / 2, cy - ws / 2, ws, ws);
      if (w.x < 0 || w.y < 0 || w.br().x > im.cols || w.br().y > im.rows) continue;
      bool inside = true;
      for (const cv::Point2f c : {w.tl(), w.br() - cv::Point2f(1, 1), cv::Point2f(w.x + ws - 1, w.y),
                                  cv::Point2f(w.x, w.y + ws - 1), cv::Point2f(cx, cy)})
        inside = inside && mask_.at<uchar>(cvRound(c.y), cvRound(c.x)) != 0;
      if (!inside) continue;
      PatternModel m = buildPatternModel(im, w, options_.model);
      if (!m.valid) continue;
      double spread = 0.0;  // prefer windows whose points are well spread
      for (const auto& p : m.points) spread += std::hypot(p.offset.x, p.offset.y);
      cands.push_back({std::move(m), spread});
    }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.score > b.score; });
  std::vector<cv::Rect2f> taken;
  for (auto& c : cands) {
    if (static_cast<int>(trackers_.size()) >= options_.num_patterns) break;
    bool overlap = false;
    for (const auto& t : taken) overlap = overlap || (t & c.model.window).area() > 0.25f * ws * ws;
    if (overlap) continue;
    taken.push_back(c.model.window);
    PatternTrackerOptions to = options_.tracker;
    to.seed = options_.tracker.seed + trackers_.size();  // independent streams per pattern
    trackers_.emplace_back(std::move(c.model), to);
    // Evenly chosen model points for the pairs.
    const int np = static_cast<int>(trackers_.back().model().points.size());
    std::vector<int> idx;
    const int k = std::min(np, options_.points_per_pattern);
    for (int i = 0; i < k; ++i) idx.push_back(i * np / k);
    chosen_points_.push_back(idx);
  }
  has_target_ = true;
  acquired_ = false;
  homography_ = RayHomographyResult{};
}

CorrespondenceResult PatternCorrespondenceSource::update(const cv::Mat& image) {
  CorrespondenceResult out;
  if (!has_target_) {
    out.lost = true;
    out.reason = "no target";
    return out;
  }
  if (image.empty()) {
    out.lost = true;
    out.reason = "empty image (dropped frame)";
    return out;
  }
  if (image.type() != CV_8UC1 || image.cols != camera_.width() || image.rows != camera_.height())
    throw InputError("", "image", "PatternCorrespondenceSource::update needs an 8-bit gray image of the camera's size");
  results_.clear();
  const PatternState spread{options_.acquire_spread_xy, options_.acquire_spread_xy,
                            options_.acquire_spread_theta, options_.acquire_spread_s};
  for (auto& t : trackers_) {
    results_.push_back(acquired_ ? t.update(image)
                                 : t.acquire(image, t.keyState(), spread, options_.acquire_iterations));
  }
  out.reinitialized = !acquired_;
  acquired_ = true;

  std::vector<Eigen::Vector3d> cur_rays, key_rays;
  std::vector<cv::Point2f> cur_px, key_px;
  int tracked = 0;
  for (std::size_t p = 0; p < trackers_.size(); ++p) {
    if (results_[p].lost) continue;
    ++tracked;
    for (int j = 0; j < static_cast<int>(trackers_[p].model().points.size()); ++j)
      out.tracked_px.push_back(trackers_[p].transform(results_[p].state, j));
    for (int j : chosen_points_[p]) {
      const cv::Point2f k = trackers_[p].model().keyPoint(j);
      const cv::Point2f c = trackers_[p].transform(results_[p].state, j);
      const int cx = cvRound(c.x), cy = cvRound(c.y);
      if (cx < 0 || cy < 0 || cx >= mask_.cols || cy >= mask_.rows || !mask_.at<uchar>(cy, cx)) continue;
      auto kr = camera_.lift(Eigen::Vector2d(k.x, k.y));
      auto cr = camera_.lift(Eigen::Vector2d(c.x, c.y));
      if (!kr || !cr) continue;
      key_px.push_back(k);
      cur_px.push_back(c);
      key_rays.push_back(kr->normalized());
      cur_rays.push_back(cr->normalized());
    }
  }
  homography_ = RayHomographyResult{};
  if (cur_rays.size() >= 4) homography_ = estimateRayHomography(cur_rays, key_rays, options_.homography);
  out.verified = homography_.ok;
  for (std::size_t i = 0; i < cur_rays.size(); ++i) {
    if (homography_.ok && !homography_.inliers[i]) continue;
    out.pairs.key_px.push_back(key_px[i]);
    out.pairs.cur_px.push_back(cur_px[i]);
    out.pairs.key_rays.push_back(key_rays[i]);
    out.pairs.cur_rays.push_back(cur_rays[i]);
  }
  if (tracked < options_.min_patterns) {
    out.lost = true;
    out.reason = "only " + std::to_string(tracked) + " of " + std::to_string(trackers_.size()) +
                 " patterns tracked";
  } else if (!out.verified) {
    out.lost = true;
    out.reason = "no homography: " + homography_.reason;
  }
  return out;
}

}  // namespace vmnav
