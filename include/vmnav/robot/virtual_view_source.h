#pragma once
/// @file
/// An image source seen through another camera (docs/design.md §2.11, mixed
/// cameras): every frame of the robot's camera warped into the camera the
/// memory was taught with, from the robot camera's own centre
/// (camera/virtual_view.h). Dropped frames (empty images) stay dropped.

#include <optional>

#include "vmnav/camera/virtual_view.h"
#include "vmnav/robot/image_source.h"

namespace vmnav {

/// Wraps `source`; `view` maps the robot camera (source) to the memory's (target).
class VirtualViewSource : public ImageSource {
 public:
  /// `source` must outlive this object.
  VirtualViewSource(ImageSource& source, VirtualView view) : source_(source), view_(std::move(view)) {}
  /// The next frame of the wrapped source, its image warped.
  std::optional<Frame> next() override {
    std::optional<Frame> f = source_.next();
    if (f && !f->image.empty()) f->image = view_.warp(f->image);
    return f;
  }
  /// The view in use.
  const VirtualView& view() const { return view_; }

 private:
  ImageSource& source_;
  VirtualView view_;
};

}  // namespace vmnav
