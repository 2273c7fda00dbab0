#include "vmnav/tracking/feature_correspondence_source.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/option_errors_internal.h"
#include "tracking/patch_align_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void FeatureCorrespondenceOptions::validate() const {
  detector.validate();
  matcher.validate();
  homography.validate();
  internal::OptionErrors e("FeatureCorrespondenceOptions");
  e.require(klt_window >= 5 && klt_window % 2 == 1, "klt_window", klt_window, "must be odd and >= 5");
  e.require(klt_levels >= 0 && klt_levels <= 6, "klt_levels", klt_levels, "must be in [0, 6]");
  e.require(klt_iterations >= 1, "klt_iterations", klt_iterations, "must be >= 1");
  e.require(klt_epsilon > 0.0 && std::isfinite(klt_epsilon), "klt_epsilon", klt_epsilon, "must be > 0 px");
  e.require(klt_min_eigen >= 0.0 && std::isfinite(klt_min_eigen), "klt_min_eigen", klt_min_eigen,
            "must be >= 0");
  e.require(anchor_interval >= 0, "anchor_interval", anchor_interval, "must be >= 0");
  e.require(anchor_max_shift > 0.0 && std::isfinite(anchor_max_shift), "anchor_max_shift",
            anchor_max_shift, "must be > 0 px");
  e.require(max_tracked >= 4, "max_tracked", max_tracked, "must be >= 4");
  e.require(min_tracked >= 0 && min_tracked <= max_tracked, "min_tracked", min_tracked,
            "must be in [0, max_tracked]");
  e.require(min_tracked_fraction >= 0.0 && min_tracked_fraction <= 1.0, "min_tracked_fraction",
            min_tracked_fraction, "must be in [0, 1]");
  e.require(min_verified >= 4, "min_verified", min_verified, "must be >= 4");
  e.require(guide_max_points >= 0, "guide_max_points", guide_max_points, "must be >= 0");
  e.require(guide_min_ncc >= -1.0 && guide_min_ncc <= 1.0, "guide_min_ncc", guide_min_ncc, "must be in [-1, 1]");
  e.require(guide_max_shift > 0.0 && std::isfinite(guide_max_shift), "guide_max_shift", guide_max_shift,
            "must be finite and > 0 px");
  e.require(border_margin >= 0.0 && std::isfinite(border_margin), "border_margin", border_margin,
            "must be >= 0 px");
  e.throwIfAny();
}

