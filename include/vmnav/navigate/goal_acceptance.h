#pragma once
/// @file
/// Goal acceptance (docs/design.md §2.5, departure `goal_checks`): whether the
/// robot stopped on the goal key image is on the goal key pose, from the state
/// estimate, the view off the floor and the floor patches, and how many new
/// approaches are left.
///
/// The floor check measures how far the floor seen in a view has moved from where a key image sees it,
/// from patches searched around their own positions (patch_search.h): a check of
/// a pose claimed to be the key image's own that uses no prediction, no guided
/// matching and no plane fit. At the key pose the displacement is 0 whatever the
/// calibration error; elsewhere it is about the translation between the two.
///
/// Measure or defer (docs/design.md §2.10.6): each check says when it cannot
/// measure (too few patches or pairs, patches that do not move as one floor,
/// a registration too uncertain for the tolerance it tests) and then defers to
/// the estimate; only a check that measured and disagrees vetoes the goal.
///
/// The estimate decides only when measured again and again (docs/design.md
/// §2.10.18): where the floor check cannot measure, the last estimates of
/// measured range on the goal (repeated_estimates.h) stand in for it; their
/// median decides when their scatter is well under the tolerances, and when
/// they cannot measure either, the goal pose is not measured and the goal is
/// not declared.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/geometry/floor_motion.h"
#include "vmnav/memory/key_image.h"
#include "vmnav/navigate/repeated_estimates.h"
#include "vmnav/robot/drive.h"
#include "vmnav/tracking/correspondences.h"
#include "vmnav/tracking/patch_search.h"

namespace vmnav {

/// How one goal check came out.
enum class CheckOutcome {
  kOff,        ///< switched off by its option
  kAgrees,     ///< measured, within its tolerance
  kDisagrees,  ///< measured, outside its tolerance: it vetoes the goal
  kDeferred,   ///< could not measure: it defers to the estimate (the reason says why)
};

/// "off", "agrees", "disagrees", "deferred".
std::string toString(CheckOutcome outcome);

/// Result of floorShiftFromKey().
struct FloorShift {
  int candidates = 0;      ///< key floor points searched
  int found = 0;           ///< found in the view, with both rays on the floor
  double median_m = -1.0;  ///< median distance on the floor between the two points (m); -1: none found
  /// The robot's pose in the key robot frame registered from the found pairs
  /// (estimateFloorMotion): the state measured without any prediction.
  FloorMotionResult motion;
  /// The median, over the found pairs, of the distance on the floor between the
  /// key point and the view point moved by `motion.state`: what median_m reads
  /// at the registered pose itself, the noise floor of the measurement (m); -1:
  /// no registration.
  double residual_median_m = -1.0;
};

/// For each of the key image's features, whether its ray points below the
/// horizon of `rig`'s robot by more than `min_depression` (rad): on the floor.
std::vector<bool> floorFeatureMask(const KeyImage& key, const CameraRig& rig, double min_depression);

/// The positions (px) of the features that `mask` (floorFeatureMask()) flags.
std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const std::vector<bool>& mask);

/// floorFeaturePoints() of floorFeatureMask().
std::vector<cv::Point2f> floorFeaturePoints(const KeyImage& key, const CameraRig& rig, double min_depression);

/// Searches the patches of `key_image` at `key_floor_px` in `view` (both 8-bit
/// gray, same size) and measures, for each found one, the distance on the floor
/// (the plane at the camera height of `rig.rMc`) between its key and view rays,
/// and registers the found pairs (`registration`, its min_depression set to
/// `min_depression`).
FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, double min_depression,
                             const PatchSearchOptions& search = {}, FloorMotionOptions registration = {});
/// The same when another camera took the key image (mixed cameras, docs/design.md
/// §2.11): the key rays meet the floor from `key_rMc` (the key camera in the key
/// robot frame), the view's from `rig.rMc`; both lifted with `rig.camera`.
FloorShift floorShiftFromKey(const cv::Mat& key_image, const std::vector<cv::Point2f>& key_floor_px,
                             const cv::Mat& view, const CameraRig& rig, const vpHomogeneousMatrix& key_rMc,
                             double min_depression, const PatchSearchOptions& search,
                             FloorMotionOptions registration);

