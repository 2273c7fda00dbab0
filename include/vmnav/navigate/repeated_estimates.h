#pragma once
/// @file
/// The state measured again and again on the goal (docs/design.md §2.10.18):
/// the last estimates of measured range on the goal key image, each carried by
/// odometry to the current frame, and their median and scatter. One estimate
/// within the goal tolerances proves little where the estimates scatter by
/// more than the tolerances (a texture-poor goal, a plane fitted now here, now
/// there); the median of many, with a scatter well under the tolerances, does.

#include <deque>

#include "vmnav/geometry/planar_state.h"
#include "vmnav/robot/drive.h"

namespace vmnav {

/// Options of RepeatedEstimates.
struct RepeatedEstimatesOptions {
  /// The most recent estimates kept (count, >= 0); 0: none kept (off).
  int count = 15;
  /// Fewer cannot measure: a median and a median absolute deviation need a
  /// handful (count, >= 1, at most `count` when `count` > 0).
  int min_count = 5;
  /// An estimate taken where the odometry puts the robot farther than this from
  /// where it is now is dropped (m, > 0): the estimates' errors grow with the
  /// distance from the key image and odometry drifts with the distance driven;
  /// 0.1 m keeps both under a tenth of a 2 cm tolerance.
  double max_travel = 0.1;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The kept estimates summarised at one frame (RepeatedEstimates::at()).
struct RepeatedEstimate {
  int count = 0;  ///< estimates used (count)
  /// Per component, the median of the estimates carried to the frame (m, m,
  /// rad); meaningful when count > 0.
  PlanarState median;
  /// 1.4826 × the median absolute deviation of s and of y about `median`: the
  /// standard deviation of one estimate, robust to a minority of wrong planes
  /// (m); -1: no estimate.
  double scatter_s = -1.0;
  double scatter_y = -1.0;  ///< see scatter_s (m)
};

/// The last estimates on one key image, carried by odometry.
class RepeatedEstimates {
 public:
  /// Validates `options` (InputError).
  explicit RepeatedEstimates(const RepeatedEstimatesOptions& options = {});
  /// An estimate `state` (the robot in the key robot frame, m, m, rad) taken at
  /// `odometry`; the oldest is dropped beyond `count`.
  void add(const PlanarState& state, const Odometry& odometry);
  /// Forgets every estimate (a new key image, a new approach).
  void clear() { kept_.clear(); }
  /// Estimates kept (count).
  int size() const { return static_cast<int>(kept_.size()); }
  /// The kept estimates taken within `max_travel` of the pose at `odometry`,
  /// each carried by the odometric motion from its own frame to it, summarised.
  RepeatedEstimate at(const Odometry& odometry) const;
  /// The options in use.
  const RepeatedEstimatesOptions& options() const { return options_; }

 private:
  struct Kept {
    PlanarState state;
    Odometry odometry;
  };
  RepeatedEstimatesOptions options_;
  std::deque<Kept> kept_;
};

}  // namespace vmnav
