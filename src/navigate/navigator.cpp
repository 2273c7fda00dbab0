#include "vmnav/navigate/navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>

#include "vmnav/core/error.h"
#include "vmnav/geometry/floor_motion.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/navigate/goal_view_check.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/navigate/rejected_estimates.h"

namespace vmnav {

namespace {

/// The state relative to the circle of curvature `c` (1/m, left positive) that
/// ends at the key pose tangent to its axis: s = minus the arc length to the key,
/// y = signed distance to the circle (left positive), theta = heading error to
/// its tangent. `c` = 0: the state itself (the straight line through the key).
PlanarState relativeToArc(const PlanarState& st, double c) {
  if (c == 0.0) return st;
  const double R = 1.0 / std::abs(c), sgn = c > 0 ? 1.0 : -1.0;
  const double cx = 0.0, cy = sgn * R;  // centre in the key frame
  const double dx = st.s - cx, dy = st.y - cy;
  const double d = std::hypot(dx, dy);
  if (d < 1e-6) return st;  // at the centre: no closest point
  const double alpha = std::atan2(dy, dx);
  const double psi = alpha + sgn * M_PI / 2;  // tangent heading, travelling towards the key
  const double key_alpha = -sgn * M_PI / 2;   // the key on the circle
  const double remaining = R * std::remainder(sgn * (key_alpha - alpha), 2 * M_PI);
  PlanarState out;
  out.s = -remaining;
  out.y = sgn * (R - d);
  out.theta = std::remainder(st.theta - psi, 2 * M_PI);
  return out;
}
VelocityCommand stopCommand() { return {0.0, 0.0}; }

double wrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

/// Pose `p` (x, y, yaw) moved by `d` expressed in its own frame.
Eigen::Vector3d compose(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  const double c = std::cos(p.z()), s = std::sin(p.z());
  return {p.x() + c * d.x() - s * d.y(), p.y() + s * d.x() + c * d.y(), wrapPi(p.z() + d.z())};
}

/// The inverse of a planar pose.
Eigen::Vector3d inversePose(const Eigen::Vector3d& p) {
  const double c = std::cos(p.z()), s = std::sin(p.z());
  return {-c * p.x() - s * p.y(), s * p.x() - c * p.y(), wrapPi(-p.z())};
}
}  // namespace

ControllerKind parseControllerKind(const std::string& text, const std::string& option) {
  if (text == "chained") return ControllerKind::kChainedForm;
  if (text == "bearing") return ControllerKind::kBearing;
  throw InputError(option, "", "expected 'chained' or 'bearing', got '" + text + "'");
}

std::string toString(ControllerKind kind) { return kind == ControllerKind::kBearing ? "bearing" : "chained"; }

std::string toString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return "none";
    case StopReason::kGoalReached: return "goal_reached";
    case StopReason::kLost: return "lost";
    case StopReason::kTimeout: return "timeout";
    case StopReason::kUnreachableGoal: return "unreachable_goal";
    case StopReason::kNotLocalized: return "not_localized";
    case StopReason::kEndOfStream: return "end_of_stream";
    case StopReason::kGoalMissed: return "goal_missed";
    case StopReason::kBlocked: return "blocked";
  }
  return "none";
}

std::string toString(NavigationPhase phase) {
  switch (phase) {
    case NavigationPhase::kLocalizing: return "localizing";
    case NavigationPhase::kFollowing: return "following";
    case NavigationPhase::kRelocalizing: return "relocalizing";
    case NavigationPhase::kGoalReached: return "goal_reached";
    case NavigationPhase::kFailed: return "failed";
  }
  return "failed";
}

KeyStateEstimatorOptions NavigatorOptions::estimatorOptions() const {
  KeyStateEstimatorOptions eo;
  eo.homography.seed = homography.seed;
  eo.min_inliers = min_correspondences;
  eo.prefer_floor_plane = prefer_floor_plane;
  eo.floor_min_depression = floor_min_depression;
  eo.floor_max_tilt = floor_max_tilt;
  eo.nominal_dk = nominal_dk;
  eo.floor_motion = false;  // on the goal only: Navigator::setTarget()
  return eo;
}

