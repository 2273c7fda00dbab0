#pragma once
/// @file
/// The consensus of junction candidates (docs/design.md §2.7.1): one image pair
/// cannot tell a place from its twin, but where the two paths would then lie
/// relative to each other can. Used by findJunctions() and by the audit of a
/// stored memory (`vmnav-memory validate`).

#include <string>
#include <vector>

#include "vmnav/memory/junction_finder.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// The consensus test of findJunctions() (see the file comment) on candidates
/// that passed the image tests (`accepted`, each with its junction's from, to, s,
/// y, theta), in two stages:
/// 1. per pair of paths, the candidates that agree with the placement most
///    candidates of the pair agree on are kept (JunctionCandidate::support);
/// 2. the placement of each pair is compared with the chains of junctions
///    through other paths (JunctionCandidate::chain_support). A pair that no
///    chain agrees with, contradicted by a chain each of whose junctions another
///    chain confirms, is rejected; contradicted otherwise, it is kept and listed
///    in `report->contested`.
/// Returns the kept candidates in their order; the rejected go to
/// `report->outvoted` (when not null) with the reason. Uses the memory's paths
/// and odometry only (no image). Throws std::out_of_range for a key image id the
/// memory does not hold.
std::vector<JunctionCandidate> filterByConsensus(const VisualMemory& memory, std::vector<JunctionCandidate> accepted,
                                                 const JunctionFinderOptions& options = {},
                                                 JunctionSearchReport* report = nullptr);

/// A junction of a memory that disagrees with the others (see suspectJunctions()).
struct SuspectJunction {
  Junction junction;   ///< as stored
  std::string reason;  ///< with whom it disagrees, and by how much
};

/// Audits a memory's stored automatic junctions (with a known pose) by the same
/// consensus (filterByConsensus()): those between the same two paths that place
/// the paths differently, and those that chains of junctions through other
/// paths contradict, are suspect (aliasing, or a junction added by hand that the
/// images contradict). With only two junctions between two paths that disagree,
/// the one of higher transitionCost() is named. `uncorroborated` (when not null)
/// receives the number of junctions that nothing corroborates (alone between
/// their paths, on no cycle that agrees).
std::vector<SuspectJunction> suspectJunctions(const VisualMemory& memory, const JunctionFinderOptions& options = {},
                                              int* uncorroborated = nullptr);

}  // namespace vmnav
