#include <stdexcept>
#include <string>

#include "sim/gl_internal.h"

namespace vmnav {
namespace sim_internal {

void GlApi::load() {
#define VMNAV_GL_LOAD(ret, name, args)                                                   \
  name = reinterpret_cast<ret(GLAPIENTRY*) args>(OSMesaGetProcAddress("gl" #name));     \
  if (!name) throw std::runtime_error("OSMesa lacks the OpenGL function gl" #name);
  VMNAV_GL_FUNCTIONS(VMNAV_GL_LOAD)
#undef VMNAV_GL_LOAD
}

}  // namespace sim_internal
}  // namespace vmnav
