#include "vmnav/navigate/goal_acceptance.h"

#include <algorithm>
#include <cmath>

#include "core/option_errors_internal.h"

#include "vmnav/geometry/floor_motion.h"

namespace vmnav {

std::vector<bool> floorFeatureMask(const KeyImage& key, const CameraRig& rig, double min_depression) {
  std::vector<bool> mask(key.features.keypoints.size(), false);
  Eigen::Vector2d p;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const cv::Point2f& kp = key.features.keypoints[i].pt;
    const auto ray = rig.camera.lift(Eigen::Vector2d(kp.x, kp.y));
    mask[i] = ray && floorPoint(*ray, rig.rMc, min_depression, p);
  }
  return mask;
}

std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const std::vector<bool>& mask) {
  std::vector<cv::Point2f> px;
  for (std::size_t i = 0; i < mask.size() && i < key.features.keypoints.size(); ++i)
    if (mask[i]) px.push_back(key.features.keypoints[i].pt);
  return px;
}

std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const CameraRig& rig, double min_depression) {
  return floorFeaturePoints(key, floorFeatureMask(key, rig, min_depression));
}

FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, double min_depression,
                             const PatchSearchOptions& search, FloorMotionOptions registration) {
  return floorShiftFromKey(key_image, key_floor_px, view, rig, rig.rMc, min_depression, search, registration);
}

FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, const vpHomogeneousMatrix& key_rMc,
                             double min_depression, const PatchSearchOptions& search,
                             FloorMotionOptions registration) {
  FloorShift r;
  r.candidates = static_cast<int>(key_floor_px.size());
  if (key_floor_px.empty()) return r;
  const std::vector<std::optional<cv::Point2f>> found = searchPatches(key_image, view, key_floor_px, search);
  std::vector<double> shifts;
  std::vector<Eigen::Vector3d> key_rays, view_rays;
  std::vector<Eigen::Vector2d> key_points, view_points;  // on the floor, key and view robot frames (m)
  Eigen::Vector2d p_key, p_view;
  for (std::size_t i = 0; i < key_floor_px.size(); ++i) {
    if (!found[i]) continue;
    const auto key_ray = rig.camera.lift(Eigen::Vector2d(key_floor_px[i].x, key_floor_px[i].y));
    const auto view_ray = rig.camera.lift(Eigen::Vector2d(found[i]->x, found[i]->y));
    if (key_ray && view_ray && floorPoint(*key_ray, key_rMc, min_depression, p_key) &&
        floorPoint(*view_ray, rig.rMc, min_depression, p_view)) {
      shifts.push_back((p_view - p_key).norm());
      key_rays.push_back(*key_ray);
      view_rays.push_back(*view_ray);
      key_points.push_back(p_key);
      view_points.push_back(p_view);
    }
  }
  r.found = static_cast<int>(shifts.size());
  if (shifts.empty()) return r;
  registration.min_depression = min_depression;
  r.motion = estimateFloorMotion(key_rays, view_rays, key_rMc, rig.rMc, registration);
  if (r.motion.num_inliers >= 2) {
    const double c = std::cos(r.motion.state.theta), s = std::sin(r.motion.state.theta);
    const Eigen::Vector2d t(r.motion.state.s, r.motion.state.y);
    std::vector<double> residuals;
    for (std::size_t i = 0; i < key_points.size(); ++i) {
      const Eigen::Vector2d& q = view_points[i];
      residuals.push_back((key_points[i] - (t + Eigen::Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y()))).norm());
    }
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    r.residual_median_m = residuals[residuals.size() / 2];
  }
  std::nth_element(shifts.begin(), shifts.begin() + shifts.size() / 2, shifts.end());
  r.median_m = shifts[shifts.size() / 2];
  return r;
}