/// Options of GoalAcceptance.
struct GoalAcceptanceOptions {
  /// Off: the goal counts as reached when the robot stops on it (the paper).
  bool enabled = true;
  /// The goal counts as reached only when a visual estimate, once stopped and
  /// aligned on it, has |y| within this (m) ...
  double lateral_tolerance = 0.02;
  /// ... and |s| within this (m). Where the image matches the goal key image
  /// (s = y = theta = 0) the homography is the identity whatever the calibration
  /// error, so these tolerances hold the robot to the taught pose itself.
  double longitudinal_tolerance = 0.02;
  /// ... and the view agrees with the goal key image: the median image
  /// displacement (px) of the correspondences off the floor (key rays above the
  /// floor depression) is below this. With fewer than 8 such pairs it cannot
  /// measure and defers to the estimate; 0: off.
  double max_image_shift = 10.0;
  /// ... and the goal key image's floor patches, searched in the view around
  /// their own positions (no prediction, no guided matching), are found on the
  /// floor within this median distance (m) of where the key image sees them. A
  /// state locked on a wrong prediction cannot pass it. 0: off. The check
  /// defers to the estimate when it cannot measure: the goal key image has fewer
  /// than `min_floor_patches` floor features, fewer than that are found in the
  /// view, the found ones do not register as one floor motion (the floor
  /// registration's own inlier count and ratio), or the measurement is too
  /// noisy for this tolerance (`max_floor_uncertainty`).
  double max_floor_shift = 0.025;
  int min_floor_patches = 12;  ///< (count, >= 1)
  /// The floor check measures only when its own noise is at most this fraction
  /// of max_floor_shift: the floor registration's standard deviation in s and
  /// in y (FloorMotionResult::std_s, std_y: a 2-sigma interval no wider than the
  /// tolerance), and the median scatter of the found points about the
  /// registered motion (FloorShift::residual_median_m: what the median shift
  /// reads at the registered pose itself). Noisier, it cannot tell the goal
  /// pose from one at the tolerance ((0, 1]).
  double max_floor_uncertainty = 0.5;
  PatchSearchOptions patches;  ///< the search of the floor check
  /// Where the floor check does not measure (deferred or off), the goal is
  /// decided by the repeat check: the last estimates of measured range on the
  /// goal (KeyStateEstimate::range_measured, whatever the gates said of them),
  /// carried by odometry to the decision (RepeatedEstimates). `repeated.count`
  /// 0: off, the single estimate decides as before.
  RepeatedEstimatesOptions repeated;
  /// The repeat check measures only when the estimates' scatter
  /// (RepeatedEstimate::scatter_s, scatter_y) is at most this fraction of the
  /// longitudinal and lateral tolerances; their median then decides. Wider, one
  /// estimate cannot tell the goal pose from one at the tolerance, nor can
  /// their median be trusted to ((0, 1]).
  double max_repeat_scatter = 0.5;
  /// Outside the tolerances, back up `retreat_distance` along the straight line
  /// through the goal pose and approach again, at most this many times; then
  /// the goal is missed.
  int retries = 2;
  double retreat_distance = 0.5;  ///< (m)
  /// L of law (4) while backing up (m): tighter than along the route, so that
  /// one retreat removes most of the lateral offset.
  double retreat_convergence_distance = 0.15;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The verdict of GoalAcceptance::check().
struct GoalVerdict {
  bool accepted = false;  ///< on the goal key pose
  bool within = false;    ///< the estimate is within the tolerances
  CheckOutcome image = CheckOutcome::kOff;  ///< the image check
  CheckOutcome floor = CheckOutcome::kOff;  ///< the floor check
  /// The repeat check: kOff when off or when the floor check measured (it
  /// stands in for the floor check only).
  CheckOutcome repeat = CheckOutcome::kOff;
  /// The estimates the repeat check used (count 0: none).
  RepeatedEstimate repeated;
  /// The goal pose is not measured: the floor check and the repeat check both
  /// could not (not accepted, not vetoed either).
  bool unmeasured = false;
  /// Of `unmeasured`: the repeat check had fewer estimates than it needs; more
  /// frames may bring them.
  bool wait = false;
  /// Why the checks that could not measure deferred ("" when none did).
  std::string deferred;
  /// The floor check measured and disagreed and registered the floor:
  /// `registration` is the state measured without any prediction (it replaces
  /// the estimate).
  bool registered = false;
  PlanarState registration;  ///< see `registered`
  /// Which check decided, as log.csv's decided_by names it: a veto names the
  /// check that vetoed ("floor_check", then "image_check", then "repeat_check",
  /// then "estimate": outside the tolerances); "unmeasured" when no check could
  /// measure the goal pose; an acceptance "floor_check" when the floor check
  /// measured and agreed, "repeat_check" when the repeat check did in its
  /// place, "floor_check_deferred" when the floor check could not measure and
  /// the estimate decided (the repeat check off), "estimate" when the checks
  /// are off.
  std::string decidedBy() const;
};

/// Decides, once stopped on the goal key image, whether the robot is on it.
class GoalAcceptance {
 public:
  /// `rig`: the navigator's camera; `floor_min_depression` (rad): key rays below
  /// the horizon by more than this are on the floor; `registration`: the floor
  /// registration of the failed floor check. Validates `options` (InputError).
  GoalAcceptance(const CameraRig& rig, const GoalAcceptanceOptions& options, double floor_min_depression,
                 const FloorMotionOptions& registration);
  /// The same when the key images were taken by a camera of `rig`'s model at
  /// `key_rMc` in the key robot frame (mixed cameras, docs/design.md §2.11).
  GoalAcceptance(const CameraRig& rig, const GoalAcceptanceOptions& options, double floor_min_depression,
                 const FloorMotionOptions& registration, const vpHomogeneousMatrix& key_rMc);
  /// The goal key image (null: the target is not the goal; nothing is checked).
  /// Finds its floor features when the floor check is on, from `floor_mask`
  /// (floorFeatureMask() of `goal` for this rig) when the caller has it, else
  /// computed here. The repeat check's estimates are forgotten when the goal
  /// changes.
  void setGoal(const KeyImage* goal, const std::vector<bool>& floor_mask = {});
  /// This frame's view and correspondences with the goal key image.
  void observe(const Correspondences& pairs, const cv::Mat& view);
  /// An estimate of measured range on the goal key image (the robot in the key
  /// robot frame, m, m, rad) at `odometry`, for the repeat check.
  void observeEstimate(const PlanarState& state, const Odometry& odometry) { repeated_.add(state, odometry); }
  /// Forgets the estimates of the repeat check (a new approach).
  void clearEstimates() { repeated_.clear(); }
  /// The verdict on `state`, the estimate once stopped (and aligned) on the
  /// goal, at `odometry` (where the repeat check carries its estimates).
  GoalVerdict check(const PlanarState& state, const Odometry& odometry = {});
  /// A new approach is left (retries).
  bool canRetry() const { return attempts_ < options_.retries; }
  /// Counts a new approach; forgets the estimates of the last one.
  void startRetry() {
    ++attempts_;
    repeated_.clear();
  }
  /// New approaches started (count).
  int attempts() const { return attempts_; }
  /// The figures of the last check for messages: s, y, the image shift, the
  /// floor patches, the repeated estimates, and why a check deferred.
  std::string describe(const PlanarState& state) const;
  /// The verdict of the last check().
  const GoalVerdict& lastVerdict() const { return last_; }
  /// The options in use.
  const GoalAcceptanceOptions& options() const { return options_; }

 private:
  /// The floor check of the last view; registers the floor when it measured
  /// and disagrees; the reason in `verdict.deferred` when it cannot measure.
  CheckOutcome floorCheck(GoalVerdict& verdict);
  /// The repeat check at `odometry`; the reason in `verdict.deferred` when it
  /// cannot measure.
  CheckOutcome repeatCheck(GoalVerdict& verdict, const Odometry& odometry) const;
  CameraRig rig_;
  CameraRig key_rig_;  // rig_ with the key camera's rMc
  GoalAcceptanceOptions options_;
  double floor_min_depression_;
  FloorMotionOptions registration_;
  const KeyImage* goal_ = nullptr;
  std::vector<cv::Point2f> goal_floor_px_;
  cv::Mat view_;
  double off_floor_shift_ = 0.0;  // median (px) of this frame's pairs off the floor
  int off_floor_pairs_ = 0;
  double floor_shift_ = -1.0;  // median (m) of the last floor check, -1: none
  int floor_found_ = -1;       // patches found by the last floor check, -1: not checked
  RepeatedEstimates repeated_;
  GoalVerdict last_;
  int attempts_ = 0;
};

}  // namespace vmnav
