#include "vmnav/sim/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <list>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "sim/gl_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/texture.h"

namespace vmnav {
namespace {

using sim_internal::GlApi;
using Vec3 = Eigen::Vector3d;

constexpr GLenum kMaxAnisotropy = 0x84FE;      // GL_TEXTURE_MAX_ANISOTROPY_EXT
constexpr GLenum kMaxAnisotropyQuery = 0x84FF;  // GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT

struct Vertex {
  float x, y, z;
  float s, t;
  float r, g, b;
};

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

/// Rotation cRf of the cube face looking along axis `i` (+X, -X, +Y, -Y, +Z, -Z
/// of the camera frame); each face frame has z along its axis.
Eigen::Matrix3d faceRotation(int i) {
  Vec3 x, y, z;
  switch (i) {
    case 0: z = Vec3(1, 0, 0); x = Vec3(0, 0, -1); y = Vec3(0, 1, 0); break;
    case 1: z = Vec3(-1, 0, 0); x = Vec3(0, 0, 1); y = Vec3(0, 1, 0); break;
    case 2: z = Vec3(0, 1, 0); x = Vec3(1, 0, 0); y = Vec3(0, 0, -1); break;
    case 3: z = Vec3(0, -1, 0); x = Vec3(1, 0, 0); y = Vec3(0, 0, 1); break;
    case 4: z = Vec3(0, 0, 1); x = Vec3(1, 0, 0); y = Vec3(0, 1, 0); break;
    default: z = Vec3(0, 0, -1); x = Vec3(-1, 0, 0); y = Vec3(0, 1, 0); break;
  }
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

int faceOf(const Vec3& r) {
  const Vec3 a = r.cwiseAbs();
  if (a.x() >= a.y() && a.x() >= a.z()) return r.x() >= 0 ? 0 : 1;
  if (a.y() >= a.z()) return r.y() >= 0 ? 2 : 3;
  return r.z() >= 0 ? 4 : 5;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

void RendererOptions::validate() const {
  std::string bad;
  auto add = [&](const std::string& f, double v) { bad += (bad.empty() ? "" : "; ") + f + " = " + formatValue(v); };
  if (!(near_clip > 0 && std::isfinite(near_clip))) add("near_clip", near_clip);
  if (!(far_clip > near_clip && std::isfinite(far_clip))) add("far_clip", far_clip);
  if (cube_face_size != 0 && (cube_face_size < 16 || cube_face_size > 4096)) add("cube_face_size", cube_face_size);
  if (!(cube_resolution_scale > 0.1 && cube_resolution_scale <= 4)) add("cube_resolution_scale", cube_resolution_scale);
  if (anisotropy < 1 || anisotropy > 16) add("anisotropy", anisotropy);
  if (!(lighting_cell >= 0.05 && lighting_cell <= 10)) add("lighting_cell", lighting_cell);
  if (!(surface_gain_sigma >= 0 && surface_gain_sigma < 1)) add("surface_gain_sigma", surface_gain_sigma);
  if (!bad.empty()) throw InputError(std::string("RendererOptions: ") + bad);  // options: no file, every bad field named
}

namespace {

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
std::mutex& glMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

struct Renderer::Impl {
  World world;
  CentralCamera camera;
  RendererOptions opt;
  GlApi gl;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;  // BGRA
  int buf_w = 0, buf_h = 0;
  std::vector<GLuint> textures;      // per world texture
  /// A piece of static geometry with one texture, culled and sorted per view.
  struct Item {
    int texture = 0;
    GLuint list = 0;
    bool poster = false;
    Vec3 lo, hi;  // bounding box in the world (m)
  };
  std::vector<Item> items;
  std::vector<std::pair<double, int>> order;  // per-frame draw order (distance, item)
  std::vector<char> occluded;                 // per item, for the current camera centre

  /// True when the segment from c to p crosses the centre plane of a wall
  /// (within its length and height) strictly before p.
  static bool blocked(const Wall& w, const Vec3& c, const Vec3& p) {
    const Eigen::Vector2d c2(c.x(), c.y()), d2(p.x() - c.x(), p.y() - c.y()), e = w.b - w.a;
    const double den = d2.x() * e.y() - d2.y() * e.x();
    if (std::abs(den) < 1e-12) return false;
    const Eigen::Vector2d ac = w.a - c2;
    const double t = (ac.x() * e.y() - ac.y() * e.x()) / den;   // along c -> p
    const double u = (ac.x() * d2.y() - ac.y() * d2.x()) / den;  // along a -> b
    if (!(t > 1e-6 && t < 1.0 - 1e-6 && u > 1e-6 && u < 1.0 - 1e-6)) return false;
    const double z = c.z() + t * (p.z() - c.z());
    return z > 1e-6 && z < w.height - 1e-6;
  }

  /// Marks the items hidden behind a single wall as seen from `wtc` (conservative:
  /// the rays to all 8 corners of the item's box cross the same wall rectangle).
  void updateOcclusion(const Vec3& wtc) {
    occluded.assign(items.size(), 0);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Item& it = items[i];
      for (const Wall& w : world.walls) {
        bool all = true;
        for (int k = 0; k < 8 && all; ++k) {
          const Vec3 p((k & 1) ? it.hi.x() : it.lo.x(), (k & 2) ? it.hi.y() : it.lo.y(), (k & 4) ? it.hi.z() : it.lo.z());
          all = blocked(w, wtc, p);
        }
        if (all) {
          occluded[i] = 1;
          break;
        }
      }
    }
  }
  GLuint pattern = 0;                // texture of extra boxes
  cv::RNG gain_rng;
  // Cube map resampling (catadioptric or distorted cameras).
  bool use_cube = false;
  int face = 0;  // largest face side (px)
  std::array<bool, 6> face_used{};
  std::array<int, 6> face_size{};   // side of each face (px), 0 when unused
  std::array<int, 6> face_off{};    // first buffer row of each face
  std::array<cv::Rect, 6> face_rect;// part of each face read by the lookup table (px)
  int buf_stride = 0, buf_rows = 0;  // cube buffer layout (px)
  std::array<Eigen::Matrix3d, 6> cRf;
  struct Tap {
    std::int32_t offset;  // pixel index of the top-left bilinear neighbour in the cube buffer
    std::uint16_t fx, fy; // bilinear fractions * 256
  };
  std::vector<std::int32_t> tap_start;  // per output pixel, size W*H+1
  std::vector<Tap> taps;
  cv::Mat gray_faces;  // gray copy of the cube buffer

  Impl(const World& w, const CentralCamera& c, const RendererOptions& o)
      : world(w), camera(c), opt(o), gain_rng(o.appearance_seed * 2654435761ULL + 7) {}

  ~Impl() {
    if (!ctx) return;
    std::lock_guard<std::mutex> lock(glMutex());
    makeCurrent();
    for (const Item& it : items)
      if (it.list) gl.DeleteLists(it.list, 1);
    if (!textures.empty()) gl.DeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    if (pattern) gl.DeleteTextures(1, &pattern);
    // Destroyed once no thread has it current: a destroyed context left current
    // would be what OSMesaGetCurrentContext() reports, and a new context at the
    // same address would then skip its makeCurrent().
    release();
    OSMesaDestroyContext(ctx);
  }

  /// Unbinds the context from the calling thread when it is current there
  /// (the caller holds glMutex()).
  void release() {
    if (ctx && OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }

  void makeCurrent() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, buf_w, buf_h))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }

  double surfaceGain() {
    if (opt.surface_gain_sigma <= 0) return 1.0;
    return std::max(0.2, 1.0 + gain_rng.gaussian(opt.surface_gain_sigma));
  }

  Vec3 lightAt(const Vec3& p, const Vec3& n, double gain) const {
    double v = world.ambient;
    for (const auto& l : world.lights) {
      const Vec3 d = l.position - p;
      const double dist = d.norm();
      if (dist < 1e-9) continue;
      const double c = n.dot(d) / dist;
      if (c <= 0) continue;
      v += l.intensity * c / (1.0 + (dist / l.range) * (dist / l.range));
    }
    v = std::clamp(v * gain, 0.0, 1.0);
    return Vec3(v, v, v);
  }

  /// Adds a rectangle with bottom-left corner `o`, right and up unit vectors,
  /// size w x h (m), texture repeats (tw, th) (m), subdivided for the lighting.
  void addFace(std::vector<Vertex>& out, const Vec3& o, const Vec3& R, const Vec3& U, double w, double h,
               double tw, double th, double gain, double cell = -1.0) {
    if (cell <= 0) cell = opt.lighting_cell;
    const Vec3 n = R.cross(U).normalized();
    const int nu = std::max(1, static_cast<int>(std::ceil(w / cell)));
    const int nv = std::max(1, static_cast<int>(std::ceil(h / cell)));
    auto vert = [&](int i, int j) {
      const double a = w * i / nu, b = h * j / nv;
      const Vec3 p = o + R * a + U * b;
      const Vec3 c = lightAt(p, n, gain);
      return Vertex{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                    static_cast<float>(a / tw), static_cast<float>((h - b) / th),
                    static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
    };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const Vertex v00 = vert(i, j), v10 = vert(i + 1, j), v11 = vert(i + 1, j + 1), v01 = vert(i, j + 1);
        out.insert(out.end(), {v00, v10, v11, v00, v11, v01});
      }
  }

  /// addFace with the texture coordinates offset by (s0, t0) metres along R and
  /// down U, so that adjacent pieces of one surface join seamlessly.
  void addFaceTex(std::vector<Vertex>& out, const Vec3& o, const Vec3& R, const Vec3& U, double w, double h,
                  double tw, double th, double gain, double s0, double t0 = 0.0) {
    const std::size_t first = out.size();
    addFace(out, o, R, U, w, h, tw, th, gain);
    const float ds = static_cast<float>(s0 / tw), dt = static_cast<float>(t0 / th);
    for (std::size_t i = first; i < out.size(); ++i) {
      out[i].s += ds;
      out[i].t += dt;
    }
  }

  /// The faces of a box standing on the floor (no bottom face).
  void addBox(std::vector<Vertex>& out, const Vec3& c, const Vec3& ex, const Vec3& ey, const Vec3& size,
              double tw, double th, double gain, bool bottom = false) {
    const Vec3 ez(0, 0, 1);
    const double sx = size.x(), sy = size.y(), sz = size.z();
    // Side faces: normal n, right = z x n.
    struct Side {
      Vec3 n;
      double extent, width;
    };
    const std::array<Side, 4> sides = {{{ex, sx, sy}, {-ex, sx, sy}, {ey, sy, sx}, {-ey, sy, sx}}};
    for (const auto& [n, extent, width] : sides) {
      const Vec3 R = ez.cross(n);
      const Vec3 o = c + n * (extent / 2) - R * (width / 2);
      addFace(out, o, R, ez, width, sz, tw, th, gain);
    }
    addFace(out, c - ex * (sx / 2) - ey * (sy / 2) + ez * sz, ex, ey, sx, sy, tw, th, gain);
    if (bottom) addFace(out, c - ex * (sx / 2) + ey * (sy / 2), ex, -ey, sx, sy, tw, th, gain);
  }

  GLuint compile(const std::vector<Vertex>& v) {
    if (v.empty()) return 0;
    const GLuint list = gl.GenLists(1);
    gl.VertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].x);
    gl.TexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].s);
    gl.ColorPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].r);
    gl.NewList(list, GL_COMPILE);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    gl.EndList();
    return list;
  }

  GLuint upload(const cv::Mat& bgr, bool repeat, GLint anisotropy) {
    // Uploaded as 4-byte texels: the software rasterizer samples those much
    // faster than packed 3-byte ones.
    cv::Mat img;
    cv::cvtColor(bgr, img, cv::COLOR_BGR2BGRA);
    GLuint id = 0;
    gl.GenTextures(1, &id);
    gl.BindTexture(GL_TEXTURE_2D, id);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.cols, img.rows, 0, GL_BGRA, GL_UNSIGNED_BYTE, img.data);
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    if (anisotropy > 1) gl.TexParameterf(GL_TEXTURE_2D, kMaxAnisotropy, static_cast<GLfloat>(anisotropy));
    return id;
  }

  int textureIndex(const std::string& name) const {
    for (std::size_t i = 0; i < world.textures.size(); ++i)
      if (world.textures[i].name == name) return static_cast<int>(i);
    throw InputError(world.source, "texture", "unknown texture '" + name + "'");
  }

  void addItem(std::vector<Vertex>& v, int texture, bool poster) {
    if (v.empty()) return;
    Item it;
    it.texture = texture;
    it.poster = poster;
    it.lo = Vec3::Constant(1e300);
    it.hi = Vec3::Constant(-1e300);
    for (const Vertex& x : v) {
      const Vec3 p(x.x, x.y, x.z);
      it.lo = it.lo.cwiseMin(p);
      it.hi = it.hi.cwiseMax(p);
    }
    it.list = compile(v);
    items.push_back(it);
    v.clear();
  }

  void buildScene() {
    const std::size_t nt = world.textures.size();
    std::vector<bool> tiled(nt, false), used(nt, false);
    const Vec3 ez(0, 0, 1);
    textures.assign(nt, 0);
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    // Geometry first (the texture indices it uses), textures uploaded after.
    std::vector<Vertex> g;
    for (const auto& w : world.walls) {
      const int ti = textureIndex(w.material.texture);
      tiled[ti] = used[ti] = true;
      const double gain = w.material.brightness * surfaceGain();
      const Vec3 a(w.a.x(), w.a.y(), 0), b(w.b.x(), w.b.y(), 0);
      const double len = (b - a).norm();
      const Vec3 d = (b - a) / len;
      const Vec3 nl(-d.y(), d.x(), 0);
      const double t = w.thickness / 2;
      const double tw = w.material.tile_width, th = w.material.tile_height;
      // Long walls are split so that culling and sorting stay effective.
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / 2.5)));
      for (int k = 0; k < pieces; ++k) {
        const double l0 = len * k / pieces, l1 = len * (k + 1) / pieces;
        const Vec3 pa = a + d * l0, pb = a + d * l1;
        // Left face (normal nl): texture runs from b towards a, like the right face from a to b.
        addFaceTex(g, pb + nl * t, -d, ez, l1 - l0, w.height, tw, th, gain, len - l1);
        addFaceTex(g, pa - nl * t, d, ez, l1 - l0, w.height, tw, th, gain, l0);
        addFaceTex(g, pa - nl * t + ez * w.height, d, nl, l1 - l0, w.thickness, tw, th, gain, l0);  // top
        if (k == 0) addFace(g, a + nl * t, -nl, ez, w.thickness, w.height, tw, th, gain);  // cap at a (normal -d)
        if (k == pieces - 1) addFace(g, b - nl * t, nl, ez, w.thickness, w.height, tw, th, gain);  // cap at b
        addItem(g, ti, false);
      }
    }
    auto horizontal = [&](const HorizontalSurface& s, bool up) {
      const int ti = textureIndex(s.material.texture);
      tiled[ti] = used[ti] = true;
      const double gain = s.material.brightness * surfaceGain();
      const double chunk = 2.0;
      const int nx = std::max(1, static_cast<int>(std::ceil((s.max.x() - s.min.x()) / chunk)));
      const int ny = std::max(1, static_cast<int>(std::ceil((s.max.y() - s.min.y()) / chunk)));
      const double tw = s.material.tile_width, th = s.material.tile_height;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double x0 = s.min.x() + (s.max.x() - s.min.x()) * i / nx;
          const double x1 = s.min.x() + (s.max.x() - s.min.x()) * (i + 1) / nx;
          const double y0 = s.min.y() + (s.max.y() - s.min.y()) * j / ny;
          const double y1 = s.min.y() + (s.max.y() - s.min.y()) * (j + 1) / ny;
          // Texture coordinates follow the world x, y so that chunks join seamlessly.
          if (up)
            addFaceTex(g, Vec3(x0, y0, s.z), Vec3(1, 0, 0), Vec3(0, 1, 0), x1 - x0, y1 - y0, tw, th, gain,
                       x0 - s.min.x(), s.max.y() - y1);
          else
            addFaceTex(g, Vec3(x0, y1, s.z), Vec3(1, 0, 0), Vec3(0, -1, 0), x1 - x0, y1 - y0, tw, th, gain,
                       x0 - s.min.x(), y0 - s.min.y());
          addItem(g, ti, false);
        }
    };
    horizontal(world.floor, true);
    if (world.has_ceiling) horizontal(world.ceiling, false);
    for (const auto& bx : world.boxes) {
      const int ti = textureIndex(bx.material.texture);
      tiled[ti] = used[ti] = true;
      const double gain = bx.material.brightness * surfaceGain();
      const Vec3 ex(std::cos(bx.yaw), std::sin(bx.yaw), 0), ey(-std::sin(bx.yaw), std::cos(bx.yaw), 0);
      addBox(g, Vec3(bx.center.x(), bx.center.y(), 0), ex, ey, bx.size, bx.material.tile_width,
             bx.material.tile_height, gain);
      addItem(g, ti, false);
    }
    for (const auto& p : world.posters) {
      const int ti = textureIndex(p.material.texture);
      used[ti] = true;
      const double gain = p.material.brightness * surfaceGain();
      const Vec3 n(std::cos(p.facing), std::sin(p.facing), 0);
      const Vec3 R = ez.cross(n);
      const Vec3 o = p.center - R * (p.width / 2) - ez * (p.height / 2);
      addFace(g, o, R, ez, p.width, p.height, p.width, p.height, gain);
      addItem(g, ti, true);
    }
    GLint max_aniso = 1;
    const char* ext = reinterpret_cast<const char*>(gl.GetString(GL_EXTENSIONS));
    if (ext && std::strstr(ext, "GL_EXT_texture_filter_anisotropic")) {
      gl.GetIntegerv(kMaxAnisotropyQuery, &max_aniso);
    }
    const GLint aniso = std::min<GLint>(opt.anisotropy, std::max<GLint>(1, max_aniso));
    for (std::size_t i = 0; i < nt; ++i)
      if (used[i]) textures[i] = upload(textureImage(world.textures[i]), tiled[i], aniso);
    // A coarse gray pattern for extra boxes (occluders).
    cv::Mat pat(64, 64, CV_8UC3);
    cv::RNG rng(99);
    cv::Mat small(8, 8, CV_8U);
    rng.fill(small, cv::RNG::UNIFORM, 150, 256);
    cv::Mat big;
    cv::resize(small, big, cv::Size(64, 64), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(big, pat, cv::COLOR_GRAY2BGR);
    pattern = upload(pat, true, 1);
  }

  void setupState() {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    // Back faces are culled. The projection draws the image upside down (row v of
    // the bottom-up buffer is image row v), which turns counter-clockwise front
    // faces clockwise on screen.
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    gl.FrontFace(GL_CW);
    gl.Disable(GL_DITHER);
    gl.Disable(GL_LIGHTING);
    gl.Enable(GL_TEXTURE_2D);
    gl.ShadeModel(GL_SMOOTH);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gl.Hint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    gl.ClearColor(0.f, 0.f, 0.f, 1.f);
    gl.ClearDepth(1.0);
  }

  /// Draws the scene in the current viewport with the projection `proj` of a
  /// pinhole camera whose normalized image spans |x| <= xmax, |y| <= ymax, at cMw.
  void drawView(const std::array<double, 16>& proj, const vpHomogeneousMatrix& cMw, double xmax, double ymax,
                const std::vector<RenderBox>& extra) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixd(proj.data());
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixd(columnMajor(cMw).data());
    // Frustum culling of the items' boxes, then front-to-back order (early depth
    // rejection makes hidden surfaces cheap in the software rasterizer).
    Eigen::Matrix3d cRw;
    Vec3 ctw;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cRw(r, c) = cMw[r][c];
      ctw[r] = cMw[r][3];
    }
    const Vec3 wtc = -cRw.transpose() * ctw;
    order.clear();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Item& it = items[i];
      if (occluded[i]) continue;
      int out_l = 0, out_r = 0, out_t = 0, out_b = 0, out_n = 0;
      for (int k = 0; k < 8; ++k) {
        const Vec3 w((k & 1) ? it.hi.x() : it.lo.x(), (k & 2) ? it.hi.y() : it.lo.y(), (k & 4) ? it.hi.z() : it.lo.z());
        const Vec3 c = cRw * w + ctw;
        out_n += c.z() < opt.near_clip;
        out_l += c.x() < -xmax * c.z();
        out_r += c.x() > xmax * c.z();
        out_t += c.y() < -ymax * c.z();
        out_b += c.y() > ymax * c.z();
      }
      if (out_n == 8 || out_l == 8 || out_r == 8 || out_t == 8 || out_b == 8) continue;
      const Vec3 closest = wtc.cwiseMax(it.lo).cwiseMin(it.hi);
      order.emplace_back((closest - wtc).squaredNorm(), static_cast<int>(i));
    }
    std::sort(order.begin(), order.end());
    int bound = -1;
    bool offset = false;
    for (const auto& [dist, i] : order) {
      const Item& it = items[i];
      if (it.poster != offset) {
        offset = it.poster;
        if (offset) {
          gl.Enable(GL_POLYGON_OFFSET_FILL);
          gl.PolygonOffset(-1.0f, -4.0f);
        } else {
          gl.Disable(GL_POLYGON_OFFSET_FILL);
        }
      }
      if (it.texture != bound) {
        gl.BindTexture(GL_TEXTURE_2D, textures[it.texture]);
        bound = it.texture;
      }
      gl.CallList(it.list);
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    if (!extra.empty()) {
      std::vector<Vertex> v;
      for (const auto& b : extra) {
        const Vec3 c(b.wMb[0][3], b.wMb[1][3], b.wMb[2][3] - b.size.z() / 2);
        const Vec3 ex(b.wMb[0][0], b.wMb[1][0], b.wMb[2][0]), ey(b.wMb[0][1], b.wMb[1][1], b.wMb[2][1]);
        std::vector<Vertex> bv;
        addBox(bv, c, ex, ey, b.size, 0.4, 0.4, 1.0, true);
        const float k = static_cast<float>(std::clamp(b.gray, 0.0, 255.0) / 255.0);
        for (auto& x : bv) x.r = x.g = x.b = k * (0.7f + 0.3f * x.r);
        v.insert(v.end(), bv.begin(), bv.end());
      }
      gl.BindTexture(GL_TEXTURE_2D, pattern);
      gl.VertexPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].x);
      gl.TexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].s);
      gl.ColorPointer(3, GL_FLOAT, sizeof(Vertex), &v[0].r);
      gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    }
  }

  // ---- cube map lookup table ----

  /// Normalized coordinates of a camera-frame ray on the plane of face i.
  Eigen::Vector2d onFace(int i, const Vec3& r) const {
    const Vec3 rf = cRf[i].transpose() * r;
    return {rf.x() / rf.z(), rf.y() / rf.z()};
  }
  double faceFocal(int i) const { return (face_size[i] - 2) / 2.0; }

  void buildCubeTable() {
    const int W = camera.width(), H = camera.height();
    for (int i = 0; i < 6; ++i) cRf[i] = faceRotation(i);
    // Rays of the pixel centres.
    std::vector<Vec3> rays(static_cast<std::size_t>(W) * H, Vec3::Zero());
    std::vector<char> valid(rays.size(), 0);
    std::vector<signed char> fid(rays.size(), -1);
    std::vector<Eigen::Vector2d> m(rays.size(), Eigen::Vector2d::Zero());
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * W + u;
        const Eigen::Vector2d px(u, v);
        if (!camera.isVisible(px)) continue;
        const auto r = camera.lift(px);
        if (!r) continue;
        rays[k] = r->normalized();
        valid[k] = 1;
        fid[k] = static_cast<signed char>(faceOf(rays[k]));
        m[k] = onFace(fid[k], rays[k]);
      }
    // Spacing of neighbouring pixels on their face's normalized plane.
    std::vector<double> spacing(rays.size(), 0.0);
    std::array<double, 6> spacing_min;
    spacing_min.fill(1e9);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * W + u;
        if (!valid[k]) continue;
        double sp = 0.0;
        for (const std::size_t n : {k + 1, k + W}) {
          if ((n == k + 1 && u + 1 >= W) || (n == k + W && v + 1 >= H)) continue;
          if (!valid[n]) continue;
          const double d = fid[n] == fid[k] ? (m[n] - m[k]).norm()
                                            : std::acos(std::clamp(rays[k].dot(rays[n]), -1.0, 1.0));
          sp = std::max(sp, d);
          if (fid[n] == fid[k]) spacing_min[fid[k]] = std::min(spacing_min[fid[k]], d);
        }
        spacing[k] = sp;
      }
    // Each face gets the focal at which one face pixel is no larger than one image
    // pixel anywhere on it (times the resolution scale).
    face_used.fill(false);
    for (std::size_t k = 0; k < rays.size(); ++k)
      if (valid[k]) face_used[fid[k]] = true;
    int offset = 0;
    buf_stride = 0;
    for (int i = 0; i < 6; ++i) {
      if (!face_used[i]) {
        face_size[i] = 0;
        face_off[i] = offset;
        continue;
      }
      int n = opt.cube_face_size;
      if (n == 0) {
        const double f = opt.cube_resolution_scale / std::max(spacing_min[i], 1e-4);
        n = std::clamp(static_cast<int>(std::ceil(2 * f + 2)), 16, 2048);
        n = (n + 3) / 4 * 4;
      }
      face_size[i] = n;
      face_off[i] = offset;
      offset += n;
      buf_stride = std::max(buf_stride, n);
    }
    buf_rows = offset;
    face = *std::max_element(face_size.begin(), face_size.end());
    std::array<cv::Rect, 6> used_rect;
    std::array<bool, 6> any{};
    // Taps: bilinear samples, several per pixel where a pixel covers many face
    // pixels (anti-aliasing).
    tap_start.assign(rays.size() + 1, 0);
    taps.clear();
    taps.reserve(rays.size() * 2);
    auto addTap = [&](const Vec3& r) {
      const int fi = faceOf(r);
      const Eigen::Vector2d q = onFace(fi, r);
      const double f = faceFocal(fi), c = (face_size[fi] - 1) / 2.0;
      const double x = std::clamp(f * q.x() + c, 0.0, face_size[fi] - 1.001);
      const double y = std::clamp(f * q.y() + c, 0.0, face_size[fi] - 1.001);
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const cv::Rect px(x0, y0, 2, 2);
      used_rect[fi] = any[fi] ? (used_rect[fi] | px) : px;
      any[fi] = true;
      Tap t;
      t.offset = (face_off[fi] + y0) * buf_stride + x0;
      t.fx = static_cast<std::uint16_t>(std::lround((x - x0) * 256));
      t.fy = static_cast<std::uint16_t>(std::lround((y - y0) * 256));
      taps.push_back(t);
    };
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * W + u;
        tap_start[k] = static_cast<std::int32_t>(taps.size());
        if (!valid[k]) continue;
        const double foot = spacing[k] * faceFocal(fid[k]);  // face pixels per image pixel
        const int n = std::clamp(static_cast<int>(std::ceil(foot / 2.0)), 1, 3);
        if (n == 1) {
          addTap(rays[k]);
          continue;
        }
        bool ok = true;
        const std::size_t before = taps.size();
        for (int j = 0; j < n && ok; ++j)
          for (int i = 0; i < n && ok; ++i) {
            const auto r = camera.lift(Eigen::Vector2d(u + (i + 0.5) / n - 0.5, v + (j + 0.5) / n - 0.5));
            if (!r) ok = false;
            else addTap(r->normalized());
          }
        if (!ok) {
          taps.resize(before);
          addTap(rays[k]);
        }
      }
    tap_start[rays.size()] = static_cast<std::int32_t>(taps.size());
    for (int i = 0; i < 6; ++i) {
      face_used[i] = any[i];
      face_rect[i] = any[i] ? (used_rect[i] & cv::Rect(0, 0, face_size[i], face_size[i])) : cv::Rect();
    }

  }

  void renderCube(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra) {
    const vpHomogeneousMatrix cMw = wMc.inverse();
    gl.Enable(GL_SCISSOR_TEST);
    for (int i = 0; i < 6; ++i) {
      if (!face_used[i]) continue;
      const int n = face_size[i];
      const double f = faceFocal(i), c = (n - 1) / 2.0;
      const auto proj = projectionFromK(f, f, 0.0, c, c, n, n, opt.near_clip, opt.far_clip);
      gl.Viewport(0, face_off[i], n, n);
      // Only the part of the face that the lookup table reads.
      const cv::Rect& r = face_rect[i];
      gl.Scissor(r.x, face_off[i] + r.y, r.width, r.height);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      vpHomogeneousMatrix fMc;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) fMc[a][b] = cRf[i](b, a);  // transpose
      drawView(proj, fMc * cMw, 1.05, 1.05, extra);
    }
    gl.Disable(GL_SCISSOR_TEST);
    gl.Finish();
  }

  /// Resamples the cube buffer (BGRA) through the lookup table: BGR output, or
  /// gray output from a gray copy of the faces (one channel to interpolate).
  cv::Mat resample(bool gray) {
    const int W = camera.width(), H = camera.height();
    const std::uint8_t* src = buffer.data();
    int channels = 3, pixel = 4;
    if (gray) {
      const cv::Mat bgra(buf_h, buf_w, CV_8UC4, buffer.data());
      cv::cvtColor(bgra, gray_faces, cv::COLOR_BGRA2GRAY);
      src = gray_faces.data;
      channels = 1;
      pixel = 1;
    }
    cv::Mat out(H, W, gray ? CV_8UC1 : CV_8UC3);
    const int row = buf_stride * pixel;
    for (int v = 0; v < H; ++v) {
      std::uint8_t* o = out.ptr<std::uint8_t>(v);
      for (int u = 0; u < W; ++u, o += channels) {
        const std::size_t k = static_cast<std::size_t>(v) * W + u;
        const int b = tap_start[k], e = tap_start[k + 1];
        if (b == e) {
          for (int ch = 0; ch < channels; ++ch) o[ch] = 0;
          continue;
        }
        std::uint32_t acc[3] = {0, 0, 0};
        for (int t = b; t < e; ++t) {
          const Tap& tp = taps[t];
          const std::uint8_t* p = src + static_cast<std::size_t>(tp.offset) * pixel;
          const std::uint32_t fx = tp.fx, fy = tp.fy, gx = 256 - fx, gy = 256 - fy;
          for (int ch = 0; ch < channels; ++ch) {
            const std::uint32_t top = p[ch] * gx + p[ch + pixel] * fx;
            const std::uint32_t bot = p[row + ch] * gx + p[row + ch + pixel] * fx;
            acc[ch] += top * gy + bot * fy;
          }
        }
        const std::uint32_t n = static_cast<std::uint32_t>(e - b);
        const std::uint32_t half = n * 32768u;
        for (int ch = 0; ch < channels; ++ch) o[ch] = static_cast<std::uint8_t>((acc[ch] + half) / (n * 65536u));
      }
    }
    return out;
  }

  /// Renders; `gray` selects 8-bit gray (else BGR) output.
  cv::Mat render(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra, bool gray) {
    updateOcclusion(Vec3(wMc[0][3], wMc[1][3], wMc[2][3]));
    {
      // Drawn and read back into `buffer` (by glFinish) under the lock; the
      // buffer is this renderer's own, so what follows needs no lock.
      std::lock_guard<std::mutex> lock(glMutex());
      if (OSMesaGetCurrentContext() != ctx) makeCurrent();
      if (use_cube) {
        renderCube(wMc, extra);
      } else {
        const auto& p = camera.parameters();
        gl.Viewport(0, 0, buf_w, buf_h);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const double xmax = 1.05 * (std::max(p.u0 + 0.5, buf_w - 0.5 - p.u0) + std::abs(p.s)) / p.gx;
        const double ymax = 1.05 * std::max(p.v0 + 0.5, buf_h - 0.5 - p.v0) / p.gy;
        drawView(projectionFromK(p.gx, p.gy, p.s, p.u0, p.v0, buf_w, buf_h, opt.near_clip, opt.far_clip),
                 wMc.inverse(), xmax, ymax, extra);
        gl.Finish();
      }
    }
    if (use_cube) return resample(gray);
    cv::Mat out;
    const cv::Mat bgra(buf_h, buf_w, CV_8UC4, buffer.data());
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
  m.use_cube = !(camera.isPerspective() && camera.parameters().distortion.isZero());
  if (m.use_cube) {
    m.buildCubeTable();
    m.buf_w = m.buf_stride;
    m.buf_h = m.buf_rows;
  } else {
    m.buf_w = camera.width();
    m.buf_h = camera.height();
  }
  m.buffer.assign(static_cast<std::size_t>(m.buf_w) * m.buf_h * 4, 0);
  std::lock_guard<std::mutex> lock(glMutex());
  const int attribs[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx) throw std::runtime_error("OSMesaCreateContextAttribs failed");
  m.makeCurrent();
  m.gl.load();
  m.setupState();
  m.buildScene();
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
  impl_->release();
}

