#pragma once
/// @file
/// A recorded run replayed offline: its frames, and as the Drive its recorded
/// odometry at each frame's time, with the commands recorded instead of sent.

#include <vector>

#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/robot/odometry_track.h"

namespace vmnav {

/// Passes on the frames of another ImageSource and answers odometry() with the
/// recorded odometry at the time of the last frame passed on (OdometryTrack::at()),
/// as a robot's base would have reported it then. Before the odometry's span it
/// answers its first sample, after it its last one, stamped with the frame's
/// time; without a track (nullptr) zero odometry, as RecordingDrive. Both
/// `frames` and `odometry` must outlive it.
class RunReplay : public ImageSource, public Drive {
 public:
  /// Replays `frames`, with `odometry` (may be nullptr).
  RunReplay(ImageSource& frames, const OdometryTrack* odometry) : frames_(frames), odometry_(odometry) {}
  std::optional<Frame> next() override;
  void send(const VelocityCommand& command) override { commands_.push_back(command); }
  Odometry odometry() const override;
  /// Every command sent, in order.
  const std::vector<VelocityCommand>& commands() const { return commands_; }

 private:
  ImageSource& frames_;
  const OdometryTrack* odometry_;
  double time_ = 0.0;  // of the last frame passed on (s)
  std::vector<VelocityCommand> commands_;
};

}  // namespace vmnav
