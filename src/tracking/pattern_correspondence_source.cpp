#include "vmnav/tracking/pattern_correspondence_source.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/option_errors_internal.h"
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
  e.require(acquire_search_radius >= 0, "acquire_search_radius", acquire_search_radius, "must be >= 0 px");
  e.require(acquire_min_score >= -1.0 && acquire_min_score <= 1.0, "acquire_min_score", acquire_min_score,
            "must be in [-1, 1]");
  e.require(acquire_min_scale > 0.0 && std::isfinite(acquire_min_scale), "acquire_min_scale", acquire_min_scale,
            "must be > 0");
  e.require(acquire_max_scale >= acquire_min_scale && std::isfinite(acquire_max_scale), "acquire_max_scale",
            acquire_max_scale, "must be >= acquire_min_scale");
  e.require(refine_iterations >= 1, "refine_iterations", refine_iterations, "must be >= 1");
  e.require(research_interval >= 0, "research_interval", research_interval, "must be >= 0 frames");
  e.require(refine_max_shift > 0.0 && std::isfinite(refine_max_shift), "refine_max_shift", refine_max_shift,
            "must be > 0 px");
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

namespace {

/// Smallest over largest eigenvalue of a symmetric 2x2 matrix [a b; b c] (0 when degenerate).
double isotropy(double a, double b, double c) {
  const double tr = a + c, det = a * c - b * b;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double hi = tr / 2 + disc, lo = tr / 2 - disc;
  return hi > 1e-12 ? std::max(0.0, lo) / hi : 0.0;
}

}  // namespace

double patternScore(const PatternModel& model) {
  const std::size_t n = model.points.size();
  if (n < 3) return 0.0;
  // Gradient orientations: each point constrains the pose along its gradient only.
  double gxx = 0, gxy = 0, gyy = 0;
  // Positions: points on one line leave the rotation and the scale free.
  double mx = 0, my = 0;
  for (const PatternPoint& p : model.points) {
    const double cx = std::cos(p.phi), cy = std::sin(p.phi);
    gxx += cx * cx, gxy += cx * cy, gyy += cy * cy;
    mx += p.offset.x, my += p.offset.y;
  }
  mx /= n, my /= n;
  double pxx = 0, pxy = 0, pyy = 0;
  for (const PatternPoint& p : model.points) {
    const double dx = p.offset.x - mx, dy = p.offset.y - my;
    pxx += dx * dx, pxy += dx * dy, pyy += dy * dy;
  }
  const double radius = std::sqrt((pxx + pyy) / n);  // (px)
  return static_cast<double>(n) * isotropy(gxx, gxy, gyy) * isotropy(pxx, pxy, pyy) * radius;
}

