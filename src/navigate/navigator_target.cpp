// The Navigator's target (docs/design.md §2.5): setting it, tracking it and
// estimating the state against it, the prediction, the guided floor matching.

#include <algorithm>
#include <cmath>

#include "navigate/navigator_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/floor_motion.h"

namespace vmnav {

void Navigator::Impl::setTarget(int position) {
  follower.setTarget(position);
  start_heading.clear();  // measured on the route's start key image only: localizeAndPlan()
  const KeyImage& key = memory.keyImage(follower.targetKey());
  TrackingTarget target;
  target.key_id = key.id;
  target.image = key.image;
  target.features = key.features;
  source->setTarget(target);
  estimator.reset();
  // A key view of another camera that keeps fewer features than the estimate
  // needs (docs/design.md §2.11): said in log.csv, and never steered on by
  // dead reckoning, a guess.
  unshared_view.clear();
  report_unshared = false;
  if (key.view_share < 1.0 && static_cast<int>(key.features.keypoints.size()) < options.min_correspondences) {
    unshared_view = "key image " + std::to_string(key.id) + ": the robot's camera sees " +
                    std::to_string(static_cast<int>(std::lround(100.0 * key.view_share))) + " % of its view (" +
                    std::to_string(key.features.keypoints.size()) + " features in it, " +
                    std::to_string(options.min_correspondences) + " needed)";
    report_unshared = true;
  }
  const bool final_target = follower.finalTarget();
  const bool floor_on_goal = options.floor_motion_on_goal && options.estimator.prefer_floor_plane && final_target;
  estimator.setFloorMotion(floor_on_goal);
  const double route_l = options.control.convergence_distance;
  target_convergence = final_target && options.final_convergence_distance > 0
                           ? std::min(options.final_convergence_distance, route_l)
                           : route_l;
  // The goal key image's features on the floor, searched where the floor's
  // homography for the predicted motion puts them (descriptors rarely match the
  // floor seen at a grazing angle).
  const bool guide = floor_on_goal && options.tracker == TrackerKind::kFeatures;
  floor_mask = guide ? floorFeatureMask(key, key_rig, options.estimator.floor_min_depression)
                     : std::vector<bool>(key.features.keypoints.size(), false);
  guide_floor = std::find(floor_mask.begin(), floor_mask.end(), true) != floor_mask.end();
  goal_check.setGoal(final_target ? &key : nullptr, guide ? floor_mask : std::vector<bool>{});
  gate.reset();
  if (!final_target) {  // estimates on the goal are carried by odometry on the goal only
    has_goal_estimate = false;
    localized_on_goal = false;
  }
}

bool Navigator::Impl::measure(const cv::Mat& image, const Odometry& odometry, NavigationStepReport& report) {
  const KeyImage& key = memory.keyImage(follower.targetKey());
  if (report_unshared) {
    appendEvent(report, unshared_view + ": too little shared view to steer on");
    report_unshared = false;
  }
  CorrespondenceResult corr = source->update(image);
  report.target_key = key.id;
  report.route_position = follower.position();
  report.correspondences = static_cast<int>(corr.pairs.size());
  bearing_ok = false;
  const bool final_target = finalTarget();
  if (final_target) goal_check.observe(corr.pairs, image);
  if (corr.lost || static_cast<int>(corr.pairs.size()) < options.min_correspondences) return false;

  // While regaining a view of the goal the prediction is the manoeuvre's own:
  // the last estimate on the goal carried by odometry (docs/design.md §2.10.14).
  const bool regaining = phase == NavigationPhase::kRegaining;
  const PlanarState prior = regaining ? regain.predicted() : reckoning.predicted();
  const PlanarState* prediction = (regaining ? regain.hasPrior() : reckoning.valid()) ? &prior : nullptr;
  // The estimator's prior is the prediction at this frame (the gates keep the
  // last frame's, within their tolerance of it).
  const PlanarState prior_now = regaining || !prediction ? prior : reckoning.predictedAt(odometry);
  const KeyStateEstimate est =
      estimator.estimate(corr.pairs, key.dk, key.dk_estimated, static_cast<std::uint64_t>(report.frame_index),
                         prediction ? &prior_now : nullptr, key.nk);
  if (!est.ok) return false;
  // The repeat check's estimates (docs/design.md §2.10.18): every estimate of
  // measured range on the goal, whatever the gates say of it (the gates'
  // reference may be the wrong one), while approaching or turning on it.
  if (final_target && est.range_measured &&
      (phase == NavigationPhase::kFollowing || phase == NavigationPhase::kAligning))
    goal_check.observeEstimate(est.state, odometry);
  report.plane = est.floor_plane       ? "floor"
                 : est.key_plane        ? "key"
                 : est.epipolar_alone   ? "epipolar_alone"
                 : est.epipolar_refined ? "epipolar"
                                        : "other";
  GateContext context;
  context.final_target = final_target;
  context.prediction = prediction;
  context.prediction_gate = visualProgress();
  // A family that puts the robot on the target before the wheels could have got
  // there is a consistent wrong plane, not a genuine change: it never overrides.
  context.may_override = !(est.state.s > -follower.switchDistance() && follower.tooEarlyTravel(odometry) >= 0);
  // The localizer's heading, until an estimate on the start key image passes
  // (docs/design.md §2.10.15).
  const double heading_prior = start_heading.valid() ? start_heading.carried(odometry) : 0.0;
  if (start_heading.valid() && !prediction) {
    context.heading_prior = &heading_prior;
    context.heading_prior_gap = options.start_heading.max_gap;
  }
  const GateDecision decision = gate.check(est.state, context);
  appendDecision(report, decision.decided_by);
  if (!decision.accepted) {
    appendEvent(report, "estimate rejected (" + decision.reason + ": s " + formatValue(est.state.s) + " m, y " +
                            formatValue(est.state.y) + " m, theta " + formatValue(est.state.theta) + " rad)");
    return false;
  }
  start_heading.clear();
  report.inliers = est.inliers;
  for (std::size_t i : est.inlier_indices) {
    report.cur_points.push_back(corr.pairs.cur_px[i]);
    report.key_points.push_back(corr.pairs.key_px[i]);
  }
  median_bearing = est.median_bearing;
  bearing_ok = true;
  // An estimate without a plane takes its range from the prediction and its
  // direction near it: it steers, but does not restart it (docs/design.md §2.10.17).
  restarts_prediction = !est.epipolar_alone;
  report.state = est.state;
  report.estimate_ok = true;
  report.floor_plane = est.floor_plane;
  return true;
}

void Navigator::Impl::updatePrediction(bool ok, const Odometry& odometry, double time, const PlanarState& state) {
  if (ok && !restarts_prediction && reckoning.valid()) {
    reckoning.propagate(odometry);
    reckoning.observed(time);
  } else if (ok) {
    reckoning.measured(state, odometry, time);
  }
  if (ok) {
    carried.clear();
    if (finalTarget()) {
      has_goal_estimate = true;
      goal_estimate_fresh = true;
      goal_estimate = state;
      goal_estimate_odometry = odometry;
    }
  } else {
    reckoning.propagate(odometry);
  }
}

void Navigator::Impl::guideOnFloor() {
  const PlanarState p = phase == NavigationPhase::kRegaining ? regain.predicted() : reckoning.predicted();
  vpHomogeneousMatrix rkMrc;
  rkMrc.buildFrom(vpTranslationVector(p.s, p.y, 0.0), vpRotationMatrix(vpRxyzVector(0.0, 0.0, p.theta)));
  const vpRotationMatrix R = rig.rMc.getRotationMatrix();
  const Eigen::Vector3d n_k(-R[2][0], -R[2][1], -R[2][2]);  // the floor's normal (down) in the key camera frame
  source->guide(homographyFromMotion(rkMrc, rig.rMc, n_k, key_rig.rMc[2][3], key_rig.rMc), floor_mask);
}

}  // namespace vmnav