void GoalAcceptanceOptions::validate() const {
  internal::OptionErrors e("goal acceptance options");
  e.require(std::isfinite(lateral_tolerance) && lateral_tolerance > 0, "lateral_tolerance", lateral_tolerance,
            "> 0 m");
  e.require(std::isfinite(longitudinal_tolerance) && longitudinal_tolerance > 0, "longitudinal_tolerance",
            longitudinal_tolerance, "> 0 m");
  e.require(std::isfinite(max_image_shift) && max_image_shift >= 0, "max_image_shift", max_image_shift,
            ">= 0 px, 0: off");
  e.require(std::isfinite(max_floor_shift) && max_floor_shift >= 0, "max_floor_shift", max_floor_shift,
            ">= 0 m, 0: off");
  e.require(min_floor_patches >= 1, "min_floor_patches", min_floor_patches, ">= 1");
  e.require(std::isfinite(max_floor_uncertainty) && max_floor_uncertainty > 0 && max_floor_uncertainty <= 1,
            "max_floor_uncertainty", max_floor_uncertainty, "in (0, 1]");
  e.require(std::isfinite(max_repeat_scatter) && max_repeat_scatter > 0 && max_repeat_scatter <= 1,
            "max_repeat_scatter", max_repeat_scatter, "in (0, 1]");
  e.nested("repeated", repeated);
  e.require(retries >= 0, "retries", retries, ">= 0");
  e.require(std::isfinite(retreat_distance) && retreat_distance > 0 && retreat_distance <= 2, "retreat_distance",
            retreat_distance, "in (0, 2] m");
  e.require(std::isfinite(retreat_convergence_distance) && retreat_convergence_distance > 0,
            "retreat_convergence_distance", retreat_convergence_distance, "> 0 m");
  e.throwIfAny();
  patches.validate();
}

GoalAcceptance::GoalAcceptance(const CameraRig& rig, const GoalAcceptanceOptions& options,
                               double floor_min_depression, const FloorMotionOptions& registration)
    : GoalAcceptance(rig, options, floor_min_depression, registration, rig.rMc) {}

GoalAcceptance::GoalAcceptance(const CameraRig& rig, const GoalAcceptanceOptions& options,
                               double floor_min_depression, const FloorMotionOptions& registration,
                               const vpHomogeneousMatrix& key_rMc)
    : rig_(rig),
      key_rig_(rig),
      options_(options),
      floor_min_depression_(floor_min_depression),
      registration_(registration) {
  key_rig_.rMc = key_rMc;
  options_.validate();
  repeated_ = RepeatedEstimates(options_.repeated);
}

void GoalAcceptance::setGoal(const KeyImage* goal, const std::vector<bool>& floor_mask) {
  // The estimates on the goal stay through a relocalization onto it: carried by
  // odometry, they still say where the robot is (RepeatedEstimates::at() drops
  // those taken too far away).
  if (goal != goal_) repeated_.clear();
  goal_ = goal;
  floor_shift_ = -1.0;
  goal_floor_px_.clear();
  if (!goal || !options_.enabled || options_.max_floor_shift <= 0) return;
  goal_floor_px_ = floor_mask.size() == goal->features.keypoints.size()
                       ? floorFeaturePoints(*goal, floor_mask)
                       : floorFeaturePoints(*goal, key_rig_, floor_min_depression_);
}

void GoalAcceptance::observe(const Correspondences& pairs, const cv::Mat& view) {
  view_ = view;
  std::vector<double> shifts;
  Eigen::Vector2d p;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (!floorPoint(pairs.key_rays[i], key_rig_.rMc, floor_min_depression_, p))
      shifts.push_back(std::hypot(pairs.cur_px[i].x - pairs.key_px[i].x, pairs.cur_px[i].y - pairs.key_px[i].y));
  off_floor_pairs_ = static_cast<int>(shifts.size());
  off_floor_shift_ = 0.0;
  if (!shifts.empty()) {
    std::nth_element(shifts.begin(), shifts.begin() + shifts.size() / 2, shifts.end());
    off_floor_shift_ = shifts[shifts.size() / 2];
  }
}

std::string toString(CheckOutcome outcome) {
  switch (outcome) {
    case CheckOutcome::kOff: return "off";
    case CheckOutcome::kAgrees: return "agrees";
    case CheckOutcome::kDisagrees: return "disagrees";
    case CheckOutcome::kDeferred: return "deferred";
  }
  return "off";
}

std::string GoalVerdict::decidedBy() const {
  if (floor == CheckOutcome::kDisagrees) return "floor_check";
  if (image == CheckOutcome::kDisagrees) return "image_check";
  if (repeat == CheckOutcome::kDisagrees) return "repeat_check";
  if (unmeasured) return "unmeasured";
  if (!within) return "estimate";
  if (floor == CheckOutcome::kAgrees) return "floor_check";
  if (repeat == CheckOutcome::kAgrees) return "repeat_check";
  if (floor == CheckOutcome::kDeferred) return "floor_check_deferred";
  return "estimate";
}