FeatureCorrespondenceSource::FeatureCorrespondenceSource(const CentralCamera& camera,
                                                         const FeatureCorrespondenceOptions& options)
    : camera_(camera), options_(options) {
  options_.validate();
  mask_ = camera_.fieldOfViewMask();
  if (mask_.empty()) mask_ = cv::Mat(camera_.height(), camera_.width(), CV_8U, cv::Scalar(255));
  // Inner mask: the field of view shrunk by the margin and the KLT half window,
  // and kept away from the image border.
  const int r = static_cast<int>(std::ceil(options_.border_margin));
  cv::Mat padded;
  cv::copyMakeBorder(mask_, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (r > 0)
    cv::erode(padded, padded,
              cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  inner_mask_ = padded(cv::Rect(1, 1, mask_.cols, mask_.rows)).clone();
}

bool FeatureCorrespondenceSource::insideMask(const cv::Point2f& p) const {
  const int x = cvRound(p.x), y = cvRound(p.y);
  if (!(p.x >= 0.f && p.y >= 0.f) || x < 0 || y < 0 || x >= inner_mask_.cols || y >= inner_mask_.rows)
    return false;
  return inner_mask_.at<uchar>(y, x) != 0;
}

void FeatureCorrespondenceSource::setTarget(const TrackingTarget& target) {
  if (target.features.keypoints.empty() && target.image.empty())
    throw InputError("", "target", "FeatureCorrespondenceSource: a target needs features or an image");
  if (!target.image.empty() && (target.image.type() != CV_8UC1 ||
                                target.image.cols != camera_.width() ||
                                target.image.rows != camera_.height()))
    throw InputError("", "target.image", "must be 8-bit gray and of the camera's size");
  if (!target.features.consistent())
    throw InputError("", "target.features", "keypoint and descriptor counts differ");
  target_ = target;
  has_guide_ = false;
  if (target_.features.keypoints.empty())
    target_.features = detectFeatures(target_.image, mask_, options_.detector);
  const auto& kps = target_.features.keypoints;
  key_rays_.assign(kps.size(), Eigen::Vector3d::Zero());
  key_ray_ok_.assign(kps.size(), 0);
  for (std::size_t i = 0; i < kps.size(); ++i) {
    if (auto r = camera_.lift(Eigen::Vector2d(kps[i].pt.x, kps[i].pt.y))) {
      key_rays_[i] = r->normalized();
      key_ray_ok_[i] = 1;
    }
  }
  tracks_.clear();
  has_target_ = true;
  need_match_ = true;
  ref_count_ = 0;
}

std::vector<FeatureCorrespondenceSource::Track> FeatureCorrespondenceSource::matchFromScratch(
    const cv::Mat& image) {
  KeyFeatures cur = detectFeatures(image, mask_, options_.detector);
  std::vector<cv::DMatch> m = matchFeatures(target_.features, cur, options_.matcher);
  stats_.matched = static_cast<int>(m.size());
  std::vector<Track> out;
  out.reserve(m.size());
  for (const auto& d : m) {
    if (!key_ray_ok_[static_cast<std::size_t>(d.queryIdx)]) continue;
    out.push_back({d.queryIdx, cur.keypoints[static_cast<std::size_t>(d.trainIdx)].pt});
  }
  return out;
}

int FeatureCorrespondenceSource::verify(std::vector<Track>& tracks) {
  std::vector<Eigen::Vector3d> cur_rays, key_rays;
  std::vector<Track> lifted;
  cur_rays.reserve(tracks.size());
  key_rays.reserve(tracks.size());
  for (const auto& t : tracks) {
    auto r = camera_.lift(Eigen::Vector2d(t.cur.x, t.cur.y));
    if (!r) continue;
    cur_rays.push_back(r->normalized());
    key_rays.push_back(key_rays_[static_cast<std::size_t>(t.key_idx)]);
    lifted.push_back(t);
  }
  stats_.homography = RayHomographyResult{};
  tracks.clear();
  if (static_cast<int>(lifted.size()) < 4) {
    if (options_.keep_unverified) tracks = std::move(lifted);
    return -1;
  }
  stats_.homography = estimateRayHomography(cur_rays, key_rays, options_.homography);
  const RayHomographyResult& h = stats_.homography;
  int inliers = 0;
  for (std::size_t i = 0; i < lifted.size(); ++i) {
    lifted[i].inlier = !h.ok || h.inliers[i];
    inliers += lifted[i].inlier;
    if (lifted[i].inlier || options_.keep_unverified) tracks.push_back(lifted[i]);
  }
  return h.ok ? inliers : -1;
}

void FeatureCorrespondenceSource::anchor(std::vector<Track>& tracks, const cv::Mat& image) {
  if (target_.image.empty() || !stats_.homography.ok) return;
  const Eigen::Matrix3d& H = stats_.homography.cHk;
  auto map = [&](const Eigen::Vector2d& kp) -> std::optional<Eigen::Vector2d> {
    auto r = camera_.lift(kp);
    if (!r) return std::nullopt;
    return camera_.projectUnbounded(H * *r);
  };
  const int half = options_.klt_window / 2;
  // Local affine map key → current at each point: least squares over its
  // tracked neighbours (captures parallax off the homography's plane), else the
  // derivative of the homography.
  const std::size_t nt = tracks.size();
  std::vector<cv::Point2f> kps(nt);
  for (std::size_t i = 0; i < nt; ++i)
    kps[i] = target_.features.keypoints[static_cast<std::size_t>(tracks[i].key_idx)].pt;
  const float r2 = 50.f * 50.f;
  std::vector<cv::Point2f> moved(nt);
  int n = 0;
  for (std::size_t i = 0; i < nt; ++i) {
    auto& t = tracks[i];
    const cv::Point2f kp = kps[i];
    Eigen::Matrix2f A;  // d cur / d key
    bool have = false;
    {
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
      int cnt = 0;
      for (std::size_t j = 0; j < nt; ++j) {
        const cv::Point2f dk = kps[j] - kp;
        if (dk.dot(dk) > r2) continue;
        const cv::Point2f dc = tracks[j].cur - t.cur;
        const Eigen::Vector3d a(dk.x, dk.y, 1.0);
        M += a * a.transpose();
        B.row(0) += a(0) * Eigen::RowVector2d(dc.x, dc.y);
        B.row(1) += a(1) * Eigen::RowVector2d(dc.x, dc.y);
        B.row(2) += Eigen::RowVector2d(dc.x, dc.y);
        ++cnt;
      }
      if (cnt >= 6 && std::abs(M.determinant()) > 1e-6 * std::pow(M.trace(), 3)) {
        const Eigen::Matrix<double, 3, 2> X = M.ldlt().solve(B);  // rows: d/dkx, d/dky, offset
        A << static_cast<float>(X(0, 0)), static_cast<float>(X(1, 0)),
             static_cast<float>(X(0, 1)), static_cast<float>(X(1, 1));
        have = std::abs(A.determinant()) > 1e-3f;
      }
    }
    if (!have) {
      const Eigen::Vector2d k(kp.x, kp.y);
      auto m0 = map(k), mx = map(k + Eigen::Vector2d(1, 0)), my = map(k + Eigen::Vector2d(0, 1));
      if (!m0 || !mx || !my) continue;
      A.col(0) = (*mx - *m0).cast<float>();
      A.col(1) = (*my - *m0).cast<float>();
      if (std::abs(A.determinant()) < 1e-3f) continue;
    }
    auto p = internal::alignPatch(target_.image, kp, A.inverse(), image, t.cur, half, 10,
                                  static_cast<float>(options_.anchor_max_shift));
    if (p && insideMask(*p)) {
      moved[i] = *p;
      ++n;
    } else {
      moved[i] = cv::Point2f(-1.f, -1.f);  // cannot be anchored: dropped
    }
  }
  std::vector<Track> kept;
  for (std::size_t i = 0; i < nt; ++i)
    if (moved[i].x >= 0.f) kept.push_back({tracks[i].key_idx, moved[i], tracks[i].inlier});
  tracks.swap(kept);
  stats_.anchored = n;
  frames_since_anchor_ = 0;
}

namespace {

// Keeps at most `n` tracks, spread by round robin over an 8×6 grid of the image.
template <typename T>
void capSpread(std::vector<T>& v, int n, int w, int h) {
  if (static_cast<int>(v.size()) <= n) return;
  std::vector<int> count(48, 0), rank(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(v[i].cur.x * 8 / w), 0, 7);
    const int cy = std::clamp(static_cast<int>(v[i].cur.y * 6 / h), 0, 5);
    rank[i] = count[cy * 8 + cx]++;
  }
  std::vector<int> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank[a] < rank[b]; });
  std::vector<T> out;
  for (int i = 0; i < n; ++i) out.push_back(v[static_cast<std::size_t>(order[i])]);
  v.swap(out);
}

}  // namespace