const CentralCamera& Renderer::camera() const { return impl_->camera; }
const RendererOptions& Renderer::options() const { return impl_->opt; }
int Renderer::cubeFaceSize() const { return impl_->use_cube ? impl_->face : 0; }
int Renderer::cubeFacesUsed() const {
  if (!impl_->use_cube) return 0;
  return static_cast<int>(std::count(impl_->face_used.begin(), impl_->face_used.end(), true));
}

// ---- renderView and its cache ----

namespace {

std::string materialKey(const Material& m) {
  return m.texture + "," + fmt(m.tile_width) + "," + fmt(m.tile_height) + "," + fmt(m.brightness);
}

std::string worldKey(const World& w) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& t : w.textures)
    os << "T" << t.name << ',' << t.file << ',' << t.generator << ',' << t.width << ',' << t.height << ','
       << t.seed << ',' << t.color_a[0] << ',' << t.color_a[1] << ',' << t.color_a[2] << ',' << t.color_b[0]
       << ',' << t.color_b[1] << ',' << t.color_b[2] << ',' << t.feature_scale << ',' << t.cells << ';';
  for (const auto& x : w.walls)
    os << "W" << x.a.x() << ',' << x.a.y() << ',' << x.b.x() << ',' << x.b.y() << ',' << x.height << ','
       << x.thickness << ',' << materialKey(x.material) << ';';
  auto hk = [&](const HorizontalSurface& h) {
    os << h.min.x() << ',' << h.min.y() << ',' << h.max.x() << ',' << h.max.y() << ',' << h.z << ','
       << materialKey(h.material) << ';';
  };
  os << "F";
  hk(w.floor);
  os << "C" << w.has_ceiling;
  hk(w.ceiling);
  for (const auto& p : w.posters)
    os << "P" << p.center.x() << ',' << p.center.y() << ',' << p.center.z() << ',' << p.facing << ','
       << p.width << ',' << p.height << ',' << materialKey(p.material) << ';';
  for (const auto& b : w.boxes)
    os << "B" << b.center.x() << ',' << b.center.y() << ',' << b.size.x() << ',' << b.size.y() << ','
       << b.size.z() << ',' << b.yaw << ',' << materialKey(b.material) << ';';
  for (const auto& l : w.lights)
    os << "L" << l.position.x() << ',' << l.position.y() << ',' << l.position.z() << ',' << l.intensity
       << ',' << l.range << ';';
  os << "A" << w.ambient;
  return os.str();
}

std::string cameraKey(const CentralCamera& c) {
  const auto& p = c.parameters();
  std::ostringstream os;
  os.precision(17);
  os << p.width << ',' << p.height << ',' << p.xi << ',' << p.gx << ',' << p.gy << ',' << p.s << ',' << p.u0
     << ',' << p.v0 << ',' << p.distortion.k1 << ',' << p.distortion.k2 << ',' << p.distortion.p1 << ','
     << p.distortion.p2 << ',' << p.has_elevation_limits << ',' << p.min_elevation << ',' << p.max_elevation;
  return os.str();
}

Renderer& cachedRenderer(const World& world, const CentralCamera& camera) {
  struct Entry {
    std::string key;
    std::unique_ptr<Renderer> renderer;
  };
  thread_local std::list<Entry> cache;
  const std::string key = worldKey(world) + "|" + cameraKey(camera);
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->key == key) {
      cache.splice(cache.begin(), cache, it);
      return *cache.front().renderer;
    }
  }
  auto r = std::make_unique<Renderer>(world, camera);
  cache.push_front(Entry{key, std::move(r)});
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
