#pragma once
/// @file
/// Teaching one path live, from images and odometry as they arrive (a robot's
/// topics): each image is recorded with the odometry at its time as soon as
/// odometry at or after that time has arrived, computed as recordStream() does
/// from the whole track (OdometryTrack::at()), so that the same data give the
/// same path (docs/design.md §5).

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/teach/stream_recording.h"
#include "vmnav/teach/teach_pipeline.h"

namespace vmnav {

/// Records path `name` from images and odometry samples given in their own time
/// order (the two streams interleaved in any way). Images wait, in memory, until
/// odometry covers their time; an image older than the first odometry sample,
/// or newer than the last one at finish(), is skipped and counted as outside
/// the odometry (StreamRecordingStats::outside_odometry).
class LiveRecording {
 public:
  /// Records path `name` seen through `rig`.
  LiveRecording(const CameraRig& rig, const TeachOptions& options, const std::string& name);
  ~LiveRecording();
  LiveRecording(const LiveRecording&) = delete;
  LiveRecording& operator=(const LiveRecording&) = delete;

  /// Adds an odometry sample; records the waiting images it covers. Throws
  /// InputError (naming the sample) when its pose is not finite or its
  /// timestamp (s) is not after the previous sample's.
  void addOdometry(const Odometry& odometry);
  /// Adds an image (Frame::timestamp in s, on the odometry's clock; after the
  /// previous image's); recorded at once when odometry covers its time.
  void addFrame(const Frame& frame);
  /// Ends the path: the waiting images are outside the odometry; returns the
  /// path (PathRecorder::finish()). Call once.
  RecordedPath finish();

  /// Images and skipped images so far.
  const StreamRecordingStats& stats() const { return stats_; }
  /// Odometry samples so far.
  int odometrySamples() const { return static_cast<int>(odometry_.size()); }
  /// Key images stored so far.
  int keyImageCount() const;
  /// Images waiting for odometry.
  int waitingFrames() const { return static_cast<int>(waiting_.size()); }

 private:
  void record(const Frame& frame);
  std::unique_ptr<PathRecorder> recorder_;
  std::vector<Odometry> odometry_;  // every sample, in time order
  std::deque<Frame> waiting_;       // images newer than the last odometry sample
  StreamRecordingStats stats_;
};

}  // namespace vmnav