void FeatureCorrespondenceSource::guide(const Eigen::Matrix3d& cHk, const std::vector<bool>& key_mask) {
  if (!cHk.allFinite() || key_mask.size() != target_.features.keypoints.size()) return;
  guide_H_ = cHk;
  guide_mask_ = key_mask;
  has_guide_ = true;
}

void FeatureCorrespondenceSource::addGuided(const cv::Mat& image) {
  if (target_.image.empty() || options_.guide_max_points <= 0) return;
  const auto& kps = target_.features.keypoints;
  std::vector<char> have(kps.size(), 0);
  for (const auto& t : tracks_) have[static_cast<std::size_t>(t.key_idx)] = 1;
  auto map = [&](const Eigen::Vector2d& kp) -> std::optional<Eigen::Vector2d> {
    auto r = camera_.lift(kp);
    if (!r) return std::nullopt;
    return camera_.projectUnbounded(guide_H_ * *r);
  };
  // Candidates: flagged, untracked, predicted inside the mask; spread over the image.
  struct Candidate {
    int key_idx;
    cv::Point2f cur;
    Eigen::Matrix2f A;  // d cur / d key
  };
  std::vector<Candidate> cand;
  for (std::size_t i = 0; i < kps.size(); ++i) {
    if (!guide_mask_[i] || have[i] || !key_ray_ok_[i]) continue;
    const Eigen::Vector2d k(kps[i].pt.x, kps[i].pt.y);
    auto m0 = map(k), mx = map(k + Eigen::Vector2d(1, 0)), my = map(k + Eigen::Vector2d(0, 1));
    if (!m0 || !mx || !my) continue;
    const cv::Point2f p(static_cast<float>(m0->x()), static_cast<float>(m0->y()));
    if (!insideMask(p)) continue;
    Eigen::Matrix2f A;
    A.col(0) = (*mx - *m0).cast<float>();
    A.col(1) = (*my - *m0).cast<float>();
    if (std::abs(A.determinant()) < 1e-3f) continue;
    cand.push_back({static_cast<int>(i), p, A});
  }
  capSpread(cand, options_.guide_max_points, image.cols, image.rows);
  const int half = options_.klt_window / 2;
  int added = 0;
  for (const Candidate& c : cand) {
    auto p = internal::alignPatch(target_.image, kps[static_cast<std::size_t>(c.key_idx)].pt, c.A.inverse(), image,
                                  c.cur, half, 20, static_cast<float>(options_.guide_max_shift),
                                  static_cast<float>(options_.guide_min_ncc));
    if (!p || !insideMask(*p)) continue;
    tracks_.push_back({c.key_idx, *p, false});
    ++added;
  }
  stats_.guided = added;
}

