#pragma once
/// @file
/// Teaching one path from a recorded run: every frame of an image stream, each
/// with the recorded odometry at its time, fed to a PathRecorder (docs/design.md
/// §5). The same for an image directory and a bag, so that both give the same
/// memory for the same data.

#include <functional>
#include <string>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/teach/teach_pipeline.h"

namespace vmnav {

/// What recordStream() saw.
struct StreamRecordingStats {
  int frames = 0;             ///< frames read from the stream
  int outside_odometry = 0;   ///< of which skipped: their time lies outside the odometry's span
};

/// Progress of recordStream(): frames read so far, key images stored so far.
using StreamRecordingProgress = std::function<void(int frames, int key_images)>;

/// Records path `name` from every frame of `source`, in order. With `odometry`,
/// each frame gets the odometry at its time (OdometryTrack::at()); frames outside
/// its time span are skipped and counted in `stats`. Without it (nullptr), every
/// frame gets zero odometry, stamped with the frame's time. Returns the finished
/// path (PathRecorder::finish()); throws what the source throws on a bad frame.
RecordedPath recordStream(ImageSource& source, const OdometryTrack* odometry, const CameraRig& rig,
                          const TeachOptions& options, const std::string& name, StreamRecordingStats* stats = nullptr,
                          const StreamRecordingProgress& progress = {});

}  // namespace vmnav
