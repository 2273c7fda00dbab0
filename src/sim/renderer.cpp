#include "vmnav/sim/renderer.h"

#include "core/option_errors_internal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <list>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sim/cube_map_internal.h"
#include "sim/gl_context_internal.h"
#include "sim/scene_builder_internal.h"
#include "sim/scene_visibility_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/texture.h"

namespace vmnav {
namespace {

using sim_internal::CubeMapTable;
using sim_internal::GlApi;
using sim_internal::GlContext;
using sim_internal::glMutex;
using sim_internal::SceneVertex;
using Vec3 = Eigen::Vector3d;

constexpr GLenum kMaxAnisotropy = 0x84FE;      // GL_TEXTURE_MAX_ANISOTROPY_EXT
constexpr GLenum kMaxAnisotropyQuery = 0x84FF;  // GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT

/// The OpenGL projection matrix (column-major) of a pinhole K for a W x H
/// viewport, applied to camera-frame points (x right, y down, z forward).
/// Pixel (u, v) of the ViSP/OpenCV convention (centre of the top-left pixel at
/// (0, 0)) lands on window coordinates (u + 0.5, v + 0.5) of the viewport: the
/// window is drawn upside down, so row v of OSMesa's bottom-up buffer is image
/// row v.
std::array<double, 16> projectionFromK(double gx, double gy, double s, double u0, double v0, int w,
                                       int h, double n, double f) {
  std::array<double, 16> m{};
  auto at = [&](int r, int c) -> double& { return m[c * 4 + r]; };
  at(0, 0) = 2.0 * gx / w;
  at(0, 1) = 2.0 * s / w;
  at(0, 2) = 2.0 * (u0 + 0.5) / w - 1.0;
  at(1, 1) = 2.0 * gy / h;
  at(1, 2) = 2.0 * (v0 + 0.5) / h - 1.0;
  at(2, 2) = (f + n) / (f - n);
  at(2, 3) = -2.0 * f * n / (f - n);
  at(3, 2) = 1.0;
  return m;
}

std::array<double, 16> columnMajor(const vpHomogeneousMatrix& M) {
  std::array<double, 16> m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c * 4 + r] = M[r][c];
  return m;
}

}  // namespace

void RendererOptions::validate() const {
  internal::OptionErrors e("RendererOptions");
  e.require(near_clip > 0 && std::isfinite(near_clip), "near_clip", near_clip, "> 0 m");
  e.require(far_clip > near_clip && std::isfinite(far_clip), "far_clip", far_clip, "> near_clip m");
  e.require(cube_face_size == 0 || (cube_face_size >= 16 && cube_face_size <= 4096), "cube_face_size",
            cube_face_size, "0 (automatic) or in [16, 4096] px");
  e.require(cube_resolution_scale > 0.1 && cube_resolution_scale <= 4, "cube_resolution_scale",
            cube_resolution_scale, "in (0.1, 4]");
  e.require(anisotropy >= 1 && anisotropy <= 16, "anisotropy", anisotropy, "in [1, 16]");
  e.require(mip_filter == MipFilter::trilinear || mip_filter == MipFilter::nearest_level, "mip_filter",
            static_cast<int>(mip_filter), "trilinear (0) or nearest_level (1)");
  e.require(lighting_cell >= 0.05 && lighting_cell <= 10, "lighting_cell", lighting_cell, "in [0.05, 10] m");
  e.require(surface_gain_sigma >= 0 && surface_gain_sigma < 1, "surface_gain_sigma", surface_gain_sigma,
            "in [0, 1)");
  e.throwIfAny();
}


struct Renderer::Impl {
  World world;
  CentralCamera camera;
  RendererOptions opt;
  sim_internal::SceneBuilder builder;          // tessellates `world`
  std::vector<sim_internal::SceneItem> items;  // static geometry (vertices freed once compiled)
  std::vector<GLuint> lists;                   // per item, its display list
  std::vector<GLuint> textures;                // per world texture, 0 when unused
  GLuint pattern = 0;                          // texture of extra boxes
  std::vector<std::pair<double, int>> order;   // per-frame draw order (distance, item)
  std::vector<char> occluded;                  // per item, for the current camera centre
  std::unique_ptr<CubeMapTable> cube;          // catadioptric or distorted cameras, else null
  std::unique_ptr<GlContext> context;
  std::vector<float> mask_vertices;            // per frame, the unread blocks' triangles (NDC)

  Impl(const World& w, const CentralCamera& c, const RendererOptions& o)
      : world(w), camera(c), opt(o), builder(world, opt) {}

