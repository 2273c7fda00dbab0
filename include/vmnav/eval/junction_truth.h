#pragma once
/// @file
/// Junctions checked against the simulator's ground truth (evaluation only,
/// docs/design.md §8, "Junctions against the truth"): a junction from key image
/// `from` to key image `to` claims that the robot at `from` can servo onto `to`,
/// which holds only when both were taught at nearly the same place and heading.
/// One that joins places farther apart, or facing away, is wrong (aliasing:
/// twin posters, identical doors).

#include <string>
#include <vector>

#include "vmnav/eval/ground_truth.h"
#include "vmnav/memory/junction.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// When a junction counts as wrong.
struct JunctionTruthOptions {
  /// Wrong when its two key images were taught farther apart than this (m). The
  /// junction finder looks for views of the same place, within a key image
  /// spacing or two: 3 m is beyond any right junction and short of the
  /// aliases found so far (4.9-22 m, README "Realistic interiors").
  double max_distance = 3.0;
  /// Wrong when their headings differ by more than this (rad): servoing onto a
  /// key image facing away is not possible. 60 deg.
  double max_heading = 1.0471975511965976;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// A junction and what the truth says of it.
struct JunctionTruth {
  Junction junction;            ///< the memory's junction
  std::string label;            ///< "P0[3] -> P2[0]" (path name and index of each end)
  bool known = false;           ///< both ends have a true pose (otherwise the rest is NaN / false)
  double distance_m = 0.0;      ///< true distance between the two key poses (m)
  double heading_rad = 0.0;     ///< true heading of `from` minus that of `to`, wrapped (rad)
  /// The true pose of `from` in `to`'s robot frame (m, m), to compare with the
  /// junction's own estimate (`junction.s`, `junction.y`).
  double true_s = 0.0;
  double true_y = 0.0;          ///< (m), see true_s
  bool wrong = false;           ///< beyond max_distance or max_heading
};

/// Every junction of `memory`, in its order, checked against `truth`. Throws
/// InputError on bad options.
std::vector<JunctionTruth> checkJunctions(const VisualMemory& memory, const TeachGroundTruth& truth,
                                          const JunctionTruthOptions& options = {});

/// How many of `checks` are wrong.
int countWrongJunctions(const std::vector<JunctionTruth>& checks);

}  // namespace vmnav
