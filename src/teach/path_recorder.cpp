// PathRecorder: key image selection along one taught path, with the odometry of
// the frames that become key images.

#include <cmath>
#include <deque>

#include "vmnav/teach/teach_pipeline.h"

namespace vmnav {

struct PathRecorder::Impl {
  std::unique_ptr<CorrespondenceSource> source;
  std::unique_ptr<KeyImageSelector> selector;
  std::deque<std::pair<int, Odometry>> odometry;  // frames of the path: index -> odometry
  RecordedPath path;
  double max_key_rotation = 0.0;  // (rad)
  double length_m = 0.0;  // path length driven so far (m, odometry)

  Odometry odometryOf(int frame_index) const {
    for (auto it = odometry.rbegin(); it != odometry.rend(); ++it)
      if (it->first == frame_index) return it->second;
    return odometry.empty() ? Odometry{} : odometry.back().second;
  }
  void keep(const KeyImageDecision& d) {
    if (!d.store) return;
    RecordedKeyImage k;
    k.image = d.image.clone();
    k.timestamp = d.timestamp;
    k.frame_index = d.frame_index;
    k.odometry = odometryOf(d.frame_index);
    k.verified_matches = d.verified_matches;
    k.hypothesis2 = d.hypothesis2;
    k.features = d.features;
    k.path_length_m = d.path_length_m;  // the selector's, at the stored frame
    if (!d.hypothesis2) ++path.hypothesis2_violations;
    path.keys.push_back(std::move(k));
  }
  // Consecutive flagged key images, as stretches of path length.
  void findPoorStretches() {
    path.poor_stretches.clear();
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
      if (path.keys[i].hypothesis2) continue;
      PoorStretch s;
      s.from_m = i > 0 ? path.keys[i - 1].path_length_m : path.keys[i].path_length_m;
      for (; i < path.keys.size() && !path.keys[i].hypothesis2; ++i) {
        s.to_m = path.keys[i].path_length_m;
        ++s.key_images;
      }
      path.poor_stretches.push_back(s);
    }
  }
};

PathRecorder::PathRecorder(const CameraRig& rig, const TeachOptions& options, const std::string& name)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->source = makeCorrespondenceSource(options.tracker, rig.camera, options.homography.seed);
  impl_->selector = std::make_unique<KeyImageSelector>(rig.camera, *impl_->source, options.selector);
  impl_->path.name = name;
  impl_->max_key_rotation = options.max_key_rotation;
}

PathRecorder::~PathRecorder() = default;

bool PathRecorder::addFrame(const Frame& frame, const Odometry& odometry) {
  ++impl_->path.frames;
  if (!impl_->odometry.empty()) {
    const PlanarPose d = between(impl_->odometry.back().second.oPr, odometry.oPr);
    impl_->length_m += std::sqrt(d.x * d.x + d.y * d.y);  // not hypot: the rounding it has always had
  }
  impl_->odometry.emplace_back(frame.index, odometry);
  if (frame.image.empty()) return false;
  KeyImageDecision d = impl_->selector->process(frame, impl_->length_m);
  if (!d.store && impl_->max_key_rotation > 0 && !impl_->path.keys.empty()) {
    const double turned = between(impl_->path.keys.back().odometry.oPr, odometry.oPr).yaw;
    if (std::abs(turned) >= impl_->max_key_rotation) d = impl_->selector->storeLastFrame();
  }
  impl_->keep(d);
  return d.store;
}

RecordedPath PathRecorder::finish() {
  for (const KeyImageDecision& d : impl_->selector->finish()) impl_->keep(d);
  impl_->findPoorStretches();
  return impl_->path;
}

int PathRecorder::keyImageCount() const { return static_cast<int>(impl_->path.keys.size()); }

}  // namespace vmnav
