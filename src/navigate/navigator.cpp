#include "vmnav/navigate/navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "navigate/navigator_internal.h"
#include "vmnav/control/bearing_law.h"
#include "vmnav/control/chained_form_law.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/floor_motion.h"

namespace vmnav {

namespace {
VelocityCommand stopCommand() { return {0.0, 0.0}; }

std::unique_ptr<SteeringLaw> makeRouteLaw(const NavigatorOptions& o) {
  if (o.controller == ControllerKind::kBearing) return std::make_unique<BearingLaw>(o.control, o.bearing);
  if (o.route.follow_taught_curvature) return std::make_unique<TaughtArcLaw>(o.control);
  return std::make_unique<ChainedFormLaw>(o.control);
}

// The turn onto the start key image's heading: the goal's in-place turn law,
// ending at the start heading's tolerance.
/// The key images' camera: the robot's, at NavigatorOptions::key_rMc when given.
CameraRig keyRigOf(const CameraRig& rig, const NavigatorOptions& o) {
  CameraRig k = rig;
  if (o.key_rMc) k.rMc = *o.key_rMc;
  return k;
}

InPlaceTurnOptions startTurnOptions(const NavigatorOptions& o) {
  InPlaceTurnOptions t = o.align;
  t.tolerance = std::min(o.start_heading.turn_tolerance, 0.49);
  return t;
}

ChainedFormControllerOptions withConvergence(ChainedFormControllerOptions c, double l) {
  c.convergence_distance = l;
  return c;
}

std::unique_ptr<CorrespondenceSource> makeSource(const NavigatorOptions& o, const CentralCamera& camera) {
  if (o.tracker == TrackerKind::kPattern) {
    PatternCorrespondenceOptions p = o.pattern;
    p.tracker.seed = o.seed;
    p.homography.seed = o.seed;
    return std::make_unique<PatternCorrespondenceSource>(camera, p);
  }
  FeatureCorrespondenceOptions f = o.features;
  f.homography.seed = o.seed;
  f.output_all_tracked = o.estimator.prefer_floor_plane;  // the estimator fits the floor itself
  return std::make_unique<FeatureCorrespondenceSource>(camera, f);
}

}  // namespace

Navigator::Impl::Impl(const VisualMemory& m, const CameraRig& r, const NavigatorOptions& o,
                      std::unique_ptr<CorrespondenceSource> s)
    : memory(m),
      rig(r),
      key_rig(keyRigOf(r, o)),
      options(o),
      estimator(r, o.estimatorOptions(r.camera), key_rig.rMc),
      follower(m, o.route),
      gate(o.gates),
      reckoning(o.dead_reckoning),
      goal_check(r, o.goal, o.estimator.floor_min_depression, o.estimator.floor, key_rig.rMc),
      blocked(o.blocked),
      law(makeRouteLaw(o)),
      retreat(withConvergence(o.control, o.goal.retreat_convergence_distance), o.goal.retreat_distance),
      turn(o.align),
      start_heading(o.start_heading),
      start_turn(startTurnOptions(o)),
      regain(o.regain) {
  source = s ? std::move(s) : makeSource(o, r.camera);
  localizer = std::make_unique<Localizer>(m, o.localizer);
}

Navigator::Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options)
    : Navigator(memory, rig, options, nullptr, true) {}

Navigator::Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options,
                     std::unique_ptr<CorrespondenceSource> source)
    : Navigator(memory, rig, options, std::move(source), false) {}

Navigator::Navigator(const VisualMemory& memory, const CameraRig& rig, const NavigatorOptions& options,
                     std::unique_ptr<CorrespondenceSource> source, bool own_source) {
  if (!own_source && !source) throw InputError("navigator", "source", "the correspondence source is null");
  options.validate();
  if (memory.empty()) throw InputError("memory", "", "the visual memory holds no key image");
  impl_ = std::make_unique<Impl>(memory, rig, options, std::move(source));
}

Navigator::~Navigator() = default;

void Navigator::setGoal(int goal_key_id) {
  if (!impl_->memory.hasKeyImage(goal_key_id))
    throw InputError("--goal", "", "no key image with id " + std::to_string(goal_key_id) + " in the memory");
  impl_->goal = goal_key_id;
}

bool Navigator::finished() const { return impl_->finished(); }
NavigationPhase Navigator::phase() const { return impl_->phase; }
StopReason Navigator::stopReason() const { return impl_->stop_reason; }
const Route& Navigator::route() const { return impl_->follower.route(); }
int Navigator::relocalizations() const { return impl_->relocalizations; }
const NavigatorOptions& Navigator::options() const { return impl_->options; }