  ~Impl() {
    if (!context) return;
    std::lock_guard<std::mutex> lock(glMutex());
    context->makeCurrent();
    for (const GLuint list : lists)
      if (list) gl().DeleteLists(list, 1);
    if (!textures.empty()) gl().DeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    if (pattern) gl().DeleteTextures(1, &pattern);
    context.reset();
  }

  GlApi& gl() { return context->gl(); }

  /// Points the vertex, texture coordinate and colour arrays at `v`.
  void pointArraysAt(const std::vector<SceneVertex>& v) {
    gl().VertexPointer(3, GL_FLOAT, sizeof(SceneVertex), &v[0].x);
    gl().TexCoordPointer(2, GL_FLOAT, sizeof(SceneVertex), &v[0].s);
    gl().ColorPointer(3, GL_FLOAT, sizeof(SceneVertex), &v[0].r);
  }

  GLuint compile(const std::vector<SceneVertex>& v) {
    if (v.empty()) return 0;
    const GLuint list = gl().GenLists(1);
    pointArraysAt(v);
    gl().NewList(list, GL_COMPILE);
    gl().DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    gl().EndList();
    return list;
  }

  GLuint upload(const cv::Mat& bgr, bool repeat, GLint anisotropy) {
    GlApi& g = gl();
    // Uploaded as 4-byte texels: the software rasterizer samples those much
    // faster than packed 3-byte ones.
    cv::Mat img;
    cv::cvtColor(bgr, img, cv::COLOR_BGR2BGRA);
    GLuint id = 0;
    g.GenTextures(1, &id);
    g.BindTexture(GL_TEXTURE_2D, id);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.cols, img.rows, 0, GL_BGRA, GL_UNSIGNED_BYTE, img.data);
    g.GenerateMipmap(GL_TEXTURE_2D);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    opt.mip_filter == RendererOptions::MipFilter::nearest_level ? GL_LINEAR_MIPMAP_NEAREST
                                                                                : GL_LINEAR_MIPMAP_LINEAR);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    if (anisotropy > 1) g.TexParameterf(GL_TEXTURE_2D, kMaxAnisotropy, static_cast<GLfloat>(anisotropy));
    return id;
  }

  /// Compiles the scene's geometry into display lists, then uploads the textures
  /// it uses and the extra boxes' pattern.
  void uploadScene() {
    GlApi& g = gl();
    g.EnableClientState(GL_VERTEX_ARRAY);
    g.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    g.EnableClientState(GL_COLOR_ARRAY);
    sim_internal::SceneGeometry scene = builder.build();
    items = std::move(scene.items);
    lists.reserve(items.size());
    for (auto& it : items) {
      lists.push_back(compile(it.vertices));
      std::vector<SceneVertex>().swap(it.vertices);
    }
    GLint max_aniso = 1;
    const char* ext = reinterpret_cast<const char*>(g.GetString(GL_EXTENSIONS));
    if (ext && std::strstr(ext, "GL_EXT_texture_filter_anisotropic")) {
      g.GetIntegerv(kMaxAnisotropyQuery, &max_aniso);
    }
    const GLint aniso = std::min<GLint>(opt.anisotropy, std::max<GLint>(1, max_aniso));
    textures.assign(world.textures.size(), 0);
    for (std::size_t i = 0; i < textures.size(); ++i)
      if (scene.used[i]) textures[i] = upload(textureImage(world.textures[i]), scene.tiled[i], aniso);
    pattern = upload(sim_internal::extraBoxPattern(), true, 1);
  }

  void setupState() {
    GlApi& g = gl();
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LESS);
    // Back faces are culled. The projection draws the image upside down (row v of
    // the bottom-up buffer is image row v), which turns counter-clockwise front
    // faces clockwise on screen.
    g.Enable(GL_CULL_FACE);
    g.CullFace(GL_BACK);
    g.FrontFace(GL_CW);
    g.Disable(GL_DITHER);
    g.Disable(GL_LIGHTING);
    g.Enable(GL_TEXTURE_2D);
    g.ShadeModel(GL_SMOOTH);
    g.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    g.Hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    g.ClearColor(0.f, 0.f, 0.f, 1.f);
    g.ClearDepth(1.0);
  }

  /// Draws the scene in the current viewport with the projection `proj` of a
  /// pinhole camera whose normalized image spans |x| <= xmax, |y| <= ymax, at cMw.
  /// Items are culled against the frustum and drawn front to back (early depth
  /// rejection makes hidden surfaces cheap in the software rasterizer).
  void drawView(const std::array<double, 16>& proj, const vpHomogeneousMatrix& cMw, double xmax, double ymax,
                const std::vector<RenderBox>& extra) {
    GlApi& g = gl();
    g.MatrixMode(GL_PROJECTION);
    g.LoadMatrixd(proj.data());
    g.MatrixMode(GL_MODELVIEW);
    g.LoadMatrixd(columnMajor(cMw).data());
    Eigen::Matrix3d cRw;
    Vec3 ctw;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cRw(r, c) = cMw[r][c];
      ctw[r] = cMw[r][3];
    }
    sim_internal::frontToBack(items, occluded, cRw, ctw, xmax, ymax, opt.near_clip, order);
    int bound = -1;
    bool offset = false;
    for (const auto& [dist, i] : order) {
      const sim_internal::SceneItem& it = items[i];
      if (it.poster != offset) {
        offset = it.poster;
        if (offset) {
          g.Enable(GL_POLYGON_OFFSET_FILL);
          g.PolygonOffset(-1.0f, -4.0f);
        } else {
          g.Disable(GL_POLYGON_OFFSET_FILL);
        }
      }
      if (it.texture != bound) {
        g.BindTexture(GL_TEXTURE_2D, textures[it.texture]);
        bound = it.texture;
      }
      g.CallList(lists[i]);
    }
    g.Disable(GL_POLYGON_OFFSET_FILL);
    if (!extra.empty()) {
      const std::vector<SceneVertex> v = builder.extraBoxes(extra);
      g.BindTexture(GL_TEXTURE_2D, pattern);
      pointArraysAt(v);
      g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    }
  }

  /// Writes the nearest depth into the blocks of face `i` that no tap reads, so
  /// that every scene fragment there fails the depth test before it is shaded
  /// (docs/design.md §7.2). The pixels that taps read are not touched: their
  /// depth is the cleared one, and the scene is then drawn as before.
  void maskUnread(int i) {
    const std::vector<cv::Rect>& blocks = cube->unreadBlocks(i);
    if (blocks.empty()) return;
    GlApi& g = gl();
    const float W = static_cast<float>(context->width()), H = static_cast<float>(context->height());
    mask_vertices.clear();
    for (const cv::Rect& b : blocks) {
      const float x0 = 2.f * b.x / W - 1.f, x1 = 2.f * (b.x + b.width) / W - 1.f;
      const float y0 = 2.f * b.y / H - 1.f, y1 = 2.f * (b.y + b.height) / H - 1.f;
      const float quad[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
      for (const auto& v : quad) mask_vertices.insert(mask_vertices.end(), {v[0], v[1], -1.f});
    }
    static const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    g.Viewport(0, 0, context->width(), context->height());
    g.MatrixMode(GL_PROJECTION);
    g.LoadMatrixd(identity);
    g.MatrixMode(GL_MODELVIEW);
    g.LoadMatrixd(identity);
    g.Disable(GL_TEXTURE_2D);
    g.Disable(GL_CULL_FACE);
    g.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    g.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    g.DisableClientState(GL_COLOR_ARRAY);
    g.VertexPointer(3, GL_FLOAT, 0, mask_vertices.data());
    g.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mask_vertices.size() / 3));
    g.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    g.EnableClientState(GL_COLOR_ARRAY);
    g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g.Enable(GL_CULL_FACE);
    g.Enable(GL_TEXTURE_2D);
  }

  void renderCube(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra) {
    GlApi& g = gl();
    const vpHomogeneousMatrix cMw = wMc.inverse();
    g.Enable(GL_SCISSOR_TEST);
    for (int i = 0; i < 6; ++i) {
      if (!cube->faceUsed(i)) continue;
      const int n = cube->faceSize(i);
      const double f = cube->faceFocal(i), c = (n - 1) / 2.0;
      const auto proj = projectionFromK(f, f, 0.0, c, c, n, n, opt.near_clip, opt.far_clip);
      g.Viewport(0, cube->faceOffset(i), n, n);
      // Only the part of the face that the lookup table reads.
      const cv::Rect& r = cube->faceRect(i);
      g.Scissor(r.x, cube->faceOffset(i) + r.y, r.width, r.height);
      g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (!opt.reference_path) {
        maskUnread(i);
        g.Viewport(0, cube->faceOffset(i), n, n);
      }
      vpHomogeneousMatrix fMc;
      const Eigen::Matrix3d& cRf = cube->faceRotation(i);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) fMc[a][b] = cRf(b, a);  // transpose
      drawView(proj, fMc * cMw, 1.05, 1.05, extra);
    }
    g.Disable(GL_SCISSOR_TEST);
    g.Finish();
  }

  void renderPerspective(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra) {
    GlApi& g = gl();
    const auto& p = camera.parameters();
    const int w = context->width(), h = context->height();
    g.Viewport(0, 0, w, h);
    g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const double xmax = 1.05 * (std::max(p.u0 + 0.5, w - 0.5 - p.u0) + std::abs(p.s)) / p.gx;
    const double ymax = 1.05 * std::max(p.v0 + 0.5, h - 0.5 - p.v0) / p.gy;
    drawView(projectionFromK(p.gx, p.gy, p.s, p.u0, p.v0, w, h, opt.near_clip, opt.far_clip), wMc.inverse(), xmax,
             ymax, extra);
    g.Finish();
  }

  /// Renders; `gray` selects 8-bit gray (else BGR) output.
  cv::Mat render(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra, bool gray) {
    sim_internal::hiddenBehindWalls(items, world.walls, Vec3(wMc[0][3], wMc[1][3], wMc[2][3]), occluded);
    {
      // Drawn and read back into the context's buffer (by glFinish) under the
      // lock; the buffer is this renderer's own, so what follows needs no lock.
      std::lock_guard<std::mutex> lock(glMutex());
      context->makeCurrentIfNeeded();
      if (cube) renderCube(wMc, extra);
      else renderPerspective(wMc, extra);
    }
    if (cube)
      return opt.reference_path ? cube->resampleReference(context->pixels(), gray)
                                    : cube->resample(context->pixels(), gray);
    cv::Mat out;
    const cv::Mat bgra(context->height(), context->width(), CV_8UC4, const_cast<std::uint8_t*>(context->pixels()));
    cv::cvtColor(bgra, out, gray ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGRA2BGR);
    return out;
  }
};

Renderer::Renderer(const World& world, const CentralCamera& camera, const RendererOptions& options)
    : impl_(std::make_unique<Impl>(world, camera, options)) {
  options.validate();
  world.validate();
  if (camera.width() <= 0 || camera.height() <= 0)
    throw InputError(camera.parameters().width <= 0 ? "camera" : "", "width", "camera has no image size");
  Impl& m = *impl_;
  int buf_w = camera.width(), buf_h = camera.height();
  if (!(camera.isPerspective() && camera.parameters().distortion.isZero())) {
    m.cube = std::make_unique<CubeMapTable>(camera, options.cube_face_size, options.cube_resolution_scale);
    buf_w = m.cube->bufferWidth();
    buf_h = m.cube->bufferRows();
  }
  std::lock_guard<std::mutex> lock(glMutex());
  m.context = std::make_unique<GlContext>(buf_w, buf_h);
  m.setupState();
  m.uploadScene();
}

Renderer::~Renderer() = default;

cv::Mat Renderer::renderBgr(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra) {
  return impl_->render(wMc, extra, false);
}

cv::Mat Renderer::renderGray(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra) {
  return impl_->render(wMc, extra, true);
}

void Renderer::releaseContext() {
  std::lock_guard<std::mutex> lock(glMutex());
  impl_->context->release();
}

const CentralCamera& Renderer::camera() const { return impl_->camera; }
const RendererOptions& Renderer::options() const { return impl_->opt; }
int Renderer::cubeFaceSize() const { return impl_->cube ? impl_->cube->largestFace() : 0; }
int Renderer::cubeFacesUsed() const { return impl_->cube ? impl_->cube->facesUsed() : 0; }

// ---- renderView and its cache ----

namespace {

/// A per-thread cache of the last 4 renderers used, keyed on World's and
/// CentralCamera's equality (every field of each).
Renderer& cachedRenderer(const World& world, const CentralCamera& camera) {
  struct Entry {
    World world;
    CentralCamera camera;
    std::unique_ptr<Renderer> renderer;
  };
  thread_local std::list<Entry> cache;
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->world == world && it->camera == camera) {
      cache.splice(cache.begin(), cache, it);
      return *cache.front().renderer;
    }
  }
  auto r = std::make_unique<Renderer>(world, camera);
  cache.push_front(Entry{world, camera, std::move(r)});
  while (cache.size() > 4) cache.pop_back();
  return *cache.front().renderer;
}

}  // namespace

cv::Mat renderView(const World& world, const CameraRig& rig, const vpHomogeneousMatrix& wMc) {
  return renderView(world, rig.camera, wMc);
}

cv::Mat renderView(const World& world, const CentralCamera& camera, const vpHomogeneousMatrix& wMc) {
  return cachedRenderer(world, camera).renderGray(wMc);
}

cv::Mat renderViewBgr(const World& world, const CentralCamera& camera, const vpHomogeneousMatrix& wMc) {
  return cachedRenderer(world, camera).renderBgr(wMc);
}

}  // namespace vmnav
