#include "vmnav/teach/key_image_selector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace vmnav {

void KeyImageSelectorOptions::validate() const {
  detector.validate();
  matcher.validate();
  homography.validate();
  std::string msg;
  auto bad = [&msg](const char* field, double v, const char* req) {
    msg += (msg.empty() ? "" : "; ") + std::string(field) + " = " + formatValue(v) + " (" + req + ")";
  };
  if (!(min_surviving_fraction >= 0.0 && min_surviving_fraction <= 1.0))
    bad("min_surviving_fraction", min_surviving_fraction, "must be in [0, 1]");
  if (min_count < 4) bad("min_count", min_count, "must be >= 4");
  if (!(border_margin >= 0.0 && std::isfinite(border_margin)))
    bad("border_margin", border_margin, "must be >= 0 px");
  if (verify_interval < 1) bad("verify_interval", verify_interval, "must be >= 1");
  if (!msg.empty()) throw InputError("KeyImageSelectorOptions: " + msg);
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

KeyImageDecision KeyImageSelector::storeKey(const Frame& frame, int verified, bool hypothesis2,
                                            KeyFeatures features) {
  KeyImageDecision d;
  d.store = true;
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
  since_verify_ = 0;
  reference_ = -1;
  return d;
}

KeyImageDecision KeyImageSelector::chooseAndStore(const Frame& current) {
  // The newest good frame since the last verified one that passes verification,
  // else the last verified frame, else the best that could be found.
  std::optional<Candidate> chosen;
  for (auto& c : history_) {
    if (c.matched < 0) c.matched = verifyAgainstKey(c.frame, c.verified, &c.features);
    if (c.matched >= options_.min_count) {
      chosen = c;
      break;
    }
  }
  if (!chosen && verified_) chosen = verified_;
  if (!chosen) {
    // Nothing passes: keep the best remembered frame (or the current one).
    Candidate best;
    best.frame = current;
    best.matched = verifyAgainstKey(current, status_.verified, &best.features);
    for (auto& c : history_)
      if (c.matched > best.matched) best = c;
    chosen = best;
  }
  const bool ok = chosen->matched >= options_.min_count;
  KeyImageDecision d = storeKey(chosen->frame, std::max(0, chosen->matched), ok,
                                std::move(chosen->features));
  last_is_key_ = chosen->frame.index == current.index;
  // Re-synchronize the source on the current frame.
  if (!last_is_key_) track(current);
  return d;
}

void KeyImageSelector::track(const Frame& frame) {
  const CorrespondenceResult r = source_.update(frame.image);
  const int s = surviving(r);
  status_.verified = r.verified && !r.lost ? static_cast<int>(r.pairs.size()) : 0;
  status_.surviving = s;
  status_.lost = r.lost;
  if (reference_ < 0) reference_ = s;
  status_.reference = reference_;
  const bool good = !r.lost && status_.verified >= options_.min_count && s >= options_.min_count &&
                    s >= options_.min_surviving_fraction * reference_;
  if (!good) return;
  Candidate c{frame, status_.verified, -1, {}};
  if (++since_verify_ >= options_.verify_interval) {
    since_verify_ = 0;
    c.matched = verifyAgainstKey(frame, status_.verified, &c.features);
    status_.matched = c.matched;
    if (c.matched < options_.min_count) return;  // not good after all
    verified_ = c;
    history_.clear();
    return;
  }
  history_.push_front(std::move(c));
}

KeyImageDecision KeyImageSelector::process(const Frame& frame) {
  KeyImageDecision none;
  if (frame.image.empty()) return none;
  if (frame.image.type() != CV_8UC1 || frame.image.cols != camera_.width() ||
      frame.image.rows != camera_.height())
    throw InputError("", "frame.image", "KeyImageSelector needs 8-bit gray frames of the camera's size");
  last_frame_ = Frame{frame.index, frame.timestamp, frame.image.clone()};
  status_ = KeyImageSelectorStatus{};
  if (!has_key_) {
    KeyImageDecision d = storeKey(last_frame_, 0, true, KeyFeatures{});
    last_is_key_ = true;
    return d;
  }
  last_is_key_ = false;
  const std::size_t before = history_.size();
  const bool had_verified = verified_.has_value();
  const int verified_index = verified_ ? verified_->frame.index : -1;
  track(last_frame_);
  // The frame was accepted when it joined the history or became the verified one.
  const bool accepted = history_.size() > before ||
                        (verified_ && (!had_verified || verified_->frame.index != verified_index));
  if (accepted) return none;
  return chooseAndStore(last_frame_);
}

KeyImageDecision KeyImageSelector::storeLastFrame() {
  if (!has_key_ || last_is_key_ || last_frame_.image.empty()) return KeyImageDecision{};
  KeyFeatures f;
  const int v = verifyAgainstKey(last_frame_, status_.verified, &f);
  KeyImageDecision d = storeKey(last_frame_, std::max(0, v), v >= options_.min_count, std::move(f));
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
      if (c.matched < 0) c.matched = verifyAgainstKey(c.frame, c.verified, &c.features);
      if (c.matched >= options_.min_count) {
        mid = c;
        break;
      }
    }
    if (!mid && verified_ && verified_->frame.index != last_frame_.index) mid = verified_;
    if (mid) {
      out.push_back(storeKey(mid->frame, mid->matched, true, std::move(mid->features)));
      v = verifyAgainstKey(last_frame_, 0, &f);
    }
  }
  out.push_back(storeKey(last_frame_, std::max(0, v), v >= options_.min_count, std::move(f)));
  last_is_key_ = true;
  return out;
}

}  // namespace vmnav
