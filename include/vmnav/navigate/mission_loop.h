#pragma once
/// @file
/// The robot loop around a Navigator (docs/design.md §2.5): next frame, step,
/// send the command, until the navigator finishes or the source ends.

#include <functional>

#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/navigate/navigator.h"

namespace vmnav {

/// Options of runMission().
struct MissionOptions {
  int max_frames = 1000000;  ///< hard bound on the loop
};

/// Per-frame callback of runMission() (logging, video, progress).
using MissionCallback = std::function<void(const Frame&, const NavigationStepReport&)>;

/// Runs the loop: next frame → step → send, until the navigator finishes or the
/// source ends. Always sends a final stop (V = 0, omega = 0).
StopReason runMission(ImageSource& source, Drive& drive, Navigator& navigator, const MissionCallback& callback,
                      const MissionOptions& options = {});

}  // namespace vmnav
