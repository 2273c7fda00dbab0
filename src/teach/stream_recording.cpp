#include "vmnav/teach/stream_recording.h"

namespace vmnav {

RecordedPath recordStream(ImageSource& source, const OdometryTrack* odometry, const CameraRig& rig,
                          const TeachOptions& options, const std::string& name, StreamRecordingStats* stats,
                          const StreamRecordingProgress& progress) {
  PathRecorder recorder(rig, options, name);
  StreamRecordingStats s;
  while (std::optional<Frame> f = source.next()) {
    ++s.frames;
    Odometry at{f->timestamp, {0, 0, 0}};
    if (odometry) {
      const std::optional<Odometry> o = odometry->at(f->timestamp);
      if (!o) {
        ++s.outside_odometry;
        continue;
      }
      at = *o;
    }
    recorder.addFrame(*f, at);
    if (progress) progress(s.frames, recorder.keyImageCount());
  }
  if (stats) *stats = s;
  return recorder.finish();
}

}  // namespace vmnav
