#pragma once
/// @file
/// The simulator's camera and drive with the next frame simulated while the
/// current one is processed: one camera period of command latency, as on a robot
/// whose commands leave after its image processing.

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {

/// What the simulator was when a frame was taken (evaluation only: the
/// navigator sees the frame and the odometry, never the rest).
struct SimFrameState {
  Odometry odometry;        ///< wheel odometry at the frame
  Pose2D wPr;               ///< true robot pose in the world (m, m, rad)
  vpHomogeneousMatrix wMr;  ///< the same, as a homogeneous matrix
  bool collided = false;    ///< the robot touched a wall or box at or before the frame
  double exposure_gain = 1.0;  ///< the camera's exposure gain of the frame (Simulator::exposureGain())
};

/// The state of `sim` now.
SimFrameState frameState(const Simulator& sim);

/// Camera stream and drive of a Simulator, pipelined. Each next() returns the
/// frame simulated in the background and starts simulating the following one
/// (one camera period of physics, then the image with effects) on a worker
/// thread. The physics of that period runs with the last command sent before
/// the returned frame was handed out, so a command sent after processing frame
/// k acts from frame k+1 on: one camera period (`1 / Options::camera_rate`) of
/// latency. With the same command sequence, frames and odometry are
/// bit-identical to SimImageSource / SimDrive receiving every command one frame
/// later.
///
/// While the stream lives, the simulator belongs to its worker thread: use
/// state() instead of the simulator's accessors, and finish() before using the
/// simulator directly again. The renderer's GL context moves to the worker.
class PipelinedSimStream : public ImageSource, public Drive {
 public:
  /// Starts simulating the first frame of `sim` (which must outlive the stream).
  explicit PipelinedSimStream(Simulator& sim);
  /// Waits for the frame being simulated (as finish()).
  ~PipelinedSimStream() override;
  PipelinedSimStream(const PipelinedSimStream&) = delete;
  PipelinedSimStream& operator=(const PipelinedSimStream&) = delete;

  /// The next frame (empty image when dropped); starts simulating the one after.
  /// Nullopt after finish(). Rethrows an exception of the worker.
  std::optional<Frame> next() override;
  /// The command for the physics after the next frame (held until the next send).
  void send(const VelocityCommand& command) override;
  /// The wheel odometry when the last frame returned by next() was taken.
  Odometry odometry() const override;
  /// The simulator's state when the last frame returned by next() was taken
  /// (before the first next(): at the start).
  const SimFrameState& state() const { return state_; }
  /// Waits for the frame being simulated, stops the worker and gives the
  /// simulator (and its GL context) back to the calling thread. The robot has then
  /// moved one camera period past the last frame returned, with the command in
  /// force then. Idempotent.
  void finish();

 private:
  void work();

  Simulator& sim_;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool job_ = false;       // a frame is to be simulated (guarded by mutex_)
  bool done_ = false;      // the frame is ready (guarded by mutex_)
  bool stop_ = false;      // the worker must exit (guarded by mutex_)
  bool finished_ = false;  // finish() ran (caller's thread only)
  std::exception_ptr error_;   // from the worker (guarded by mutex_)
  Frame ready_;                // the frame simulated by the worker (guarded by mutex_)
  SimFrameState ready_state_;  // its state (guarded by mutex_)
  SimFrameState state_;        // of the last frame returned (caller's thread only)
  VelocityCommand command_;    // the last command sent (caller's thread only)
  int index_ = 0;
};

}  // namespace vmnav