GoalVerdict GoalAcceptance::check(const PlanarState& state, const Odometry& odometry) {
  GoalVerdict v;
  floor_found_ = -1;
  floor_shift_ = -1.0;
  if (!options_.enabled) {
    v.accepted = true;
    v.within = true;
    last_ = v;
    return v;
  }
  v.within = std::abs(state.s) <= options_.longitudinal_tolerance && std::abs(state.y) <= options_.lateral_tolerance;
  if (options_.max_image_shift > 0) {
    const Eigen::Vector3d centres(key_rig_.rMc[0][3] - rig_.rMc[0][3], key_rig_.rMc[1][3] - rig_.rMc[1][3],
                                  key_rig_.rMc[2][3] - rig_.rMc[2][3]);
    if (centres.norm() > 1e-9) {
      // Another camera centre took the key image (mixed cameras, docs/design.md
      // §2.11): on the goal its pixels and the view's differ by the parallax of
      // the two centres, not by zero; the check cannot measure: defer.
      v.image = CheckOutcome::kDeferred;
      v.deferred = "image check: the key image was taken from another camera centre (" +
                   formatValue(centres.norm()) + " m away)";
    } else if (off_floor_pairs_ < 8) {
      // Too few pairs off the floor to judge (docs/design.md §2.10.6): defer.
      v.image = CheckOutcome::kDeferred;
      v.deferred = "image check: " + std::to_string(off_floor_pairs_) + " pairs off the floor (fewer than 8)";
    } else {
      v.image = off_floor_shift_ <= options_.max_image_shift ? CheckOutcome::kAgrees : CheckOutcome::kDisagrees;
    }
  }
  // Always checked: its registration corrects an estimate locked on a wrong prediction.
  v.floor = floorCheck(v);
  // The floor check measured: it decides with the estimate. Otherwise the
  // estimates measured again and again stand in for it (docs/design.md
  // §2.10.18): their median replaces the single estimate, and without them the
  // goal pose is not measured.
  if (v.floor != CheckOutcome::kAgrees && v.floor != CheckOutcome::kDisagrees) {
    v.repeat = repeatCheck(v, odometry);
    if (v.repeat == CheckOutcome::kAgrees || v.repeat == CheckOutcome::kDisagrees)
      v.within = v.repeat == CheckOutcome::kAgrees;
    v.unmeasured = v.repeat == CheckOutcome::kDeferred;
    v.wait = v.unmeasured && v.repeated.count < options_.repeated.min_count;
  }
  v.accepted = v.within && !v.unmeasured && v.image != CheckOutcome::kDisagrees &&
               v.floor != CheckOutcome::kDisagrees && v.repeat != CheckOutcome::kDisagrees;
  last_ = v;
  return v;
}

CheckOutcome GoalAcceptance::repeatCheck(GoalVerdict& verdict, const Odometry& odometry) const {
  if (options_.repeated.count <= 0) return CheckOutcome::kOff;
  auto defer = [&verdict](const std::string& why) {
    verdict.deferred += (verdict.deferred.empty() ? "" : "; ") + ("repeat check: " + why);
    return CheckOutcome::kDeferred;
  };
  verdict.repeated = repeated_.at(odometry);
  const RepeatedEstimate& r = verdict.repeated;
  if (r.count < options_.repeated.min_count)
    return defer(std::to_string(r.count) + " estimates of measured range within " +
                 formatValue(options_.repeated.max_travel) + " m (fewer than " +
                 std::to_string(options_.repeated.min_count) + ")");
  // Scattered wider than the tolerances allow, the estimates cannot tell the
  // goal pose from one at the tolerance: no measurement.
  if (r.scatter_s > options_.max_repeat_scatter * options_.longitudinal_tolerance ||
      r.scatter_y > options_.max_repeat_scatter * options_.lateral_tolerance)
    return defer(std::to_string(r.count) + " estimates of measured range scatter +-" + formatValue(r.scatter_s) +
                 " m in s, +-" + formatValue(r.scatter_y) + " m in y");
  const bool within = std::abs(r.median.s) <= options_.longitudinal_tolerance &&
                      std::abs(r.median.y) <= options_.lateral_tolerance;
  return within ? CheckOutcome::kAgrees : CheckOutcome::kDisagrees;
}