void NavigatorOptions::validate() const {
  std::vector<std::string> bad;
  auto check = [&bad](bool ok, const std::string& field, double v, const std::string& rule) {
    if (!ok) bad.push_back("field '" + field + "' " + rule + ", got " + formatValue(v));
  };
  check(min_correspondences >= 4, "min_correspondences", min_correspondences, "must be >= 4");
  check(std::isfinite(switch_distance) && switch_distance >= 0 && switch_distance < 2, "switch_distance",
        switch_distance, "must be in [0, 2) m");
  check(std::isfinite(final_heading_tolerance) && final_heading_tolerance >= 0 && final_heading_tolerance < 0.5,
        "final_heading_tolerance", final_heading_tolerance, "must be in [0, 0.5) rad");
  check(std::isfinite(align_gain) && align_gain > 0, "align_gain", align_gain, "must be > 0 1/s");
  check(std::isfinite(align_min_omega) && align_min_omega >= 0 && align_min_omega <= control.max_omega,
        "align_min_omega", align_min_omega, "must be in [0, control.max_omega] rad/s");
  check(std::isfinite(align_timeout) && align_timeout >= 0, "align_timeout", align_timeout, "must be >= 0 s");
  check(std::isfinite(goal_lateral_tolerance) && goal_lateral_tolerance > 0, "goal_lateral_tolerance",
        goal_lateral_tolerance, "must be > 0 m");
  check(std::isfinite(goal_longitudinal_tolerance) && goal_longitudinal_tolerance >= control.stop_tolerance,
        "goal_longitudinal_tolerance", goal_longitudinal_tolerance,
        "must be >= control.stop_tolerance (" + formatValue(control.stop_tolerance) + " m)");
  check(goal_retries >= 0, "goal_retries", goal_retries, "must be >= 0");
  check(std::isfinite(blocked_time) && blocked_time >= 0, "blocked_time", blocked_time, "must be >= 0 s");
  check(std::isfinite(blocked_min_commanded) && blocked_min_commanded > 0, "blocked_min_commanded",
        blocked_min_commanded, "must be > 0 m");
  check(blocked_max_seen_fraction >= 0 && blocked_max_seen_fraction < 1, "blocked_max_seen_fraction",
        blocked_max_seen_fraction, "must be in [0, 1)");
  check(std::isfinite(final_convergence_distance) && final_convergence_distance >= 0, "final_convergence_distance",
        final_convergence_distance, "must be >= 0 m (0: control.convergence_distance)");
  check(std::isfinite(goal_max_image_shift) && goal_max_image_shift >= 0, "goal_max_image_shift",
        goal_max_image_shift, "must be >= 0 px");
  check(std::isfinite(retreat_distance) && retreat_distance > 0 && retreat_distance <= 2, "retreat_distance",
        retreat_distance, "must be in (0, 2] m");
  check(std::isfinite(retreat_convergence_distance) && retreat_convergence_distance > 0,
        "retreat_convergence_distance", retreat_convergence_distance, "must be > 0 m");
  check(std::isfinite(max_dead_reckoning) && max_dead_reckoning >= 0, "max_dead_reckoning", max_dead_reckoning,
        "must be >= 0 m");
  check(std::isfinite(min_progress_fraction) && min_progress_fraction >= 0 && min_progress_fraction <= 1,
        "min_progress_fraction", min_progress_fraction, "must be in [0, 1]");
  check(std::isfinite(goal_max_floor_shift) && goal_max_floor_shift >= 0, "goal_max_floor_shift",
        goal_max_floor_shift, "must be >= 0 m (0: off)");
  check(goal_min_floor_patches >= 1, "goal_min_floor_patches", goal_min_floor_patches, "must be >= 1");
  check(std::isfinite(goal_jump_base) && goal_jump_base > 0, "goal_jump_base", goal_jump_base, "must be > 0 m");
  check(std::isfinite(goal_jump_slope) && goal_jump_slope >= 0, "goal_jump_slope", goal_jump_slope, "must be >= 0");
  check(gate_override_frames >= 1, "gate_override_frames", gate_override_frames, "must be >= 1");
  check(std::isfinite(max_override_offset) && max_override_offset > 0, "max_override_offset", max_override_offset,
        "must be > 0 m");
  check(std::isfinite(max_prediction_gap) && max_prediction_gap > 0, "max_prediction_gap", max_prediction_gap,
        "must be > 0 m");
  check(std::isfinite(max_prediction_heading_gap) && max_prediction_heading_gap > 0, "max_prediction_heading_gap",
        max_prediction_heading_gap, "must be > 0 rad");
  check(std::isfinite(hold_time) && hold_time >= 0, "hold_time", hold_time, "must be >= 0 s");
  check(std::isfinite(lost_timeout) && lost_timeout > 0, "lost_timeout", lost_timeout, "must be > 0 s");
  check(std::isfinite(relocalize_timeout) && relocalize_timeout > 0, "relocalize_timeout", relocalize_timeout,
        "must be > 0 s");
  check(max_relocalizations >= 0, "max_relocalizations", max_relocalizations, "must be >= 0");
  check(std::isfinite(mission_timeout) && mission_timeout > 0, "mission_timeout", mission_timeout,
        "must be > 0 s");
  check(std::isfinite(nominal_dk) && nominal_dk > 0, "nominal_dk", nominal_dk, "must be > 0 m");
  check(std::isfinite(bearing.gain) && bearing.gain > 0, "bearing.gain", bearing.gain, "must be > 0");
  if (!bad.empty()) {
    std::ostringstream os;
    for (std::size_t i = 0; i < bad.size(); ++i) os << (i ? "; " : "") << bad[i];
    throw InputError("navigator options", "", os.str());
  }
  control.validate();
  homography.validate();
  localizer.validate();
  route_start.validate();
  goal_patches.validate();
}

