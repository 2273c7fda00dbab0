#include "vmnav/teach/live_recording.h"

#include <algorithm>
#include <cmath>

#include "vmnav/core/error.h"
#include "vmnav/robot/odometry_track.h"

namespace vmnav {

LiveRecording::LiveRecording(const CameraRig& rig, const TeachOptions& options, const std::string& name)
    : recorder_(std::make_unique<PathRecorder>(rig, options, name)) {}

LiveRecording::~LiveRecording() = default;

int LiveRecording::keyImageCount() const { return recorder_->keyImageCount(); }

void LiveRecording::record(const Frame& frame) {
  const double t = frame.timestamp;
  if (odometry_.empty() || !(t >= odometry_.front().timestamp)) {
    ++stats_.outside_odometry;
    return;
  }
  // The two samples around t, interpolated as the whole track would (OdometryTrack::at).
  const auto b = std::lower_bound(odometry_.begin(), odometry_.end(), t,
                                  [](const Odometry& o, double time) { return o.timestamp < time; });
  std::vector<Odometry> around;
  if (b != odometry_.begin()) around.push_back(*std::prev(b));
  around.push_back(*b);
  const std::optional<Odometry> o = OdometryTrack(around, "odometry").at(t);
  if (!o) {
    ++stats_.outside_odometry;
    return;
  }
  recorder_->addFrame(frame, *o);
}

void LiveRecording::addOdometry(const Odometry& odometry) {
  if (!std::isfinite(odometry.oPr.x) || !std::isfinite(odometry.oPr.y) || !std::isfinite(odometry.oPr.yaw))
    throw InputError("odometry", "pose", "not finite at t = " + formatValue(odometry.timestamp) + " s");
  if (!odometry_.empty() && !(odometry.timestamp > odometry_.back().timestamp))
    throw InputError("odometry", "timestamp",
                     formatValue(odometry.timestamp) + " s is not after the previous sample's " +
                         formatValue(odometry_.back().timestamp) + " s");
  odometry_.push_back(odometry);
  while (!waiting_.empty() && waiting_.front().timestamp <= odometry.timestamp) {
    record(waiting_.front());
    waiting_.pop_front();
  }
}

void LiveRecording::addFrame(const Frame& frame) {
  ++stats_.frames;
  if (!odometry_.empty() && frame.timestamp <= odometry_.back().timestamp && waiting_.empty()) {
    record(frame);
    return;
  }
  waiting_.push_back(frame);
}

RecordedPath LiveRecording::finish() {
  stats_.outside_odometry += static_cast<int>(waiting_.size());
  waiting_.clear();
  return recorder_->finish();
}

}  // namespace vmnav
