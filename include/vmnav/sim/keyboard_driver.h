#pragma once
/// @file
/// Interactive teleoperation with the arrow keys in an OpenCV window.

#include <string>

#include <opencv2/core.hpp>

#include "vmnav/core/velocity_command.h"

namespace vmnav {

/// Keyboard teleoperation: up/down change the speed (forward only, never below
/// 0), left/right change the curvature (bounded), space stops, q or Esc quits.
/// Shows the camera image in a window. Needs a display (see available()).
class KeyboardDriver {
 public:
  /// Options of KeyboardDriver.
  struct Options {
    double speed_step = 0.05;     ///< speed change per key press (m/s)
    double max_speed = 0.5;       ///< (m/s)
    double curvature_step = 0.25; ///< curvature change per key press (1/m)
    double max_curvature = 1.5;   ///< (1/m)
    std::string window = "vmnav teleoperation";  ///< window title
    /// Throws InputError naming every bad field and value.
    void validate() const;
  };

  KeyboardDriver();
  /// A driver with these options.
  explicit KeyboardDriver(const Options& options);
  ~KeyboardDriver();

  /// True when a display is present (the `DISPLAY` or `WAYLAND_DISPLAY` variable).
  static bool available();
  /// Shows `image`, reads the pending key (waits up to `wait_ms`), returns the command.
  VelocityCommand update(const cv::Mat& image, int wait_ms = 1);
  /// Applies one key code (as returned by cv::waitKeyEx); exposed for tests.
  void applyKey(int key);
  /// The current command.
  VelocityCommand command() const;
  /// True once q or Esc was pressed.
  bool quit() const { return quit_; }

 private:
  Options options_;
  double speed_ = 0.0;
  double curvature_ = 0.0;
  bool quit_ = false;
  bool window_open_ = false;
};

}  // namespace vmnav