struct Navigator::Impl {
  std::unique_ptr<CorrespondenceSource> source;
  std::unique_ptr<Localizer> localizer;
  ChainedFormController controller;
  ChainedFormController retreat_controller;  // law (4) backwards, tighter L
  KeyStateEstimator estimator;
  PlanarState last_state;
  bool has_last_state = false;
  bool aligning = false;      // stopped on the goal, turning in place
  double align_start = 0.0;   // (s)
  bool retreating = false;    // backing up along the taught path for a new approach of the goal
  std::vector<bool> floor_mask;  // key features of the target on the floor (guided matching)
  // Median image displacement (px) of this frame's pairs off the floor, and how
  // many there were: an independent check that the view matches the goal.
  double off_floor_shift = 0.0;
  int off_floor_pairs = 0;
  bool guide_floor = false;
  // The goal check on floor patches: the goal key image's floor features, the
  // last measured view, and the check's last figures (for the messages).
  std::vector<cv::Point2f> goal_floor_px;
  cv::Mat view;
  double floor_view_shift = -1.0;  // median (m), -1: not checked
  int floor_view_found = -1;  // floor patches found by the last goal check; -1: not checked
  bool floor_view_registered = false;  // the failed check registered the floor: floor_view_state
  PlanarState floor_view_state;
  Odometry odometry;          // of the frame being processed
  int goal_attempts = 0;      // retreats started so far
  // The estimates rejected since the last accepted one, grouped by their offset
  // from the reference state (the prediction carried by odometry, else the last
  // estimate).
  RejectedEstimates rejected;
  // Dead reckoning between visual estimates: the robot's pose in the target key
  // frame, propagated with wheel odometry.
  bool have_pred = false;
  Eigen::Vector3d pred = Eigen::Vector3d::Zero();  // (s, y, theta)
  Odometry pred_odo;
  double curvature = 0.0;    // of the taught arc into the target (1/m), 0: straight line
  double pred_travel = 0.0;  // m driven since the last visual estimate
  double pred_time = 0.0;    // (s) time of the last visual estimate
  /// Dead reckoning may go on: a prediction, not driven too far on. (Its age is
  /// bounded where step() drops it after lost_timeout, which also covers a robot
  /// without odometry, whose distance never grows.)
  bool canDeadReckon(const NavigatorOptions& o) const { return have_pred && pred_travel < o.max_dead_reckoning; }
  /// The prediction as a state.
  PlanarState predicted() const { return {pred.x(), pred.y(), pred.z()}; }
  // Blocked-robot check: distance commanded so far (m), and the visual estimates
  // of the last blocked_time seconds with the commanded distance at each.
  struct MotionSample {
    double time, commanded;
    int key;
    PlanarState state;
  };
  std::deque<MotionSample> motion;
  double commanded = 0.0;    // signed sum of V dt (m)
  double commanded_v = 0.0;  // speed of the previous command (m/s)
  double median_bearing = 0.0;  // rad, current minus key azimuth about z_r
  bool bearing_ok = false;
  Impl(const ChainedFormControllerOptions& c, double retreat_l, const CameraRig& rig,
       const KeyStateEstimatorOptions& e)
      : controller(c), retreat_controller(withConvergence(c, retreat_l)), estimator(rig, e) {}
  static ChainedFormControllerOptions withConvergence(ChainedFormControllerOptions c, double l) {
    c.convergence_distance = l;
    return c;
  }
};

Navigator::Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options)
    : memory_(memory), rig_(rig), options_(options) {
  options_.validate();
  if (memory_.empty()) throw InputError("memory", "", "the visual memory holds no key image");
  impl_ = std::make_unique<Impl>(options_.control, options_.retreat_convergence_distance, rig_,
                                 options_.estimatorOptions());
  impl_->source = makeCorrespondenceSource(options_.tracker, rig_.camera, options_.homography.seed,
                                            /*all_tracked=*/options_.prefer_floor_plane);
  impl_->localizer = std::make_unique<Localizer>(memory_, options_.localizer);
  RejectedEstimatesOptions gates;
  gates.override_frames = options_.gate_override_frames;
  gates.max_override_offset = options_.max_override_offset;
  impl_->rejected = RejectedEstimates(gates);
}

Navigator::~Navigator() = default;

void Navigator::setGoal(int goal_key_id) {
  if (!memory_.hasKeyImage(goal_key_id))
    throw InputError("--goal", "", "no key image with id " + std::to_string(goal_key_id) + " in the memory");
  goal_ = goal_key_id;
}

bool Navigator::finished() const {
  return phase_ == NavigationPhase::kGoalReached || phase_ == NavigationPhase::kFailed;
}

void Navigator::stopWith(StopReason reason, NavigationStepReport& report, const std::string& event) {
  stop_reason_ = reason;
  phase_ = reason == StopReason::kGoalReached ? NavigationPhase::kGoalReached : NavigationPhase::kFailed;
  report.phase = phase_;
  report.command = stopCommand();
  report.event = event;
  last_command_ = stopCommand();
}

void Navigator::setTarget(int route_position) {
  route_pos_ = route_position;
  const KeyImage& key = memory_.keyImage(route_.steps[route_pos_].key_id);
  TrackingTarget target;
  target.key_id = key.id;
  target.image = key.image;
  target.features = key.features;
  impl_->source->setTarget(target);
  impl_->estimator.reset();
  const bool final_target = route_pos_ + 1 >= route_.size();
  const bool floor_on_goal = options_.floor_motion_on_goal && options_.prefer_floor_plane && final_target;
  impl_->estimator.setFloorMotion(floor_on_goal);
  const double route_l = options_.control.convergence_distance;
  impl_->controller.setConvergenceDistance(final_target && options_.final_convergence_distance > 0
                                               ? std::min(options_.final_convergence_distance, route_l)
                                               : route_l);
  // The goal key image's features on the floor, searched where the floor's
  // homography for the predicted motion puts them (descriptors rarely match the
  // floor seen at a grazing angle); the same features are the patches of the
  // goal check on the floor.
  const bool guide = floor_on_goal && options_.tracker == TrackerKind::kFeatures;
  const bool check = final_target && options_.goal_max_floor_shift > 0;
  const std::vector<bool> on_floor = guide || check ? floorFeatureMask(key, rig_, options_.floor_min_depression)
                                                    : std::vector<bool>(key.features.keypoints.size(), false);
  impl_->floor_mask = guide ? on_floor : std::vector<bool>(on_floor.size(), false);
  impl_->guide_floor = std::find(impl_->floor_mask.begin(), impl_->floor_mask.end(), true) != impl_->floor_mask.end();
  impl_->goal_floor_px = check ? floorFeaturePoints(key, on_floor) : std::vector<cv::Point2f>{};
  impl_->floor_view_shift = -1.0;
  impl_->has_last_state = false;
  impl_->rejected.clear();
  target_odometric_distance_ = route_pos_ == 0 ? 0.0 : key.odo_from_previous.head<2>().norm();
  impl_->curvature = 0.0;
  if (options_.follow_taught_curvature && linkedToPrevious(route_pos_)) {
    const double turn = key.odo_from_previous.z();
    const double chord = key.odo_from_previous.head<2>().norm();
    if (std::abs(turn) >= options_.min_turn && chord > 0.05)
      impl_->curvature = 2.0 * std::sin(turn / 2.0) / chord;
  }
}

