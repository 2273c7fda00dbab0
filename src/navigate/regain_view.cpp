#include "vmnav/navigate/regain_view.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

namespace vmnav {

void RegainViewOptions::validate() const {
  internal::OptionErrors e("regain view options");
  e.require(std::isfinite(max_goal_distance) && max_goal_distance > 0, "max_goal_distance", max_goal_distance,
            "> 0 m");
  e.require(std::isfinite(back_off_distance) && back_off_distance >= 0 && back_off_distance <= 1,
            "back_off_distance", back_off_distance, "in [0, 1] m, 0: no back-off");
  e.require(std::isfinite(speed) && speed > 0 && speed <= 0.2, "speed", speed, "in (0, 0.2] m/s");
  e.require(std::isfinite(scan_angle) && scan_angle >= 0 && scan_angle <= 1.0, "scan_angle", scan_angle,
            "in [0, 1] rad, 0: no scan");
  e.require(std::isfinite(scan_rate) && scan_rate > 0 && scan_rate <= 0.6, "scan_rate", scan_rate,
            "in (0, 0.6] rad/s");
  e.require(std::isfinite(heading_gain) && heading_gain >= 0, "heading_gain", heading_gain, ">= 0 1/s");
  e.require(max_attempts >= 1, "max_attempts", max_attempts, ">= 1");
  e.require(!enabled || back_off_distance > 0 || scan_angle > 0, "back_off_distance", back_off_distance,
            "> 0 m, or scan_angle > 0, when enabled: a manoeuvre must move");
  e.throwIfAny();
}

std::string toString(RegainStage stage) {
  switch (stage) {
    case RegainStage::kIdle: return "idle";
    case RegainStage::kBackOff: return "backing off";
    case RegainStage::kScanLeft: return "scanning left";
    case RegainStage::kScanRight: return "scanning right";
    case RegainStage::kScanBack: return "scanning back";
    case RegainStage::kReturn: return "returning";
    case RegainStage::kFailed: return "failed";
  }
  return "idle";
}

RegainView::RegainView(const RegainViewOptions& options) : options_(options) { options_.validate(); }

bool RegainView::mayStart(const PlanarState* predicted) const {
  if (!options_.enabled || attempts_ >= options_.max_attempts) return false;
  return !predicted || (std::isfinite(predicted->s) && std::isfinite(predicted->y) &&
                        std::abs(predicted->s) <= options_.max_goal_distance &&
                        std::abs(predicted->y) <= options_.max_goal_distance);
}

void RegainView::start(const PlanarState* predicted, const Odometry& odometry) {
  start_ = odometry;
  reckoning_.clear();
  if (predicted) reckoning_.measured(*predicted, odometry, odometry.timestamp);
  backed_off_ = 0.0;
  scanned_ = 0.0;
  ++attempts_;
  stage_ = next(RegainStage::kIdle);
}

RegainStage RegainView::next(RegainStage s) const {
  const bool back = options_.back_off_distance > 0, scan = options_.scan_angle > 0;
  switch (s) {
    case RegainStage::kIdle:
      if (back) return RegainStage::kBackOff;
      [[fallthrough]];
    case RegainStage::kBackOff:
      if (scan) return RegainStage::kScanLeft;
      return back ? RegainStage::kReturn : RegainStage::kFailed;
    case RegainStage::kScanLeft: return RegainStage::kScanRight;
    case RegainStage::kScanRight: return RegainStage::kScanBack;
    case RegainStage::kScanBack: return back ? RegainStage::kReturn : RegainStage::kFailed;
    case RegainStage::kReturn:
    case RegainStage::kFailed: return RegainStage::kFailed;
  }
  return RegainStage::kFailed;
}

VelocityCommand RegainView::step(const Odometry& odometry) {
  if (!active()) return {0.0, 0.0};
  reckoning_.propagate(odometry);
  // The motion since the start in the start robot frame: along its heading, and
  // the heading offset (rad).
  const PlanarPose d = between(start_.oPr, odometry.oPr);
  const double along = d.x, yaw = d.yaw;
  backed_off_ = std::max(backed_off_, -along);
  scanned_ = std::max(scanned_, std::abs(yaw));
  const double rate = options_.scan_rate;
  const double hold = std::clamp(-options_.heading_gain * yaw, -rate, rate);
  for (int guard = 0; guard < 8 && active(); ++guard) {
    switch (stage_) {
      case RegainStage::kBackOff:
        if (along > -options_.back_off_distance) return {-options_.speed, hold};
        break;
      case RegainStage::kScanLeft:
        if (yaw < options_.scan_angle) return {0.0, rate};
        break;
      case RegainStage::kScanRight:
        if (yaw > -options_.scan_angle) return {0.0, -rate};
        break;
      case RegainStage::kScanBack:
        if (yaw < 0.0) return {0.0, rate};
        break;
      case RegainStage::kReturn:
        if (along < 0.0) return {options_.speed, hold};
        break;
      case RegainStage::kIdle:
      case RegainStage::kFailed: break;
    }
    stage_ = next(stage_);
  }
  return {0.0, 0.0};
}

std::string RegainView::describe() const {
  return "backed off " + formatValue(backed_off_) + " m, scanned +-" + formatValue(scanned_) + " rad";
}

}  // namespace vmnav
