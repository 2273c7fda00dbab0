#pragma once
// Private: an OSMesa context rendering into a BGRA buffer of its own, and the
// process-wide lock every call into Mesa takes (docs/design.md §7).

#include <cstdint>
#include <mutex>
#include <vector>

#include "sim/gl_internal.h"

namespace vmnav {
namespace sim_internal {

/// Serializes every call into Mesa from this process: context creation, scene
/// upload, drawing, read-back and destruction.
///
/// Contexts of one process share llvmpipe's screen, and Mesa 22.3 (Debian 12)
/// reads the scenes of *every* context of the screen, without their owners'
/// synchronization, whenever any context maps a resource
/// (`llvmpipe_flush_resource`: each texture upload and each read-back into the
/// client buffer). A context binning or recycling a scene in another thread at
/// that moment leaves a dangling block in the scene's resource list, and the
/// reader faults in `lp_scene_is_resource_referenced` (a general protection fault
/// in libOSMesa seen in parallel trials). The per-frame work outside Mesa
/// (occlusion culling, the cube-map resampling, colour conversion) stays
/// parallel; two threads rendering perspective and catadioptric views gave as
/// many frames with the lock as without it.
std::mutex& glMutex();

/// An OSMesa context (compatibility profile, 24-bit depth, no stencil) drawing
/// into a `width` x `height` BGRA buffer that it owns, with its GL entry points.
/// Every member that calls into Mesa, the constructor and the destructor
/// included, expects the caller to hold glMutex().
class GlContext {
 public:
  /// Creates the context, makes it current in the calling thread and loads the
  /// entry points. Throws std::runtime_error when OSMesa fails. Sizes in px.
  GlContext(int width, int height);
  /// Releases the context from the calling thread and destroys it.
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current in the calling thread (throws std::runtime_error
  /// when OSMesa refuses).
  void makeCurrent();
  /// makeCurrent() unless the context is already current in the calling thread.
  void makeCurrentIfNeeded();
  /// Unbinds the context from the calling thread when it is current there.
  void release();

  /// The GL entry points.
  GlApi& gl() { return gl_; }
  /// The colour buffer, BGRA, bottom-up rows of width() pixels; what was drawn
  /// once glFinish() has returned.
  const std::uint8_t* pixels() const { return buffer_.data(); }
  /// Buffer width (px).
  int width() const { return width_; }
  /// Buffer height (px).
  int height() const { return height_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;  // BGRA
  OSMesaContext ctx_ = nullptr;
  GlApi gl_;
};

}  // namespace sim_internal
}  // namespace vmnav