NavigationStepReport Navigator::step(const Frame& frame, const Odometry& odometry) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& im = *impl_;
  NavigationStepReport report;
  report.frame_index = frame.index;
  report.timestamp = frame.timestamp;
  if (im.start_time < 0) im.start_time = frame.timestamp;
  const double dt = std::clamp(frame.timestamp - im.last_time, 0.0, 0.5);
  im.last_time = frame.timestamp;
  auto finish = [&]() {
    im.finishFrame(report, dt);
    report.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return report;
  };
  if (im.finished()) {
    report.command = stopCommand();
    return finish();
  }
  if (im.goal < 0) throw std::logic_error("Navigator::step(): setGoal() was not called");
  if (frame.timestamp - im.start_time > im.options.mission_timeout) {
    im.stopWith(StopReason::kTimeout, report, "mission timeout");
    return finish();
  }
  report.dropped_frame = frame.image.empty();
  const bool localizing =
      im.phase == NavigationPhase::kLocalizing || im.phase == NavigationPhase::kRelocalizing;
  if (localizing && !im.localizeStep(frame, odometry, report)) return finish();
  im.followStep(frame, odometry, dt, report);
  return finish();
}

void Navigator::Impl::finishFrame(NavigationStepReport& report, double dt) {
  report.phase = phase;
  const bool predicted =
      reckoning.valid() || (phase == NavigationPhase::kRegaining && regain.active() && regain.hasPrior());
  if (guide_floor && predicted && !finished()) guideOnFloor();
  if (!std::isfinite(report.command.v) || !std::isfinite(report.command.omega)) report.command = stopCommand();
  if (!finished()) {
    const auto why = blocked.update(report.timestamp, dt, report.target_key,
                                    report.estimate_ok ? &report.state : nullptr);
    if (why) stopWith(StopReason::kBlocked, report, *why);
  }
  blocked.commanded(report.command.v);
}

void Navigator::Impl::stopWith(StopReason reason, NavigationStepReport& report, const std::string& event) {
  stop_reason = reason;
  phase = reason == StopReason::kGoalReached ? NavigationPhase::kGoalReached : NavigationPhase::kFailed;
  report.phase = phase;
  report.command = stopCommand();
  report.event = event;
  last_command = stopCommand();
}

ControlOutput Navigator::Impl::approachCommand(const PlanarState& state, double dt) {
  const bool final_target = finalTarget();
  // A retreat from the goal and the approach after it follow the straight line
  // through the goal pose, along its optical axis: the goal key image stays in
  // view (backing along a taught turn would turn away from it).
  SteeringInput in;
  in.state = state;
  in.final_target = final_target;
  in.dt = dt;
  in.curvature = final_target && (goal_check.attempts() > 0 || regained) ? 0.0 : follower.curvature();
  if (final_target && phase == NavigationPhase::kRetreating) return retreat.steer(in);
  in.convergence_distance = target_convergence;
  return law->steer(in);
}

void Navigator::Impl::followStep(const Frame& frame, const Odometry& odometry, double dt,
                                 NavigationStepReport& report) {
  odometry_now = odometry;
  if (phase == NavigationPhase::kRegaining) {
    regainStep(frame, odometry, dt, report);
    return;
  }
  if (phase == NavigationPhase::kTurning) {
    turnStep(frame, odometry, dt, report);
    return;
  }
  if (report.dropped_frame) {
    const bool hold = frame.timestamp - last_estimate_time <= options.hold_time;
    report.command = hold ? last_command : stopCommand();
    report.target_key = follower.targetKey();
    report.route_position = follower.position();
    return;
  }
  bool ok = measure(frame.image, odometry, report);
  updatePrediction(ok, odometry, frame.timestamp, report.state);
  // Dead reckoning bridges short gaps only (docs/design.md §2.5): without a
  // visual estimate for lost_timeout the prediction is dropped and the lost
  // timer counts from the last visual estimate.
  if (!ok && reckoning.expire(frame.timestamp, options.lost_timeout)) {
    last_estimate_time = std::min(last_estimate_time, reckoning.estimateTime());
    // Kept for a relocalization that answers the same path (docs/design.md §2.10.4).
    carried.keep(follower.targetKey(), reckoning.predicted(), reckoning.odometry(), reckoning.travel());
  }
  if (phase == NavigationPhase::kAligning) {
    alignStep(ok, frame.timestamp, report);
    return;
  }
  ok = advanceTargets(ok, frame, odometry, report);
  const bool dead_reckoning = !ok && visualProgress() && reckoning.canSteer() && unshared_view.empty();
  if (!ok && !dead_reckoning) ok = skipTarget(ok, frame, odometry, report);
  if (dead_reckoning) {
    deadReckonStep(dt, report);
    return;
  }
  if (ok) {
    last_estimate_time = frame.timestamp;
    lost_since = -1;
    estimateStep(odometry, dt, report);
    return;
  }
  noEstimateStep(frame.image, report);
}

