#pragma once
/// @file
/// Choosing a correspondence source by name.

#include <memory>
#include <string>

#include "vmnav/camera/central_camera.h"
#include "vmnav/tracking/correspondences.h"

namespace vmnav {

/// Which correspondence source feeds the homography.
enum class TrackerKind {
  kFeatures,  ///< point features matched then tracked with KLT
  kPattern,   ///< the paper's condensation pattern tracker
};

/// Parses "features" / "pattern" (throws InputError naming `option`).
TrackerKind parseTrackerKind(const std::string& text, const std::string& option = "--tracker");
/// "features" / "pattern".
std::string toString(TrackerKind kind);

/// A correspondence source of the given kind with default options, lifting
/// points with `camera`; `seed` seeds its random parts. With `all_tracked`, the
/// feature source returns every tracked pair, not only those on the dominant
/// plane (for navigation, which fits the floor itself).
std::unique_ptr<CorrespondenceSource> makeCorrespondenceSource(TrackerKind kind, const CentralCamera& camera,
                                                               std::uint64_t seed = 1, bool all_tracked = false);

}  // namespace vmnav