double Navigator::tooEarlyTravel(const Odometry& odometry) const {
  if (options_.min_progress_fraction <= 0 || !linkedToPrevious(route_pos_)) return -1.0;
  const double travelled = std::hypot(odometry.x - target_odometry_start_.x, odometry.y - target_odometry_start_.y);
  return travelled < options_.min_progress_fraction * target_odometric_distance_ ? travelled : -1.0;
}

bool Navigator::linkedToPrevious(int route_position) const {
  if (route_position <= 0 || route_position >= route_.size()) return false;
  const RouteStep& prev = route_.steps[route_position - 1];
  const RouteStep& cur = route_.steps[route_position];
  return prev.path_id == cur.path_id && prev.index + 1 == cur.index;
}

double Navigator::switchDistance() const {
  return target_odometric_distance_ > 0 ? std::min(options_.switch_distance, 0.5 * target_odometric_distance_)
                                        : options_.switch_distance;
}

bool Navigator::withinGoalTolerance(const PlanarState& state, bool check_image) {
  Impl& im = *impl_;
  im.floor_view_registered = false;
  im.floor_view_found = -1;
  im.floor_view_shift = -1.0;
  const bool within = std::abs(state.s) <= options_.goal_longitudinal_tolerance &&
                      std::abs(state.y) <= options_.goal_lateral_tolerance;
  if (!check_image) return within;
  const bool image_agrees = options_.goal_max_image_shift <= 0 || im.off_floor_pairs < 8 ||
                            im.off_floor_shift <= options_.goal_max_image_shift;
  // Always checked: its registration corrects an estimate locked on a wrong prediction.
  const bool floor_agrees = floorViewAgrees();
  return within && image_agrees && floor_agrees;
}

bool Navigator::floorViewAgrees() {
  Impl& im = *impl_;
  im.floor_view_found = 0;  // checked (withinGoalTolerance reset the rest)
  const int n = static_cast<int>(im.goal_floor_px.size());
  if (options_.goal_max_floor_shift <= 0 || n < options_.goal_min_floor_patches || im.view.empty()) return true;
  const KeyImage& key = memory_.keyImage(route_.steps[route_pos_].key_id);
  const FloorShift shift = floorShiftFromKey(key.image, im.goal_floor_px, im.view, rig_,
                                             options_.floor_min_depression, options_.goal_patches,
                                             options_.estimatorOptions().floor);
  im.floor_view_found = shift.found;
  im.floor_view_shift = shift.median_m;
  const bool agrees = 2 * shift.found >= n && shift.median_m <= options_.goal_max_floor_shift;
  if (!agrees && shift.motion.ok) {
    // The estimates were locked on a wrong prediction (the guided floor points
    // follow it): restart the prediction from the state measured without one.
    im.pred = {shift.motion.state.s, shift.motion.state.y, shift.motion.state.theta};
    im.have_pred = true;
    im.pred_travel = 0.0;
    im.last_state = shift.motion.state;
    im.has_last_state = true;
    im.rejected.clear();
    im.floor_view_state = shift.motion.state;
    im.floor_view_registered = true;
  }
  return agrees;
}

void Navigator::retryOrMiss(const PlanarState& estimate, NavigationStepReport& report) {
  Impl& im = *impl_;
  // The state registered by the failed floor check replaces the estimate.
  const PlanarState state = im.floor_view_registered ? im.floor_view_state : estimate;
  std::string off = "s = " + formatValue(state.s) + " m, y = " + formatValue(state.y) +
                    " m, image shift off the floor " + formatValue(im.off_floor_shift) + " px";
  if (!im.goal_floor_px.empty() && options_.goal_max_floor_shift > 0 && im.floor_view_found >= 0)
    off += ", floor patches found " + std::to_string(im.floor_view_found) + " of " +
           std::to_string(im.goal_floor_px.size()) +
           (im.floor_view_shift >= 0 ? ", moved " + formatValue(im.floor_view_shift) + " m" : std::string());
  if (im.goal_attempts >= options_.goal_retries) {
    stopWith(StopReason::kGoalMissed, report,
             "stopped on the goal key image outside the goal tolerances after " +
                 std::to_string(im.goal_attempts) + " retries (" + off + ")");
    return;
  }
  ++im.goal_attempts;
  im.aligning = false;
  im.retreating = true;
  im.controller.reset();
  im.retreat_controller.reset();
  report.command = stopCommand();
  last_command_ = report.command;
  report.event = "goal missed (" + off + "): backing up " + formatValue(options_.retreat_distance) +
                 " m for approach " + std::to_string(im.goal_attempts + 1);
}

