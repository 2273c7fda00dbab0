#include "vmnav/teach/key_image_selector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void KeyImageSelectorOptions::validate() const {
  internal::OptionErrors e("KeyImageSelectorOptions");
  e.require(min_surviving_fraction >= 0.0 && min_surviving_fraction <= 1.0, "min_surviving_fraction",
            min_surviving_fraction, "in [0, 1]");
  e.require(min_count >= 4, "min_count", min_count, ">= 4");
  e.require(border_margin >= 0.0 && std::isfinite(border_margin), "border_margin", border_margin, ">= 0 px");
  e.require(verify_interval >= 1, "verify_interval", verify_interval, ">= 1");
  e.require(min_spacing >= 0.0 && std::isfinite(min_spacing), "min_spacing", min_spacing, ">= 0 m");
  e.require(min_poor_count >= 4 && min_poor_count <= min_count, "min_poor_count", min_poor_count, "in [4, min_count]");
  e.nested("detector", detector);
  e.nested("matcher", matcher);
  e.nested("homography", homography);
  e.throwIfAny();
}

KeyImageSelector::KeyImageSelector(const CentralCamera& camera, CorrespondenceSource& source,
                                   const KeyImageSelectorOptions& options)
    : camera_(camera), source_(source), options_(options) {
  options_.validate();
  cv::Mat mask = camera_.fieldOfViewMask();
  if (mask.empty()) mask = cv::Mat(camera_.height(), camera_.width(), CV_8U, cv::Scalar(255));
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const int r = static_cast<int>(std::ceil(options_.border_margin));
  if (r > 0)
    cv::erode(padded, padded,
              cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  inner_mask_ = padded(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

int KeyImageSelector::surviving(const CorrespondenceResult& r) const {
  if (r.lost) return 0;
  int n = 0;
  for (const auto& p : r.tracked_px) {
    const int x = cvRound(p.x), y = cvRound(p.y);
    if (x >= 0 && y >= 0 && x < inner_mask_.cols && y < inner_mask_.rows && inner_mask_.at<uchar>(y, x))
      ++n;
  }
  return n;
}

int KeyImageSelector::verifyAgainstKey(const Frame& frame, int tracked, KeyFeatures* features) const {
  *features = detectFeatures(frame.image, camera_.fieldOfViewMask(), options_.detector);
  if (!options_.verify_by_matching) return tracked;
  const std::vector<cv::DMatch> m = matchFeatures(key_features_, *features, options_.matcher);
  std::vector<Eigen::Vector3d> cur, key;
  for (const auto& d : m) {
    const cv::Point2f kp = key_features_.keypoints[static_cast<std::size_t>(d.queryIdx)].pt;
    const cv::Point2f cp = features->keypoints[static_cast<std::size_t>(d.trainIdx)].pt;
    auto kr = camera_.lift(Eigen::Vector2d(kp.x, kp.y));
    auto cr = camera_.lift(Eigen::Vector2d(cp.x, cp.y));
    if (!kr || !cr) continue;
    key.push_back(kr->normalized());
    cur.push_back(cr->normalized());
  }
  if (cur.size() < 4) return 0;
  const RayHomographyResult h = estimateRayHomography(cur, key, options_.homography);
  return h.ok ? h.num_inliers : 0;
}

bool KeyImageSelector::tooClose(double path_length_m) const {
  return options_.min_spacing > 0.0 && std::isfinite(path_length_m) && std::isfinite(key_length_m_) &&
         path_length_m - key_length_m_ < options_.min_spacing;
}

KeyImageDecision KeyImageSelector::storeKey(const Frame& frame, double path_length_m, int verified,
                                            bool hypothesis2, KeyFeatures features) {
  KeyImageDecision d;
  d.store = true;
  d.path_length_m = path_length_m;
  key_length_m_ = path_length_m;
  d.image = frame.image;
  d.frame_index = frame.index;
  d.timestamp = frame.timestamp;
  d.verified_matches = verified;
  d.hypothesis2 = hypothesis2;
  key_features_ = features.keypoints.empty()
                      ? detectFeatures(frame.image, camera_.fieldOfViewMask(), options_.detector)
                      : std::move(features);
  d.features = key_features_;
  key_frame_ = frame;
  has_key_ = true;
  ++count_;
  source_.setTarget(TrackingTarget{count_ - 1, frame.image, key_features_});
  history_.clear();
  verified_.reset();
  poor_history_.clear();
  poor_verified_.reset();
  since_verify_ = 0;
  reference_ = -1;
  return d;
}

std::optional<KeyImageSelector::Candidate> KeyImageSelector::newestVerifying(std::deque<Candidate>& frames,
                                                                            int count) const {
  for (auto& c : frames) {
    if (tooClose(c.path_length_m)) break;  // newest first: the older ones are closer still
    if (c.matched < 0) c.matched = verifyAgainstKey(c.frame, c.verified, &c.features);
    if (c.matched >= count) return c;
  }
  return std::nullopt;
}

std::optional<KeyImageSelector::Candidate> KeyImageSelector::strictCandidate() {
  // The newest good frame since the last verified one that passes verification,
  // else the last verified frame; never one closer to the last key image than
  // min_spacing.
  if (auto c = newestVerifying(history_, options_.min_count)) return c;
  if (verified_ && !tooClose(verified_->path_length_m)) return verified_;
  return std::nullopt;
}

KeyImageDecision KeyImageSelector::storePoor(const Frame& current) {
  // A poor scene: the newest frame that keeps min_poor_count verified
  // correspondences, else the best that could be found (the current frame is
  // never too close).
  std::optional<Candidate> chosen = newestVerifying(poor_history_, options_.min_poor_count);
  if (!chosen && poor_verified_ && !tooClose(poor_verified_->path_length_m)) chosen = poor_verified_;
  if (!chosen) {
    Candidate best{current, last_length_m_, status_.verified, -1, {}};
    best.matched = verifyAgainstKey(current, status_.verified, &best.features);
    for (const auto* frames : {&history_, &poor_history_})
      for (const auto& c : *frames)
        if (!tooClose(c.path_length_m) && c.matched > best.matched) best = c;
    chosen = best;
  }
  return store(*chosen, current);
}

KeyImageDecision KeyImageSelector::store(Candidate& chosen, const Frame& current) {
  const bool ok = chosen.matched >= options_.min_count;
  KeyImageDecision d = storeKey(chosen.frame, chosen.path_length_m, std::max(0, chosen.matched), ok,
                                std::move(chosen.features));
  last_is_key_ = chosen.frame.index == current.index;
  // Re-synchronize the source on the current frame.
  if (!last_is_key_) track(current);
  return d;
}

bool KeyImageSelector::track(const Frame& frame) {
  const CorrespondenceResult r = source_.update(frame.image);
  const int s = surviving(r);
  status_.verified = r.verified && !r.lost ? static_cast<int>(r.pairs.size()) : 0;
  status_.surviving = s;
  status_.lost = r.lost;
  if (reference_ < 0) reference_ = s;
  status_.reference = reference_;
  const auto good = [&](int count) {
    return !r.lost && status_.verified >= count && s >= count && s >= options_.min_surviving_fraction * reference_;
  };
  // Hypothesis 2 holds (min_count), or, in a poor scene, the frame still tracks
  // with min_poor_count: it joins the history of its kind.
  const bool strict = good(options_.min_count);
  if (!strict && !good(options_.min_poor_count)) return false;
  const int count = strict ? options_.min_count : options_.min_poor_count;
  std::deque<Candidate>& frames = strict ? history_ : poor_history_;
  std::optional<Candidate>& verified = strict ? verified_ : poor_verified_;
  Candidate c{frame, last_length_m_, status_.verified, -1, {}};
  if (++since_verify_ >= options_.verify_interval) {
    since_verify_ = 0;
    c.matched = verifyAgainstKey(frame, status_.verified, &c.features);
    status_.matched = c.matched;
    if (c.matched < count) return false;  // not good after all
    verified = c;
    frames.clear();
    return strict;
  }
  frames.push_front(std::move(c));
  if (!strict && frames.size() > kMaxPoorHistory) frames.pop_back();
  return strict;
}

KeyImageDecision KeyImageSelector::process(const Frame& frame, double path_length_m) {
  KeyImageDecision none;
  if (frame.image.empty()) return none;
  if (frame.image.type() != CV_8UC1 || frame.image.cols != camera_.width() ||
      frame.image.rows != camera_.height())
    throw InputError("", "frame.image", "KeyImageSelector needs 8-bit gray frames of the camera's size");
  last_frame_ = Frame{frame.index, frame.timestamp, frame.image.clone()};
  last_length_m_ = path_length_m;
  status_ = KeyImageSelectorStatus{};
  if (!has_key_) {
    KeyImageDecision d = storeKey(last_frame_, path_length_m, 0, true, KeyFeatures{});
    last_is_key_ = true;
    return d;
  }
  last_is_key_ = false;
  const std::size_t poor_before = poor_history_.size();
  const int poor_index = poor_verified_ ? poor_verified_->frame.index : -1;
  // Hypothesis 2 still holds, or the last key image is too close for another.
  if (track(last_frame_) || tooClose(path_length_m)) return none;
  if (std::optional<Candidate> c = strictCandidate()) return store(*c, last_frame_);
  // A poor scene: go on while the frame still tracks with min_poor_count.
  const bool poor_good = poor_history_.size() > poor_before ||
                         (poor_verified_ && poor_verified_->frame.index != poor_index);
  status_.poor_scene = true;
  if (poor_good) return none;
  return storePoor(last_frame_);
}

KeyImageDecision KeyImageSelector::storeLastFrame() {
  if (!has_key_ || last_is_key_ || last_frame_.image.empty() || tooClose(last_length_m_))
    return KeyImageDecision{};
  KeyFeatures f;
  const int v = verifyAgainstKey(last_frame_, status_.verified, &f);
  KeyImageDecision d =
      storeKey(last_frame_, last_length_m_, std::max(0, v), v >= options_.min_count, std::move(f));
  last_is_key_ = true;
  return d;
}

std::vector<KeyImageDecision> KeyImageSelector::finish() {
  std::vector<KeyImageDecision> out;
  if (!has_key_ || last_is_key_ || last_frame_.image.empty()) return out;
  KeyFeatures f;
  int v = verifyAgainstKey(last_frame_, status_.verified, &f);
  if (v < options_.min_count) {
    // The end of the path is too far from the last key image: first store the
    // newest frame in between that still verifies, then the end.
    std::optional<Candidate> mid;
    for (auto& c : history_) {
      if (c.frame.index == last_frame_.index) continue;
      if (tooClose(c.path_length_m)) break;
      if (c.matched < 0) c.matched = verifyAgainstKey(c.frame, c.verified, &c.features);
      if (c.matched >= options_.min_count) {
        mid = c;
        break;
      }
    }
    if (!mid && verified_ && verified_->frame.index != last_frame_.index && !tooClose(verified_->path_length_m))
      mid = verified_;
    if (mid) {
      out.push_back(storeKey(mid->frame, mid->path_length_m, mid->matched, mid->matched >= options_.min_count,
                             std::move(mid->features)));
      v = verifyAgainstKey(last_frame_, 0, &f);
    }
  }
  out.push_back(storeKey(last_frame_, last_length_m_, std::max(0, v), v >= options_.min_count, std::move(f)));
  last_is_key_ = true;
  return out;
}

}  // namespace vmnav
