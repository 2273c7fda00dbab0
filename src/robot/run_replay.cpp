#include "vmnav/robot/run_replay.h"

namespace vmnav {

std::optional<Frame> RunReplay::next() {
  std::optional<Frame> f = frames_.next();
  if (f) time_ = f->timestamp;
  return f;
}

Odometry RunReplay::odometry() const {
  if (!odometry_) return {};
  if (std::optional<Odometry> o = odometry_->at(time_)) return *o;
  const Odometry& end = time_ < odometry_->start() ? odometry_->samples().front() : odometry_->samples().back();
  return {time_, end.oPr};
}

}  // namespace vmnav