void Navigator::checkBlocked(NavigationStepReport& report, double dt) {
  Impl& im = *impl_;
  if (options_.blocked_time <= 0) return;
  im.commanded += im.commanded_v * dt;  // signed: the previous command acted during dt
  const double t = report.timestamp;
  while (!im.motion.empty() && t - im.motion.front().time > 2 * options_.blocked_time) im.motion.pop_front();
  if (!report.estimate_ok) return;
  im.motion.push_back({t, im.commanded, report.target_key, report.state});
  // The newest estimate at least blocked_time old, on the same target.
  std::size_t ref = im.motion.size();
  for (std::size_t i = 0; i < im.motion.size() && t - im.motion[i].time >= options_.blocked_time; ++i)
    if (im.motion[i].key == report.target_key) ref = i;
  if (ref == im.motion.size()) return;
  const double commanded = std::abs(im.commanded - im.motion[ref].commanded);  // net: a retreat and approach cancel
  if (commanded < options_.blocked_min_commanded) return;
  // The view stayed put over the whole window: every estimate since `ref` (on
  // this target) within the bound of this one. One wrong estimate at one end of
  // the window must not pass for a robot that did not move.
  double seen = 0.0;
  for (std::size_t i = ref; i < im.motion.size(); ++i) {
    const Impl::MotionSample& m = im.motion[i];
    if (m.key == report.target_key)
      seen = std::max(seen, std::hypot(report.state.s - m.state.s, report.state.y - m.state.y));
  }
  if (seen < options_.blocked_max_seen_fraction * commanded)
    stopWith(StopReason::kBlocked, report,
             "blocked: commanded " + formatValue(commanded) + " m in " + formatValue(t - im.motion[ref].time) +
                 " s, the view of key image " + std::to_string(report.target_key) + " moved " + formatValue(seen) +
                 " m (an obstacle, wheels slipping?)");
}

void Navigator::onGoalStop(const PlanarState& state, double timestamp, NavigationStepReport& report) {
  Impl& im = *impl_;
  // Without an in-place turn the decision is taken now. Otherwise it waits for
  // the turn, even when this estimate is outside the tolerances: before the turn
  // the heading error rotates and shifts the view, so the goal check on the
  // floor, which measures the translation without the estimate (and corrects an
  // estimate locked off the truth), can only run after it.
  if (options_.final_heading_tolerance <= 0 && !withinGoalTolerance(state, true)) {
    retryOrMiss(state, report);
    return;
  }
  im.aligning = true;
  im.align_start = timestamp;
  alignStep(true, timestamp, report);
}

void Navigator::alignStep(bool measured, double timestamp, NavigationStepReport& report) {
  Impl& im = *impl_;
  report.target_key = route_.steps[route_pos_].key_id;
  report.route_position = route_pos_;
  // The heading error from this frame's estimate, else predicted with odometry
  // (to keep turning); the goal is declared on a visual estimate only.
  const bool known = measured || im.have_pred;
  const double theta = measured ? report.state.theta : im.pred.z();
  if (measured && (options_.final_heading_tolerance <= 0 || std::abs(theta) <= options_.final_heading_tolerance)) {
    // The camera is not on the rotation axis: the turn moved it a little.
    if (!withinGoalTolerance(report.state, true)) {
      retryOrMiss(report.state, report);
      return;
    }
    stopWith(StopReason::kGoalReached, report, "goal key image reached");
    return;
  }
  if (timestamp - im.align_start > options_.align_timeout) {
    if (measured && withinGoalTolerance(report.state, true)) {
      stopWith(StopReason::kGoalReached, report,
               "goal key image reached; heading alignment timed out at " + formatValue(theta) + " rad");
    } else {
      stopWith(StopReason::kGoalMissed, report,
               "heading alignment on the goal timed out " +
                   std::string(measured ? "at " + formatValue(theta) + " rad" : "without a visual estimate"));
    }
    return;
  }
  if (!known || !std::isfinite(theta) || options_.final_heading_tolerance <= 0) {
    report.command = stopCommand();  // wait for a visual estimate
    if (report.event.empty()) report.event = "on the goal: waiting for a visual estimate";
    last_command_ = report.command;
    return;
  }
  const double rate = std::clamp(options_.align_gain * std::abs(theta), options_.align_min_omega,
                                 options_.control.max_omega);
  report.command = {0.0, theta > 0 ? -rate : rate};
  if (report.event.empty()) report.event = "aligning heading on the goal";
  last_command_ = report.command;
  last_estimate_time_ = timestamp;
}

bool Navigator::localizeAndPlan(const cv::Mat& image, NavigationStepReport& report) {
  const LocalizationResult loc = impl_->localizer->localize(image);
  if (!loc.found) {
    report.event = "localization: no key image found";
    return false;
  }
  RouteStart start = chooseRouteStart(memory_, loc, goal_, options_.route_start);
  if (!start.route.found) {
    stopWith(StopReason::kUnreachableGoal, report,
             "no route from key image " + std::to_string(loc.key_id) + " to goal " + std::to_string(goal_) +
                 ": " + start.route.reason);
    return false;
  }
  route_ = std::move(start.route);
  impl_->have_pred = false;
  impl_->aligning = false;
  impl_->retreating = false;
  std::ostringstream os;
  os << "localized at key image " << loc.key_id << " (score " << loc.score << ")";
  if (start.changed)
    os << ", route from key image " << start.key_id << " (" << start.alternatives + 1
       << " near-equal candidates, the cheapest route)";
  os << ", route of " << route_.size() << " key images";
  report.event = os.str();
  report.route_planned = true;
  setTarget(0);
  impl_->controller.reset();
  return true;
}