void FeatureCorrespondenceSource::output(const std::vector<Track>& tracks,
                                         CorrespondenceResult& out) const {
  Correspondences& c = out.pairs;
  c = Correspondences{};
  out.tracked_px.clear();
  for (const auto& t : tracks) {
    out.tracked_px.push_back(t.cur);
    if (!t.inlier && !options_.output_all_tracked) continue;
    auto r = camera_.lift(Eigen::Vector2d(t.cur.x, t.cur.y));
    if (!r) continue;
    c.key_px.push_back(target_.features.keypoints[static_cast<std::size_t>(t.key_idx)].pt);
    c.cur_px.push_back(t.cur);
    c.key_rays.push_back(key_rays_[static_cast<std::size_t>(t.key_idx)]);
    c.cur_rays.push_back(r->normalized());
  }
}


CorrespondenceResult FeatureCorrespondenceSource::update(const cv::Mat& image) {
  CorrespondenceResult out;
  stats_ = FeatureTrackingStats{};
  if (!has_target_) {
    out.lost = true;
    out.reason = "no target";
    return out;
  }
  stats_.key_features = static_cast<int>(target_.features.keypoints.size());
  if (image.empty()) {
    out.lost = true;
    out.reason = "empty image (dropped frame)";
    return out;
  }
  if (image.type() != CV_8UC1 || image.cols != camera_.width() || image.rows != camera_.height())
    throw InputError("", "image", "FeatureCorrespondenceSource::update needs an 8-bit gray image of the camera's size");

  const cv::Size win(options_.klt_window, options_.klt_window);
  std::vector<cv::Mat> pyr;
  cv::buildOpticalFlowPyramid(image, pyr, win, options_.klt_levels);

  bool rematch = need_match_ || tracks_.empty() || prev_pyr_.empty();
  bool verified = false;
  if (!rematch) {
    // Frame-to-frame KLT.
    stats_.tracked_before = static_cast<int>(tracks_.size());
    std::vector<cv::Point2f> prev, next;
    prev.reserve(tracks_.size());
    for (const auto& t : tracks_) prev.push_back(t.cur);
    std::vector<uchar> st;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(prev_pyr_, pyr, prev, next, st, err, win, options_.klt_levels,
                             cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                              options_.klt_iterations, options_.klt_epsilon),
                             0, options_.klt_min_eigen);
    std::vector<Track> kept;
    kept.reserve(tracks_.size());
    for (std::size_t i = 0; i < tracks_.size(); ++i)
      if (st[i] && insideMask(next[i])) kept.push_back({tracks_[i].key_idx, next[i], true});
    stats_.klt_survivors = static_cast<int>(kept.size());
    const int n = verify(kept);
    verified = n >= 0;
    tracks_ = std::move(kept);
    rematch = !verified || n < options_.min_tracked ||
              n < options_.min_tracked_fraction * ref_count_;
    if (!rematch && options_.anchor_interval > 0 &&
        ++frames_since_anchor_ >= options_.anchor_interval)
      anchor(tracks_, image);
  }
  if (rematch) {
    std::vector<Track> fresh = matchFromScratch(image);
    // Merge: keep the tracked pairs, add the fresh ones of other key features.
    std::vector<char> have(target_.features.keypoints.size(), 0);
    for (const auto& t : tracks_) have[static_cast<std::size_t>(t.key_idx)] = 1;
    for (const auto& f : fresh)
      if (!have[static_cast<std::size_t>(f.key_idx)] && insideMask(f.cur)) tracks_.push_back(f);
    capSpread(tracks_, options_.max_tracked, image.cols, image.rows);
    const int n = verify(tracks_);
    verified = n >= 0;
    if (verified && options_.anchor_interval > 0) anchor(tracks_, image);
    out.reinitialized = true;
    ref_count_ = std::max(0, n);
    need_match_ = false;
  }
  if (verified && has_guide_) addGuided(image);
  has_guide_ = false;
  output(tracks_, out);
  out.verified = verified;
  stats_.verified = verified ? static_cast<int>(out.pairs.size()) : 0;
  if (!verified || static_cast<int>(out.pairs.size()) < options_.min_verified) {
    out.lost = true;
    out.reason = !verified ? "no homography: " + stats_.homography.reason
                           : "only " + std::to_string(out.pairs.size()) + " verified pairs";
    if (!verified) tracks_.clear();
    need_match_ = true;
  }
  prev_pyr_ = std::move(pyr);
  return out;
}

}  // namespace vmnav