void PatternCorrespondenceSource::setTarget(const TrackingTarget& target) {
  const cv::Mat& im = target.image;
  if (im.empty() || im.type() != CV_8UC1 || im.cols != camera_.width() || im.rows != camera_.height())
    throw InputError("", "target.image",
                     "PatternCorrespondenceSource needs the key image, 8-bit gray, of the camera's size");
  trackers_.clear();
  results_.clear();
  chosen_points_.clear();
  key_image_ = im;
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
      cands.push_back({std::move(m), 0.0});
      cands.back().score = patternScore(cands.back().model);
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
  acquired_pattern_.assign(trackers_.size(), true);
  last_state_.assign(trackers_.size(), PatternState{});
  velocity_.assign(trackers_.size(), PatternState{0.0, 0.0, 0.0, 1.0});
  has_velocity_.assign(trackers_.size(), false);
  lost_frames_.assign(trackers_.size(), 0);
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
  for (std::size_t p = 0; p < trackers_.size(); ++p) {
    PatternTracker& t = trackers_[p];
    PatternTrackResult r;
    r.lost = true;  // patterns not acquired on this target, or not found again
    if (!acquired_) {
      PatternState start;
      acquired_pattern_[p] = searchPattern(image, t.model(), start);
      if (acquired_pattern_[p]) r = t.acquire(image, start, spread, options_.acquire_iterations);
    } else if (acquired_pattern_[p] && !t.lost()) {
      if (options_.constant_velocity && has_velocity_[p]) t.predict(velocity_[p]);
      r = t.update(image);
    } else if (acquired_pattern_[p]) {
      // Lost while tracking: every research_interval frames, search it again
      // around where it was last seen; in between, the tracker's own search
      // (its widened random walk).
      PatternState start;
      if (options_.research_interval > 0 && ++lost_frames_[p] % options_.research_interval == 0) {
        if (searchPatternAt(image, t.model(), last_state_[p], start))
          r = t.acquire(image, start, spread, options_.acquire_iterations);
      } else {
        r = t.update(image);
      }
    }
    results_.push_back(r);
  }
  for (std::size_t p = 0; p < trackers_.size(); ++p) {
    const PatternTrackResult& r = results_[p];
    if (r.lost) {
      has_velocity_[p] = false;
      continue;
    }
    lost_frames_[p] = 0;
    if (acquired_) {
      const PatternState& a = last_state_[p];
      velocity_[p] = PatternState{r.state.x - a.x, r.state.y - a.y, r.state.theta - a.theta,
                                  a.s > 0 ? r.state.s / a.s : 1.0};
      has_velocity_[p] = true;
    }
    last_state_[p] = r.state;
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
    cv::Matx33f H;
    const bool refined = options_.refine_homography && refinePattern(image, p, results_[p].state, H);
    for (int j : chosen_points_[p]) {
      const cv::Point2f k = trackers_[p].model().keyPoint(j);
      cv::Point2f c = trackers_[p].transform(results_[p].state, j);
      if (refined) {
        const cv::Vec3f q = H * cv::Vec3f(k.x, k.y, 1.f);
        c = cv::Point2f(q[0] / q[2], q[1] / q[2]);
      }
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

bool PatternCorrespondenceSource::searchPattern(const cv::Mat& image, const PatternModel& model,
                                                PatternState& found) const {
  found = PatternState{model.centre.x, model.centre.y, 0.0, 1.0};
  if (options_.acquire_search_radius <= 0) return true;
  return searchPatternAt(image, model, found, found);
}

bool PatternCorrespondenceSource::searchPatternAt(const cv::Mat& image, const PatternModel& model,
                                                  const PatternState& around, PatternState& found) const {
  const int r = std::max(1, options_.acquire_search_radius);
  const cv::Rect win = cv::Rect(model.window) & cv::Rect(0, 0, key_image_.cols, key_image_.rows);
  if (win.width < 8 || win.height < 8) return false;
  // The window where `around` puts it (its scale about the centre), widened by r.
  const double cx = around.x, cy = around.y;
  const double hw = around.s * win.width / 2.0, hh = around.s * win.height / 2.0;
  const cv::Rect area = cv::Rect(cvRound(cx - hw) - r, cvRound(cy - hh) - r, cvRound(2 * hw) + 2 * r,
                                 cvRound(2 * hh) + 2 * r) &
                        cv::Rect(0, 0, image.cols, image.rows);
  if (area.width < 8 || area.height < 8) return false;
  // Scales from acquire_min_scale to acquire_max_scale (of the key window),
  // about 12 % apart: the key image's content looks smaller from behind its pose.
  const double lo = options_.acquire_min_scale, hi = options_.acquire_max_scale;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::log(hi / lo) / std::log(1.12))));
  found = around;
  double best = -2.0;
  for (int i = 0; i <= steps; ++i) {
    const double scale = lo * std::pow(hi / lo, static_cast<double>(i) / steps);
    cv::Mat templ;
    cv::resize(key_image_(win), templ, cv::Size(), scale, scale, cv::INTER_AREA);
    if (templ.cols < 8 || templ.rows < 8 || templ.cols > area.width || templ.rows > area.height) continue;
    cv::Mat score;
    cv::matchTemplate(image(area), templ, score, cv::TM_CCOEFF_NORMED);
    double peak = 0.0;
    cv::Point at;
    cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
    if (peak <= best) continue;
    best = peak;
    // The window centre, scaled about the window origin, lands here.
    found.x = area.x + at.x + scale * (model.centre.x - win.x);
    found.y = area.y + at.y + scale * (model.centre.y - win.y);
    found.s = scale;
  }
  return best >= options_.acquire_min_score;
}

bool PatternCorrespondenceSource::refinePattern(const cv::Mat& image, std::size_t p, const PatternState& st,
                                                cv::Matx33f& cHk_px) const {
  const PatternModel& model = trackers_[p].model();
  const cv::Rect win = cv::Rect(model.window) & cv::Rect(0, 0, key_image_.cols, key_image_.rows);
  if (win.width < 8 || win.height < 8) return false;
  // The similarity as a homography from window coordinates to the current image.
  const float c = static_cast<float>(std::cos(st.theta) * st.s), s = static_cast<float>(std::sin(st.theta) * st.s);
  const float ox = win.x - model.centre.x, oy = win.y - model.centre.y;  // window origin about the centre
  cv::Mat warp = (cv::Mat_<float>(3, 3) << c, -s, static_cast<float>(st.x) + c * ox - s * oy,  //
                  s, c, static_cast<float>(st.y) + s * ox + c * oy,                              //
                  0.f, 0.f, 1.f);
  const cv::Mat initial = warp.clone();
  try {
    cv::findTransformECC(key_image_(win), image, warp, cv::MOTION_HOMOGRAPHY,
                         cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options_.refine_iterations,
                                          1e-4),
                         cv::noArray(), 3);
  } catch (const cv::Exception&) {
    return false;  // no convergence (e.g. a pattern without texture)
  }
  if (!cv::checkRange(warp)) return false;
  // Window coordinates <- key pixels.
  const cv::Matx33f shift(1.f, 0.f, -static_cast<float>(win.x), 0.f, 1.f, -static_cast<float>(win.y), 0.f, 0.f, 1.f);
  const cv::Matx33f H = cv::Matx33f(warp) * shift, H0 = cv::Matx33f(initial) * shift;
  for (const int j : chosen_points_[p]) {
    const cv::Point2f k = model.keyPoint(j);
    const cv::Vec3f a = H * cv::Vec3f(k.x, k.y, 1.f), b = H0 * cv::Vec3f(k.x, k.y, 1.f);
    if (!(std::abs(a[2]) > 1e-6f)) return false;
    if (std::hypot(a[0] / a[2] - b[0] / b[2], a[1] / a[2] - b[1] / b[2]) > options_.refine_max_shift) return false;
  }
  cHk_px = H;
  return true;
}

}  // namespace vmnav