bool Navigator::measure(const cv::Mat& image, NavigationStepReport& report) {
  const KeyImage& key = memory_.keyImage(route_.steps[route_pos_].key_id);
  CorrespondenceResult corr = impl_->source->update(image);
  report.target_key = key.id;
  report.route_position = route_pos_;
  report.correspondences = static_cast<int>(corr.pairs.size());
  impl_->bearing_ok = false;
  impl_->view = image;
  if (route_pos_ + 1 >= route_.size()) {  // used by the goal checks only
    std::vector<double> shifts;
    Eigen::Vector2d p;
    for (std::size_t i = 0; i < corr.pairs.size(); ++i)
      if (!floorPoint(corr.pairs.key_rays[i], rig_.rMc, options_.floor_min_depression, p))
        shifts.push_back(std::hypot(corr.pairs.cur_px[i].x - corr.pairs.key_px[i].x,
                                    corr.pairs.cur_px[i].y - corr.pairs.key_px[i].y));
    impl_->off_floor_pairs = static_cast<int>(shifts.size());
    impl_->off_floor_shift = 0.0;
    if (!shifts.empty()) {
      std::nth_element(shifts.begin(), shifts.begin() + shifts.size() / 2, shifts.end());
      impl_->off_floor_shift = shifts[shifts.size() / 2];
    }
  }
  if (corr.lost || static_cast<int>(corr.pairs.size()) < options_.min_correspondences) return false;

  const PlanarState prior = impl_->predicted();
  const KeyStateEstimate est = impl_->estimator.estimate(corr.pairs, key.dk, key.dk_estimated,
                                                         static_cast<std::uint64_t>(report.frame_index),
                                                         impl_->have_pred ? &prior : nullptr, key.nk);
  if (!est.ok) return false;
  // A rejected estimate counts towards overriding the gates only with the others
  // of its family: those whose offset from the reference state agrees with its
  // own. A wrong plane or decomposition is rarely consistent from frame to frame,
  // a genuine change of the state (or a drifted prediction) is, even when wrong
  // estimates come in between.
  const bool final_target = route_pos_ + 1 >= route_.size();
  const double jump = final_target && impl_->have_pred
                          ? std::min(options_.max_state_jump,
                                     options_.goal_jump_base + options_.goal_jump_slope * std::abs(impl_->pred.x()))
                          : options_.max_state_jump;
  auto close = [&](const PlanarState& a, const PlanarState& b) {
    return statesAgree(a, b, jump, options_.max_heading_jump);
  };
  auto reject = [&](const PlanarState& ref, const char* why) {
    // A family that puts the robot on the target before the wheels could have
    // got there is a consistent wrong plane, not a genuine change: it never
    // overrides the gates.
    const bool too_early = est.state.s > -switchDistance() && tooEarlyTravel(impl_->odometry) >= 0;
    if (impl_->rejected.add(est.state, ref, jump, options_.max_heading_jump, !too_early)) return false;
    report.event += std::string(report.event.empty() ? "" : "; ") + "estimate rejected (" + why + ")";
    return true;
  };
  // Gate: between two frames (1/30 s) the state changes by millimetres; a jump
  // from the last estimate, carried by the odometry since, means a wrong plane or
  // a bad decomposition.
  if (impl_->has_last_state) {
    const PlanarState ref = impl_->have_pred ? impl_->predicted() : impl_->last_state;
    if (!close(est.state, ref) && reject(ref, "jump")) return false;
  }
  // Gate on a new target: the first estimates must agree with the state predicted
  // from the previous target and the taught odometry (a wrong plane or scale
  // would otherwise pass the target, or several, in one frame).
  if (!impl_->has_last_state && impl_->have_pred && options_.controller == ControllerKind::kChainedForm) {
    const bool off = std::abs(est.state.s - impl_->pred.x()) > options_.max_prediction_gap ||
                     std::abs(est.state.y - impl_->pred.y()) > options_.max_prediction_gap ||
                     std::abs(std::remainder(est.state.theta - impl_->pred.z(), 2 * M_PI)) >
                         options_.max_prediction_heading_gap;
    if (off && reject(impl_->predicted(), "disagrees with the odometric prediction")) return false;
  }
  impl_->rejected.clear();
  impl_->last_state = est.state;
  impl_->has_last_state = true;
  report.inliers = est.inliers;
  for (std::size_t i : est.inlier_indices) {
    report.cur_points.push_back(corr.pairs.cur_px[i]);
    report.key_points.push_back(corr.pairs.key_px[i]);
  }
  impl_->median_bearing = est.median_bearing;
  impl_->bearing_ok = true;
  report.state = est.state;
  report.estimate_ok = true;
  report.floor_plane = est.floor_plane;
  return true;
}

VelocityCommand Navigator::bearingCommand(const NavigationStepReport& report, const Odometry& odometry,
                                          bool final_target, bool& reached) {
  // Longitudinal progress from odometry since the target was set (as teach-and-repeat systems do).
  const double travelled =
      std::hypot(odometry.x - target_odometry_start_.x, odometry.y - target_odometry_start_.y);
  const double remaining = target_odometric_distance_ - travelled;
  reached = remaining <= (final_target ? options_.control.stop_tolerance : switchDistance());
  PlanarState pseudo;
  pseudo.s = -std::max(remaining, 0.0);
  ControlOutput out = impl_->controller.compute(pseudo, final_target, report.frame_index > 0 ? 1.0 / 30 : 0.0);
  VelocityCommand cmd = out.command;
  cmd.omega = impl_->bearing_ok ? options_.bearing.gain * impl_->median_bearing : 0.0;
  cmd.omega = std::clamp(cmd.omega, -options_.control.max_omega, options_.control.max_omega);
  if (final_target && reached) cmd = stopCommand();
  return cmd;
}

