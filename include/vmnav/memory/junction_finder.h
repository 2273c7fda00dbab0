#pragma once
/// @file
/// Automatic discovery of junctions between visual paths (paper §2.1.2,
/// Proposition 1; DESIGN §2.7), from image evidence only.
///
/// Two kinds of candidate edges are examined, for every visual path P:
/// - *leaving P*: from P's last key image L to a key image C of another path
///   (its first key image: the paper's case; or a middle one: the robot joins a
///   path half-way);
/// - *entering P*: from a key image C of another path (first, middle or last) to
///   P's first key image F (the robot leaves a path half-way to take P).
/// The edge `A → B` is accepted when the two images share at least
/// `min_matches` descriptor matches and `min_inliers` ray-homography inliers
/// (Hypothesis 2) and when, decomposing the homography with B's plane distance
/// `dk`, B is ahead of A and reachable by a forward-only robot with a bounded
/// turn radius (Hypothesis 1): with (s, y, theta) the pose of A in B's robot
/// frame, `s < max_s` (B ahead), `|theta| <= max_turn`, `sqrt(s^2 + y^2) <=
/// max_distance`, and the circles tangent to each heading through the other pose
/// have curvature at most `1 / min_turn_radius`.
/// For each (A's path, B's path) pair and direction, the accepted candidate
/// closest to A is kept (smallest distance, then most inliers).

#include <string>
#include <vector>

#include "vmnav/geometry/ray_homography.h"
#include "vmnav/memory/junction.h"
#include "vmnav/memory/orb_features.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// Options of findJunctions().
struct JunctionFinderOptions {
  int min_matches = 30;        ///< descriptor matches needed (>= 4)
  int min_inliers = 25;        ///< ray homography inliers needed (>= 4, <= min_matches)
  double min_inlier_ratio = 0.3;  ///< inliers / matches needed, in [0, 1]
  /// B counts as ahead when A's longitudinal coordinate in B's frame is below this
  /// (m). Slightly positive so that two key images of the same place (the paper's
  /// "same key image" case) are joined.
  double max_s = 0.15;
  double max_distance = 3.0;     ///< max distance between A and B (m, > 0)
  double max_turn = 0.9;         ///< max |heading change| from A to B (rad, in (0, pi])
  double min_turn_radius = 0.4;  ///< smallest admissible turn radius of the robot (m, >= 0)
  /// Also look for edges inside one path (loops that come back on themselves),
  /// between key images at least this many indices apart (0: never).
  int same_path_min_gap = 0;
  /// Keep at most one junction per (A's path, B's path, direction) pair; false:
  /// every admissible candidate.
  bool one_per_path_pair = true;
  BinaryMatchOptions matching;      ///< descriptor matching
  RayHomographyOptions homography;  ///< RANSAC and inlier threshold
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The evidence gathered for one candidate edge (see findJunctions()).
struct JunctionCandidate {
  Junction junction;        ///< from, to and the evidence (matches, inliers, s, y, theta)
  bool accepted = false;    ///< all criteria passed
  std::string reason;       ///< why rejected (empty when accepted)
};

/// Result of findJunctions().
struct JunctionSearchReport {
  std::vector<Junction> added;      ///< junctions added to the memory
  std::vector<JunctionCandidate> examined;  ///< every pair tested with enough matches to try a homography
  int pairs_tested = 0;             ///< image pairs matched
};

/// Evaluates the single candidate edge `from → to` (any two key images).
JunctionCandidate evaluateJunction(const VisualMemory& memory, int from, int to,
                                   const JunctionFinderOptions& options = {});

/// Finds junctions between the memory's paths and adds them (existing junctions
/// are kept; duplicates are not added twice). Returns the junctions added; with
/// `report`, also every candidate examined and why it was rejected. Throws
/// InputError on invalid options or a memory without a valid camera.
std::vector<Junction> findJunctions(VisualMemory& memory, const JunctionFinderOptions& options = {},
                                    JunctionSearchReport* report = nullptr);

}  // namespace vmnav
