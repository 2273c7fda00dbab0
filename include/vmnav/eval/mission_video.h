#pragma once
/// @file
/// The video of a navigation run: the camera view with its tracked features, the
/// target key image beside it, and the current s, y, theta, omega.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "vmnav/navigate/navigator.h"

namespace vmnav {

/// Writes an MJPEG AVI (or any container OpenCV's writer accepts by extension).
class MissionVideoWriter {
 public:
  /// Opens `path`; throws InputError when no writer can be opened.
  MissionVideoWriter(const std::string& path, double fps);
  ~MissionVideoWriter();
  /// Adds one frame: `current` and `key` are 8-bit gray images (key may be empty).
  void write(const cv::Mat& current, const cv::Mat& key, const NavigationStepReport& report);
  /// Composes the frame without writing it (for tests and snapshots).
  static cv::Mat compose(const cv::Mat& current, const cv::Mat& key, const NavigationStepReport& report);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmnav
