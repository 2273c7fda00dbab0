#pragma once
// Private: the OpenGL entry points used by the renderer, fetched through
// OSMesaGetProcAddress so that they always reach OSMesa's implementation even
// when another libGL (e.g. pulled in by a GUI toolkit) is loaded in the process.

#include <GL/gl.h>
#include <GL/osmesa.h>

namespace vmnav {
namespace sim_internal {

struct GlApi {
#define VMNAV_GL_FUNCTIONS(X)                                                     \
  X(void, Viewport, (GLint, GLint, GLsizei, GLsizei))                             \
  X(void, Scissor, (GLint, GLint, GLsizei, GLsizei))                              \
  X(void, Enable, (GLenum))                                                       \
  X(void, Disable, (GLenum))                                                      \
  X(void, ClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                       \
  X(void, ClearDepth, (GLdouble))                                                 \
  X(void, Clear, (GLbitfield))                                                    \
  X(void, DepthFunc, (GLenum))                                                    \
  X(void, ColorMask, (GLboolean, GLboolean, GLboolean, GLboolean))                \
  X(void, CullFace, (GLenum))                                                     \
  X(void, FrontFace, (GLenum))                                                    \
  X(void, MatrixMode, (GLenum))                                                   \
  X(void, LoadMatrixd, (const GLdouble*))                                         \
  X(void, GenTextures, (GLsizei, GLuint*))                                        \
  X(void, DeleteTextures, (GLsizei, const GLuint*))                               \
  X(void, BindTexture, (GLenum, GLuint))                                          \
  X(void, TexParameteri, (GLenum, GLenum, GLint))                                 \
  X(void, TexParameterf, (GLenum, GLenum, GLfloat))                               \
  X(void, TexImage2D, (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*)) \
  X(void, GenerateMipmap, (GLenum))                                               \
  X(void, TexEnvi, (GLenum, GLenum, GLint))                                       \
  X(void, PixelStorei, (GLenum, GLint))                                           \
  X(void, EnableClientState, (GLenum))                                            \
  X(void, DisableClientState, (GLenum))                                           \
  X(void, VertexPointer, (GLint, GLenum, GLsizei, const void*))                   \
  X(void, TexCoordPointer, (GLint, GLenum, GLsizei, const void*))                 \
  X(void, ColorPointer, (GLint, GLenum, GLsizei, const void*))                    \
  X(void, DrawArrays, (GLenum, GLint, GLsizei))                                   \
  X(GLuint, GenLists, (GLsizei))                                                  \
  X(void, NewList, (GLuint, GLenum))                                              \
  X(void, EndList, (void))                                                        \
  X(void, CallList, (GLuint))                                                     \
  X(void, DeleteLists, (GLuint, GLsizei))                                         \
  X(void, PolygonOffset, (GLfloat, GLfloat))                                      \
  X(void, Finish, (void))                                                         \
  X(void, Hint, (GLenum, GLenum))                                                 \
  X(void, ShadeModel, (GLenum))                                                   \
  X(void, GetIntegerv, (GLenum, GLint*))                                          \
  X(GLenum, GetError, (void))                                                     \
  X(const GLubyte*, GetString, (GLenum))

#define VMNAV_GL_DECLARE(ret, name, args) ret(GLAPIENTRY* name) args = nullptr;
  VMNAV_GL_FUNCTIONS(VMNAV_GL_DECLARE)
#undef VMNAV_GL_DECLARE

  /// Fetches every entry point; throws std::runtime_error naming a missing one.
  void load();
};

}  // namespace sim_internal
}  // namespace vmnav