void Navigator::guideOnFloor() {
  const Impl& im = *impl_;
  vpHomogeneousMatrix rkMrc;
  rkMrc.buildFrom(vpTranslationVector(im.pred.x(), im.pred.y(), 0.0),
                  vpRotationMatrix(vpRxyzVector(0.0, 0.0, im.pred.z())));
  const vpRotationMatrix R = rig_.rMc.getRotationMatrix();
  const Eigen::Vector3d n_k(-R[2][0], -R[2][1], -R[2][2]);  // the floor's normal (down) in the key camera frame
  impl_->source->guide(homographyFromMotion(rkMrc, rig_.rMc, n_k, rig_.rMc[2][3]), im.floor_mask);
}

ControlOutput Navigator::approachCommand(const PlanarState& state, bool final_target, double dt) {
  Impl& im = *impl_;
  // A retreat from the goal and the approach after it follow the straight line
  // through the goal pose, along its optical axis: the goal key image stays in
  // view (backing along a taught turn would turn away from it).
  const double c = final_target && im.goal_attempts > 0 ? 0.0 : im.curvature;
  PlanarState rel = relativeToArc(state, c);
  if (final_target && im.retreating) {
    rel.s += options_.retreat_distance;  // relative to the pose retreat_distance before the goal
    return im.retreat_controller.computeReverse(rel, dt, c);
  }
  return im.controller.compute(rel, final_target, dt, c);
}

