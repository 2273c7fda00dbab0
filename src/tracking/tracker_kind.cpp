#include "vmnav/tracking/tracker_kind.h"

#include "vmnav/core/error.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/pattern_correspondence_source.h"

namespace vmnav {

TrackerKind parseTrackerKind(const std::string& text, const std::string& option) {
  if (text == "features") return TrackerKind::kFeatures;
  if (text == "pattern") return TrackerKind::kPattern;
  throw InputError(option, "", "expected 'features' or 'pattern', got '" + text + "'");
}

std::string toString(TrackerKind kind) { return kind == TrackerKind::kPattern ? "pattern" : "features"; }

std::unique_ptr<CorrespondenceSource> makeCorrespondenceSource(TrackerKind kind, const CentralCamera& camera,
                                                               std::uint64_t seed, bool all_tracked) {
  if (kind == TrackerKind::kPattern) {
    PatternCorrespondenceOptions o;
    o.tracker.seed = seed;
    o.homography.seed = seed;
    return std::make_unique<PatternCorrespondenceSource>(camera, o);
  }
  FeatureCorrespondenceOptions o;
  o.homography.seed = seed;
  o.output_all_tracked = all_tracked;
  return std::make_unique<FeatureCorrespondenceSource>(camera, o);
}

}  // namespace vmnav