bool Navigator::Impl::advanceTargets(bool ok, const Frame& frame, const Odometry& odometry,
                                     NavigationStepReport& report) {
  for (int guard = 0; guard < 4 && !finalTarget(); ++guard) {
    bool reached = false;
    if (visualProgress()) {
      const bool predicted = !ok && reckoning.canSteer();
      reached = (ok && follower.reaches(report.state)) || (predicted && follower.reaches(reckoning.predicted()));
      // Plausibility (departure `progress_check`): a key image linked to the
      // previous one by the taught odometry is not reached before the wheels
      // have covered a good part of that distance.
      const double travelled = reached ? follower.tooEarlyTravel(odometry) : -1.0;
      if (travelled >= 0) {
        reached = false;
        appendEvent(report, "switch refused (odometry: " + formatValue(travelled) + " m of " +
                                formatValue(follower.taughtDistance()) + " m)");
      }
    } else {
      reached = follower.reachedByOdometry(odometry);
    }
    if (!reached) break;
    // The prediction moves into the next key image's frame when the taught
    // odometry links the two.
    const int next = follower.position() + 1;
    const bool keep = reckoning.valid() && follower.linkedToPrevious(next);
    const PlanarPose next_in_target = follower.nextInTarget();
    setTarget(next);
    reckoning.transfer(next_in_target, keep);
    follower.startTravel(odometry);
    report.switched = true;
    report.cur_points.clear();
    report.key_points.clear();
    report.inliers = 0;
    report.estimate_ok = false;
    ok = measure(frame.image, odometry, report);
    if (ok) updatePrediction(true, odometry, frame.timestamp, report.state);
  }
  return ok;
}

bool Navigator::Impl::skipTarget(bool ok, const Frame& frame, const Odometry& odometry,
                                 NavigationStepReport& report) {
  if (!options.skip_unusable_target || finalTarget() || !visualProgress() ||
      frame.timestamp - last_estimate_time <= options.hold_time)
    return ok;
  const int saved = follower.position();
  const int saved_key = follower.targetKey();
  setTarget(saved + 1);
  report.cur_points.clear();
  report.key_points.clear();
  ok = measure(frame.image, odometry, report);
  if (ok) {
    report.switched = true;
    report.event = "skipped key image " + std::to_string(saved_key);
    follower.startTravel(odometry);
    updatePrediction(true, odometry, frame.timestamp, report.state);
  } else {
    setTarget(saved);
  }
  return ok;
}

void Navigator::Impl::deadReckonStep(double dt, NavigationStepReport& report) {
  // Keep steering on the state predicted from the last visual estimate and the
  // wheel odometry while the correspondence source re-acquires the target.
  const ControlOutput out = approachCommand(reckoning.predicted(), dt);
  report.command = out.goal_reached ? stopCommand() : out.command;
  report.target_key = follower.targetKey();
  report.route_position = follower.position();
  if (report.event.empty()) report.event = "dead reckoning";
  if (finalTarget() && out.goal_reached) {
    // Predicted on the goal (or the retreat pose): stop there; only a visual
    // estimate decides whether the goal is reached.
    if (phase == NavigationPhase::kRetreating) phase = NavigationPhase::kFollowing;
    report.event = "dead reckoning: stopped, waiting for a visual estimate";
  }
  last_estimate_time = report.timestamp;
  last_command = report.command;
}

void Navigator::Impl::estimateStep(const Odometry& odometry, double dt, NavigationStepReport& report) {
  const bool final_target = finalTarget();
  if (visualProgress()) {
    const ControlOutput out = approachCommand(report.state, dt);
    report.command = out.command;
    if (final_target && out.goal_reached) {
      if (phase == NavigationPhase::kRetreating) {
        phase = NavigationPhase::kFollowing;  // at the retreat pose: approach the goal again
        report.event = "backed up: approaching the goal again";
      } else {
        onGoalStop(report.timestamp, report);
        return;
      }
    }
  } else {
    SteeringInput in;
    in.final_target = final_target;
    in.dt = dt;
    in.bearing = median_bearing;
    in.bearing_ok = bearing_ok;
    in.remaining = follower.taughtDistance() - follower.travelled(odometry);
    const ControlOutput out = law->steer(in);
    report.command = out.command;
    if (final_target && out.goal_reached) {
      stopWith(StopReason::kGoalReached, report, "goal key image reached (odometry)");
      return;
    }
  }
  last_command = report.command;
}

void Navigator::Impl::noEstimateStep(const cv::Mat& image, NavigationStepReport& report) {
  const double since = report.timestamp - last_estimate_time;
  if (since <= options.hold_time) {
    report.command = last_command;
    return;
  }
  report.command = stopCommand();
  if (since <= options.lost_timeout) {
    if (report.event.empty()) report.event = "no estimate: holding still";
    return;
  }
  // Lost on or near the goal: move to see it again rather than hold still
  // (docs/design.md §2.10.14).
  if (startRegain(report)) return;
  relocalizeOrGiveUp(image, report);
}

void Navigator::Impl::relocalizeOrGiveUp(const cv::Mat& image, NavigationStepReport& report) {
  report.command = stopCommand();
  if (relocalizations >= options.max_relocalizations) {
    const std::string limit = "tracking lost, relocalization budget exhausted" +
                              (unshared_view.empty() ? std::string() : "; " + unshared_view);
    if (!image.empty() && deferToGoalEstimate(image, limit, report)) return;
    stopWith(StopReason::kLost, report, limit);
    appendDecision(report, "relocalization_limit");
    return;
  }
  ++relocalizations;
  phase = NavigationPhase::kRelocalizing;
  lost_since = report.timestamp;
  law->reset();
  last_command = stopCommand();
  report.event = "lost: stopped, relocalizing";
}

}  // namespace vmnav
