#pragma once
/// @file
/// The abstract stream of camera images consumed by teach and navigate.

#include <optional>

#include <opencv2/core.hpp>

namespace vmnav {

/// One camera frame.
struct Frame {
  int index = 0;          ///< frame number in the stream, from 0
  double timestamp = 0.0; ///< acquisition time (s)
  cv::Mat image;          ///< 8-bit gray image (CV_8UC1); empty when the frame was dropped
};

/// A source of frames: the simulator's camera, a recorded sequence, a live camera.
/// Implementations own their timing: for the simulator, `next()` advances the
/// world by one camera period with the last command sent through Drive.
class ImageSource {
 public:
  virtual ~ImageSource() = default;
  /// The next frame, or nullopt at the end of the stream.
  virtual std::optional<Frame> next() = 0;
};

}  // namespace vmnav
