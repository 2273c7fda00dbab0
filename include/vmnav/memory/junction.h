#pragma once
/// @file
/// A junction edge of the visual memory (paper §2.1.2, Proposition 1).

#include <limits>

namespace vmnav {

/// A directed edge `from → to` between key images of (usually) different visual
/// paths: a robot that has reached `from` can servo onto `to` next.
/// Found by findJunctions() from image evidence, or added by hand.
struct Junction {
  int from = -1;        ///< key image id the robot leaves
  int to = -1;          ///< key image id it servos onto next
  double weight = 1.0;  ///< edge weight for route planning (> 0; 1 like a path edge)
  bool automatic = false;  ///< found by findJunctions() (false: added by hand)
  // Evidence (automatic junctions; zero / NaN otherwise):
  int matches = 0;      ///< descriptor matches after the ratio test
  int inliers = 0;      ///< ray homography inliers among them
  /// Pose of the robot at `from` in the robot frame of `to`, from the homography
  /// scaled by `to`'s plane distance dk: longitudinal s (m, < 0: `to` is ahead),
  /// lateral y (m), heading theta (rad). NaN when unknown.
  double s = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();      ///< (m), see `s`
  double theta = std::numeric_limits<double>::quiet_NaN();  ///< (rad), see `s`
};

}  // namespace vmnav