CheckOutcome GoalAcceptance::floorCheck(GoalVerdict& verdict) {
  floor_found_ = 0;
  if (options_.max_floor_shift <= 0) return CheckOutcome::kOff;
  // Measure or defer (docs/design.md §2.10.6): every condition below is the
  // measurement's own quality, not a property of a world.
  auto defer = [&verdict](const std::string& why) {
    verdict.deferred += (verdict.deferred.empty() ? "" : "; ") + ("floor check: " + why);
    return CheckOutcome::kDeferred;
  };
  const int n = static_cast<int>(goal_floor_px_.size());
  const std::string min_patches = std::to_string(options_.min_floor_patches);
  if (!goal_ || view_.empty()) return defer("no view");
  if (n < options_.min_floor_patches)
    return defer("the goal key image has " + std::to_string(n) + " floor features (fewer than " + min_patches + ")");
  const FloorShift shift = floorShiftFromKey(goal_->image, goal_floor_px_, view_, rig_, key_rig_.rMc,
                                             floor_min_depression_, options_.patches, registration_);
  floor_found_ = shift.found;
  floor_shift_ = shift.median_m;
  const std::string found = std::to_string(shift.found) + " of " + std::to_string(n) + " floor patches found";
  // Too few patches found (a grain-free floor, a floor out of view): no measurement.
  if (shift.found < options_.min_floor_patches) return defer(found + " (fewer than " + min_patches + ")");
  // The found patches do not move as one floor at the calibrated height (wrong
  // matches, points off the floor, a floor elsewhere): no measurement either.
  if (!shift.motion.ok)
    return defer(found + ", they do not register as one floor motion (" + shift.motion.reason + ")");
  // A measurement whose own noise is a good part of the tolerance cannot tell
  // the goal pose from one off it: a registration too uncertain, or found points
  // that scatter about the registered motion (the median shift would read that
  // much at the registered pose itself: a grain-free floor's patches found a
  // little off, a glossy floor's reflections).
  const double noise = options_.max_floor_uncertainty * options_.max_floor_shift;
  const double sigma = std::max(shift.motion.std_s, shift.motion.std_y);
  if (shift.motion.std_s < 0 || sigma > noise)
    return defer(found + ", registration too uncertain (+-" + formatValue(sigma) + " m)");
  if (shift.residual_median_m > noise)
    return defer(found + ", they scatter " + formatValue(shift.residual_median_m) +
                 " m (median) about the registered floor motion");
  if (shift.median_m <= options_.max_floor_shift) return CheckOutcome::kAgrees;
  // Measured and disagrees: the estimates were locked on a wrong prediction (the
  // guided floor points follow it); the state measured without one replaces them.
  verdict.registered = true;
  verdict.registration = shift.motion.state;
  return CheckOutcome::kDisagrees;
}

std::string GoalAcceptance::describe(const PlanarState& state) const {
  std::string off = "s = " + formatValue(state.s) + " m, y = " + formatValue(state.y) +
                    " m, image shift off the floor " + formatValue(off_floor_shift_) + " px";
  if (!goal_floor_px_.empty() && options_.max_floor_shift > 0 && floor_found_ >= 0)
    off += ", floor patches found " + std::to_string(floor_found_) + " of " + std::to_string(goal_floor_px_.size()) +
           (floor_shift_ >= 0 ? ", moved " + formatValue(floor_shift_) + " m" : std::string());
  if (last_.repeated.count > 0)
    off += ", " + std::to_string(last_.repeated.count) + " estimates of measured range: median s = " +
           formatValue(last_.repeated.median.s) + " m, y = " + formatValue(last_.repeated.median.y) +
           " m, scatter +-" + formatValue(last_.repeated.scatter_s) + " / " +
           formatValue(last_.repeated.scatter_y) + " m";
  if (!last_.deferred.empty())
    off += (last_.unmeasured ? "; the goal pose is not measured: " : "; deferred to the estimate: ") +
           last_.deferred;
  return off;
}

}  // namespace vmnav