NavigationStepReport Navigator::step(const Frame& frame, const Odometry& odometry) {
  const auto t0 = std::chrono::steady_clock::now();
  NavigationStepReport report;
  report.frame_index = frame.index;
  report.timestamp = frame.timestamp;
  if (start_time_ < 0) start_time_ = frame.timestamp;
  const double dt = std::clamp(frame.timestamp - last_time_, 0.0, 0.5);
  last_time_ = frame.timestamp;
  auto finish = [&]() {
    report.phase = phase_;
    if (impl_->guide_floor && impl_->have_pred && !finished()) guideOnFloor();
    if (!std::isfinite(report.command.v) || !std::isfinite(report.command.omega)) report.command = stopCommand();
    if (!finished()) checkBlocked(report, dt);
    impl_->commanded_v = report.command.v;
    report.frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return report;
  };

  if (finished()) {
    report.command = stopCommand();
    return finish();
  }
  if (goal_ < 0) throw InputError("navigator", "goal", "setGoal() was not called");
  if (frame.timestamp - start_time_ > options_.mission_timeout) {
    stopWith(StopReason::kTimeout, report, "mission timeout");
    return finish();
  }
  report.dropped_frame = frame.image.empty();

  if (phase_ == NavigationPhase::kLocalizing || phase_ == NavigationPhase::kRelocalizing) {
    report.command = stopCommand();
    if (lost_since_ < 0) lost_since_ = frame.timestamp;
    if (!report.dropped_frame && localizeAndPlan(frame.image, report)) {
      if (phase_ == NavigationPhase::kRelocalizing) report.event = "replanned: " + report.event;
      phase_ = NavigationPhase::kFollowing;
      lost_since_ = -1;
      last_estimate_time_ = frame.timestamp;
      target_odometry_start_ = odometry;
    } else if (finished()) {
      return finish();
    } else if (frame.timestamp - lost_since_ > options_.relocalize_timeout) {
      stopWith(phase_ == NavigationPhase::kLocalizing ? StopReason::kNotLocalized : StopReason::kLost, report,
               "no key image found for " + formatValue(options_.relocalize_timeout) + " s");
      return finish();
    } else {
      return finish();
    }
  }

  // Following.
  if (report.dropped_frame) {
    const bool hold = frame.timestamp - last_estimate_time_ <= options_.hold_time;
    report.command = hold ? last_command_ : stopCommand();
    report.target_key = route_.steps[route_pos_].key_id;
    report.route_position = route_pos_;
    return finish();
  }

  impl_->odometry = odometry;
  bool ok = measure(frame.image, report);
  Impl& im = *impl_;
  auto updatePrediction = [&]() {
    if (ok) {
      im.pred = {report.state.s, report.state.y, report.state.theta};
      im.pred_odo = odometry;
      im.have_pred = true;
      im.pred_travel = 0.0;
      im.pred_time = frame.timestamp;
    } else if (im.have_pred) {
      const Eigen::Vector3d d = odometryDelta(im.pred_odo, odometry);
      im.pred = compose(im.pred, d);
      im.pred_odo = odometry;
      im.pred_travel += d.head<2>().norm();
    }
  };
  updatePrediction();
  // Dead reckoning bridges short gaps only (DESIGN §2.5: lost longer than a
  // timeout -> stop): without a visual estimate for lost_timeout, the prediction
  // is dropped and the lost timer counts from the last visual estimate.
  if (!ok && im.have_pred && frame.timestamp - im.pred_time > options_.lost_timeout) {
    im.have_pred = false;
    last_estimate_time_ = std::min(last_estimate_time_, im.pred_time);
  }
  if (im.aligning) {
    alignStep(ok, frame.timestamp, report);
    return finish();
  }
  // Advance the target while the current one is reached (or passed).
  const bool chained = options_.controller == ControllerKind::kChainedForm;
  for (int guard = 0; guard < 4; ++guard) {
    const bool final_target = route_pos_ + 1 >= route_.size();
    if (final_target) break;
    bool reached = false;
    if (chained) {
      const double sd = switchDistance();
      const bool dead_reckoning = !ok && im.canDeadReckon(options_);
      reached = (ok && report.state.s > -sd) || (dead_reckoning && im.pred.x() > -sd);
      // Plausibility: a key image linked to the previous one by the taught
      // odometry is not reached before the wheels have covered a good part of
      // that distance (a wrong plane or scale would pass several at once).
      const double travelled = reached ? tooEarlyTravel(odometry) : -1.0;
      if (travelled >= 0) {
        reached = false;
        report.event += std::string(report.event.empty() ? "" : "; ") + "switch refused (odometry: " +
                        formatValue(travelled) + " m of " + formatValue(target_odometric_distance_) + " m)";
      }
    } else {
      const double travelled =
          std::hypot(odometry.x - target_odometry_start_.x, odometry.y - target_odometry_start_.y);
      reached = travelled >= target_odometric_distance_ - switchDistance();
    }
    if (!reached) break;
    // The predicted pose in the next key image's frame, when the taught odometry links them.
    const RouteStep& next_step = route_.steps[route_pos_ + 1];
    const Eigen::Vector3d next_in_cur = memory_.keyImage(next_step.key_id).odo_from_previous;
    const bool keep_pred = im.have_pred && linkedToPrevious(route_pos_ + 1);
    const Eigen::Vector3d pred_next = compose(inversePose(next_in_cur), im.pred);
    setTarget(route_pos_ + 1);
    im.have_pred = keep_pred;
    im.pred = pred_next;
    target_odometry_start_ = odometry;
    report.switched = true;
    report.cur_points.clear();
    report.key_points.clear();
    report.inliers = 0;
    report.estimate_ok = false;
    ok = measure(frame.image, report);
    if (ok) updatePrediction();
  }
  const bool dead_reckoning = !ok && chained && im.canDeadReckon(options_);
  if (!ok && !dead_reckoning && route_pos_ + 1 < route_.size() && chained &&
      frame.timestamp - last_estimate_time_ > options_.hold_time) {
    // The target is not usable: try the next key image of the route.
    const int saved = route_pos_;
    setTarget(route_pos_ + 1);
    report.cur_points.clear();
    report.key_points.clear();
    ok = measure(frame.image, report);
    if (ok) {
      report.switched = true;
      report.event = "skipped key image " + std::to_string(route_.steps[saved].key_id);
      target_odometry_start_ = odometry;
      updatePrediction();
    } else {
      setTarget(saved);
    }
  }
  if (dead_reckoning && !ok) {
    // Keep steering on the state predicted from the last visual estimate and the
    // wheel odometry while the correspondence source re-acquires the target.
    const bool final_target = route_pos_ + 1 >= route_.size();
    const ControlOutput out = approachCommand(im.predicted(), final_target, dt);
    report.command = out.goal_reached ? VelocityCommand{0.0, 0.0} : out.command;
    report.target_key = route_.steps[route_pos_].key_id;
    report.route_position = route_pos_;
    if (report.event.empty()) report.event = "dead reckoning";
    if (final_target && out.goal_reached) {
      // Predicted on the goal (or the retreat pose): stop there; only a visual
      // estimate decides whether the goal is reached.
      im.retreating = false;
      report.event = "dead reckoning: stopped, waiting for a visual estimate";
    }
    last_estimate_time_ = frame.timestamp;
    last_command_ = report.command;
    return finish();
  }

  const bool final_target = route_pos_ + 1 >= route_.size();
  if (ok) {
    last_estimate_time_ = frame.timestamp;
    lost_since_ = -1;
    if (chained) {
      const ControlOutput out = approachCommand(report.state, final_target, dt);
      report.command = out.command;
      if (final_target && out.goal_reached) {
        if (im.retreating) {
          im.retreating = false;  // at the retreat pose: approach the goal again
          report.event = "backed up: approaching the goal again";
        } else {
          onGoalStop(report.state, frame.timestamp, report);
          return finish();
        }
      }
    } else {
      bool reached = false;
      report.command = bearingCommand(report, odometry, final_target, reached);
      if (final_target && reached) {
        stopWith(StopReason::kGoalReached, report, "goal key image reached (odometry)");
        return finish();
      }
    }
    last_command_ = report.command;
    return finish();
  }

  // No estimate this frame.
  const double since = frame.timestamp - last_estimate_time_;
  if (since <= options_.hold_time) {
    report.command = last_command_;
  } else if (since <= options_.lost_timeout) {
    report.command = {0.0, 0.0};
    if (report.event.empty()) report.event = "no estimate: holding still";
  } else {
    report.command = stopCommand();
    if (relocalizations_ >= options_.max_relocalizations) {
      stopWith(StopReason::kLost, report, "tracking lost, relocalization budget exhausted");
      return finish();
    }
    ++relocalizations_;
    phase_ = NavigationPhase::kRelocalizing;
    lost_since_ = frame.timestamp;
    impl_->controller.reset();
    last_command_ = stopCommand();
    report.event = "lost: stopped, relocalizing";
  }
  return finish();
}

StopReason runMission(ImageSource& source, Drive& drive, Navigator& navigator, const MissionCallback& callback,
                      const MissionOptions& options) {
  StopReason reason = StopReason::kEndOfStream;
  for (int i = 0; i < options.max_frames; ++i) {
    std::optional<Frame> frame = source.next();
    if (!frame) break;
    NavigationStepReport report = navigator.step(*frame, drive.odometry());
    drive.send(report.command);
    if (callback) callback(*frame, report);
    if (navigator.finished()) {
      reason = navigator.stopReason();
      break;
    }
  }
  drive.send({0.0, 0.0});
  return reason;
}

}  // namespace vmnav
