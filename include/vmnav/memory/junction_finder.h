#pragma once
/// @file
/// Automatic discovery of junctions between visual paths (paper §2.1.2,
/// Proposition 1; docs/design.md §2.7), from image evidence only.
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
/// `dk` into (s, y, theta), the pose of A in B's robot frame, a forward-only robot
/// with a bounded turn radius can go from A to B (Hypothesis 1, see
/// admissibleTransition()), and when the whole images agree with that geometry
/// (`appearance_margin`, `same_place_*`: a repeated floor texture can fool a
/// homography, not the global descriptor).
/// Then the accepted candidates must agree with each other and with odometry
/// (docs/design.md §2.7.1): each candidate between paths P and Q implies where
/// P's odometric frame lies in Q's (the junction's pose composed with the two
/// key images' odometric poses along their paths). True junctions between two
/// paths imply one placement, up to the junction estimate's and the odometry's
/// errors; aliasing (twin posters in two rooms, identical doors along a
/// corridor) implies others. The placement most candidates agree with wins and
/// the candidates that disagree with it are rejected.
/// For each (A's path, B's path) pair and direction, the accepted candidate of
/// least transitionCost() is kept: the shortest, straightest transition.
/// Cost: about 2 × paths × key images pair verifications (about a millisecond
/// each for 600 features); run once at the end of teaching.

#include <string>
#include <vector>

#include "vmnav/geometry/ray_homography.h"
#include "vmnav/memory/junction.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {

