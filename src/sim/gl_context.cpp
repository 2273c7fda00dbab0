#include "sim/gl_context_internal.h"

#include <stdexcept>

namespace vmnav {
namespace sim_internal {

std::mutex& glMutex() {
  static std::mutex m;
  return m;
}

GlContext::GlContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4, 0) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesaCreateContextAttribs failed");
  try {
    makeCurrent();
    gl_.load();
  } catch (...) {
    release();
    OSMesaDestroyContext(ctx_);
    throw;
  }
}

GlContext::~GlContext() {
  // Destroyed once no thread has it current: a destroyed context left current
  // would be what OSMesaGetCurrentContext() reports, and a new context at the
  // same address would then skip its makeCurrent().
  release();
  OSMesaDestroyContext(ctx_);
}

void GlContext::makeCurrent() {
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

void GlContext::makeCurrentIfNeeded() {
  if (OSMesaGetCurrentContext() != ctx_) makeCurrent();
}

void GlContext::release() {
  if (ctx_ && OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

}  // namespace sim_internal
}  // namespace vmnav