/// Options of findJunctions().
struct JunctionFinderOptions {
  int min_matches = 30;        ///< descriptor matches needed (>= 4)
  int min_inliers = 25;        ///< ray homography inliers needed (>= 4, <= min_matches)
  /// Inliers / matches needed, in [0, 1]. Low on purpose: one plane among the
  /// many a catadioptric view sees often holds a third of the matches or less.
  double min_inlier_ratio = 0.2;
  /// Decomposition: fraction of inliers allowed behind the plane in either view
  /// (in [0, 0.5)); a few inliers of another plane are common at junctions.
  double max_behind_fraction = 0.1;
  /// Two key images closer than this count as the same place (the paper's "same
  /// key image" case): only the heading test applies, and the homography must
  /// explain at least `same_place_min_inlier_ratio` of the matches (views of one
  /// place have no parallax; a small translation estimated from a homography of
  /// far-away points must not pass for one). (m, >= 0)
  double same_place_distance = 0.1;
  double same_place_min_inlier_ratio = 0.6;  ///< see `same_place_distance`, in [0, 1]
  /// Appearance must agree with the geometry: when A is estimated closer to B than
  /// B's neighbour in its path (by odometry), A's global descriptor similarity to B
  /// must be at least the neighbour's minus this margin (in [0, 2]). Rejects
  /// homographies of a repeated texture (floor tiles seen from places a period
  /// apart look identical to the homography, not to the whole image).
  double appearance_margin = 0.1;
  /// When the decomposed plane is the floor (normal along the robot's z axis,
  /// points below the camera), scale the translation with the camera's height
  /// above the floor (rMc) instead of B's dk, which may belong to another plane.
  bool use_floor_distance = true;
  double max_distance = 3.0;     ///< max distance between A and B (m, > 0)
  /// Max heading change of each of the two turns from A to B (rad, in (0, pi/2)):
  /// the chained-form law needs |theta| < pi/2 with margin.
  double max_turn = 0.9;
  /// Smallest turn radius of the robot (m, >= 0). Distances come scaled by dk and
  /// inherit its error; the angle tests do not, so keep this one lenient.
  double min_turn_radius = 0.3;
  /// Also look for edges inside one path (loops that come back on themselves),
  /// between key images at least this many indices apart (0: never).
  int same_path_min_gap = 0;
  /// Weight of the turns against distance when choosing among admissible
  /// candidates (m per rad, >= 0), see transitionCost().
  double turn_cost = 1.0;
  /// Keep at most one junction per (A's path, B's path, direction) pair (the one
  /// of least transitionCost()); false: every admissible candidate.
  bool one_per_path_pair = true;
  /// Consensus between the candidates of one pair of paths (see the file
  /// comment): two candidates agree when the placements they imply differ by at
  /// most `consensus_distance` + `consensus_relative` × (the two junctions'
  /// lengths, whose scale comes from dk) + `odometry_drift` × (the path length
  /// between their key images along both paths) in position, and by at most
  /// `consensus_heading` + `odometry_drift` × that path length (read as rad/m)
  /// in heading. false: no consensus test.
  bool consensus = true;
  double consensus_distance = 0.3;   ///< (m, >= 0)
  double consensus_relative = 0.25;  ///< (dimensionless, >= 0)
  double consensus_heading = 0.2;    ///< (rad, >= 0)
  double odometry_drift = 0.05;      ///< (m/m and rad/m, >= 0)
  /// Consensus around cycles of paths (docs/design.md §2.7.1): the placement of
  /// two paths must also agree with the chains of junctions through other paths
  /// (P → R → Q for P, Q), of at most this many junctions (>= 2; 0 or 1: no chain
  /// test). Same tolerances as above, the path lengths and junction lengths summed
  /// along the chain.
  int chain_max_hops = 4;
  /// Descriptor matching (see FeatureMatchOptions::memoryDefaults()).
  FeatureMatchOptions matching = FeatureMatchOptions::memoryDefaults();
  RayHomographyOptions homography;  ///< RANSAC and inlier threshold
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// The evidence gathered for one candidate edge (see findJunctions()).
struct JunctionCandidate {
  Junction junction;        ///< from, to and the evidence (matches, inliers, s, y, theta)
  bool accepted = false;    ///< all criteria passed
  std::string reason;       ///< why rejected (empty when accepted)
  double similarity = -1.0;            ///< global descriptor similarity of A and B (-1: not computed)
  double reference_similarity = -1.0;  ///< of B and its path neighbour (-1: not computed)
  /// Other accepted candidates between the same two paths whose placement agrees
  /// with this one (-1: not computed; 0: nothing corroborates it).
  int support = -1;
  /// Chains of junctions through other paths whose placement agrees with this
  /// candidate's pair of paths (-1: not computed).
  int chain_support = -1;
  /// Corroborated: another candidate of its pair of paths or a chain agrees.
  bool corroborated() const { return support > 0 || chain_support > 0; }
};

/// Result of findJunctions().
struct JunctionSearchReport {
  std::vector<Junction> added;      ///< junctions added to the memory
  std::vector<JunctionCandidate> examined;  ///< every pair tested with enough matches to try a homography
  int pairs_tested = 0;             ///< image pairs matched
  /// Candidates that passed every image test but disagreed with the consensus
  /// of their pair of paths (aliasing), with the reason.
  std::vector<JunctionCandidate> outvoted;
  /// Junctions added that no other candidate nor chain corroborated: the only
  /// evidence for them is one image pair.
  std::vector<Junction> uncorroborated;
  /// Candidates kept although a chain of junctions contradicts their placement:
  /// the evidence cannot tell which junction of the cycle is wrong (e.g. a cycle
  /// of three paths, one of its three junctions aliased), with the reason.
  std::vector<JunctionCandidate> contested;
};

/// Hypothesis 1 for a candidate edge A → B, from the pose (s, y, theta) of A in
/// B's robot frame (m, m, rad): with d = |(s, y)|,
/// - d <= same_place_distance: |theta| <= max_turn;
/// - otherwise the robot drives the segment A → B, of direction phi in B's frame,
///   with two turns rounded by arcs of the minimum radius: one at A of
///   `a1 = phi - theta` and one at B of `a2 = -phi`; it is admissible when
///   `|a1|, |a2| <= max_turn` (B is ahead: |phi| < pi/2), `d <= max_distance` and
///   the arcs fit, `min_turn_radius (tan|a1/2| + tan|a2/2|) <= d`.
/// `why` (when not null) receives the reason of a rejection.
bool admissibleTransition(double s, double y, double theta, const JunctionFinderOptions& options,
                          std::string* why = nullptr);

/// Cost of the transition A → B (same inputs as admissibleTransition()):
/// `d + turn_cost (|a1| + |a2|)` (m), or `d + turn_cost |theta|` at the same place.
double transitionCost(double s, double y, double theta, const JunctionFinderOptions& options);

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
