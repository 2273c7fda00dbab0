#include "sim/scene_builder_internal.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace vmnav {
namespace sim_internal {
namespace {
using Vec3 = Eigen::Vector3d;
}  // namespace

SceneBuilder::SceneBuilder(const World& world, const RendererOptions& options)
    : world_(world), opt_(options), gain_rng_(options.appearance_seed * 2654435761ULL + 7) {}

double SceneBuilder::surfaceGain() {
  if (opt_.surface_gain_sigma <= 0) return 1.0;
  return std::max(0.2, 1.0 + gain_rng_.gaussian(opt_.surface_gain_sigma));
}

Vec3 SceneBuilder::lightAt(const Vec3& p, const Vec3& n, double gain) const {
  double v = world_.ambient;
  for (const auto& l : world_.lights) {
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

/// A rectangle with bottom-left corner `o`, right and up unit vectors, size w x h
/// (m), texture repeats (tw, th) (m), subdivided into lighting cells.
void SceneBuilder::addFace(std::vector<SceneVertex>& out, const Vec3& o, const Vec3& R, const Vec3& U, double w,
                           double h, double tw, double th, double gain) const {
  const double cell = opt_.lighting_cell;
  const Vec3 n = R.cross(U).normalized();
  const int nu = std::max(1, static_cast<int>(std::ceil(w / cell)));
  const int nv = std::max(1, static_cast<int>(std::ceil(h / cell)));
  auto vert = [&](int i, int j) {
    const double a = w * i / nu, b = h * j / nv;
    const Vec3 p = o + R * a + U * b;
    const Vec3 c = lightAt(p, n, gain);
    return SceneVertex{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                       static_cast<float>(a / tw), static_cast<float>((h - b) / th),
                       static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const SceneVertex v00 = vert(i, j), v10 = vert(i + 1, j), v11 = vert(i + 1, j + 1), v01 = vert(i, j + 1);
      out.insert(out.end(), {v00, v10, v11, v00, v11, v01});
    }
}

/// addFace with the texture coordinates offset by (s0, t0) metres along R and
/// down U, so that adjacent pieces of one surface join seamlessly.
void SceneBuilder::addFaceTex(std::vector<SceneVertex>& out, const Vec3& o, const Vec3& R, const Vec3& U, double w,
                              double h, double tw, double th, double gain, double s0, double t0) const {
  const std::size_t first = out.size();
  addFace(out, o, R, U, w, h, tw, th, gain);
  const float ds = static_cast<float>(s0 / tw), dt = static_cast<float>(t0 / th);
  for (std::size_t i = first; i < out.size(); ++i) {
    out[i].s += ds;
    out[i].t += dt;
  }
}

/// The faces of a box standing on the floor (the bottom one only if asked).
void SceneBuilder::addBox(std::vector<SceneVertex>& out, const Vec3& c, const Vec3& ex, const Vec3& ey,
                          const Vec3& size, double tw, double th, double gain, bool bottom) const {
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

int SceneBuilder::textureIndex(const std::string& name) const {
  for (std::size_t i = 0; i < world_.textures.size(); ++i)
    if (world_.textures[i].name == name) return static_cast<int>(i);
  throw InputError(world_.source, "texture", "unknown texture '" + name + "'");
}

/// Moves the triangles `v` (when any) into a new item and clears `v`.
void SceneBuilder::addItem(SceneGeometry& scene, std::vector<SceneVertex>& v, int texture, bool poster) const {
  if (v.empty()) return;
  SceneItem it;
  it.texture = texture;
  it.poster = poster;
  it.lo = Vec3::Constant(1e300);
  it.hi = Vec3::Constant(-1e300);
  for (const SceneVertex& x : v) {
    const Vec3 p(x.x, x.y, x.z);
    it.lo = it.lo.cwiseMin(p);
    it.hi = it.hi.cwiseMax(p);
  }
  it.vertices = std::move(v);
  v.clear();
  scene.items.push_back(std::move(it));
}

void SceneBuilder::addWall(SceneGeometry& scene, const Wall& w) {
  const Vec3 ez(0, 0, 1);
  const int ti = textureIndex(w.material.texture);
  scene.tiled[ti] = scene.used[ti] = true;
  const double gain = w.material.brightness * surfaceGain();
  const Vec3 a(w.a.x(), w.a.y(), 0), b(w.b.x(), w.b.y(), 0);
  const double len = (b - a).norm();
  const Vec3 d = (b - a) / len;
  const Vec3 nl(-d.y(), d.x(), 0);
  const double t = w.thickness / 2;
  const double tw = w.material.tile_width, th = w.material.tile_height;
  // Long walls are split so that culling and sorting stay effective.
  const int pieces = std::max(1, static_cast<int>(std::ceil(len / 2.5)));
  std::vector<SceneVertex> g;
  for (int k = 0; k < pieces; ++k) {
    const double l0 = len * k / pieces, l1 = len * (k + 1) / pieces;
    const Vec3 pa = a + d * l0, pb = a + d * l1;
    // Left face (normal nl): texture runs from b towards a, like the right face from a to b.
    addFaceTex(g, pb + nl * t, -d, ez, l1 - l0, w.height, tw, th, gain, len - l1);
    addFaceTex(g, pa - nl * t, d, ez, l1 - l0, w.height, tw, th, gain, l0);
    addFaceTex(g, pa - nl * t + ez * w.height, d, nl, l1 - l0, w.thickness, tw, th, gain, l0);  // top
    if (k == 0) addFace(g, a + nl * t, -nl, ez, w.thickness, w.height, tw, th, gain);  // cap at a (normal -d)
    if (k == pieces - 1) addFace(g, b - nl * t, nl, ez, w.thickness, w.height, tw, th, gain);  // cap at b
    addItem(scene, g, ti, false);
  }
}

void SceneBuilder::addHorizontal(SceneGeometry& scene, const HorizontalSurface& s, bool up) {
  const int ti = textureIndex(s.material.texture);
  scene.tiled[ti] = scene.used[ti] = true;
  const double gain = s.material.brightness * surfaceGain();
  const double chunk = 2.0;
  const int nx = std::max(1, static_cast<int>(std::ceil((s.max.x() - s.min.x()) / chunk)));
  const int ny = std::max(1, static_cast<int>(std::ceil((s.max.y() - s.min.y()) / chunk)));
  const double tw = s.material.tile_width, th = s.material.tile_height;
  std::vector<SceneVertex> g;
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
      addItem(scene, g, ti, false);
    }
}

SceneGeometry SceneBuilder::build() {
  SceneGeometry scene;
  const std::size_t nt = world_.textures.size();
  scene.tiled.assign(nt, false);
  scene.used.assign(nt, false);
  const Vec3 ez(0, 0, 1);
  for (const auto& w : world_.walls) addWall(scene, w);
  addHorizontal(scene, world_.floor, true);
  if (world_.has_ceiling) addHorizontal(scene, world_.ceiling, false);
  std::vector<SceneVertex> g;
  for (const auto& bx : world_.boxes) {
    const int ti = textureIndex(bx.material.texture);
    scene.tiled[ti] = scene.used[ti] = true;
    const double gain = bx.material.brightness * surfaceGain();
    const Vec3 ex(std::cos(bx.yaw), std::sin(bx.yaw), 0), ey(-std::sin(bx.yaw), std::cos(bx.yaw), 0);
    addBox(g, Vec3(bx.center.x(), bx.center.y(), 0), ex, ey, bx.size, bx.material.tile_width,
           bx.material.tile_height, gain);
    addItem(scene, g, ti, false);
  }
  for (const auto& p : world_.posters) {
    const int ti = textureIndex(p.material.texture);
    scene.used[ti] = true;
    const double gain = p.material.brightness * surfaceGain();
    const Vec3 n(std::cos(p.facing), std::sin(p.facing), 0);
    const Vec3 R = ez.cross(n);
    const Vec3 o = p.center - R * (p.width / 2) - ez * (p.height / 2);
    addFace(g, o, R, ez, p.width, p.height, p.width, p.height, gain);
    addItem(scene, g, ti, true);
  }
  return scene;
}

std::vector<SceneVertex> SceneBuilder::extraBoxes(const std::vector<RenderBox>& boxes) const {
  std::vector<SceneVertex> v;
  for (const auto& b : boxes) {
    const Vec3 c(b.wMb[0][3], b.wMb[1][3], b.wMb[2][3] - b.size.z() / 2);
    const Vec3 ex(b.wMb[0][0], b.wMb[1][0], b.wMb[2][0]), ey(b.wMb[0][1], b.wMb[1][1], b.wMb[2][1]);
    std::vector<SceneVertex> bv;
    addBox(bv, c, ex, ey, b.size, 0.4, 0.4, 1.0, true);
    const float k = static_cast<float>(std::clamp(b.gray, 0.0, 255.0) / 255.0);
    for (auto& x : bv) x.r = x.g = x.b = k * (0.7f + 0.3f * x.r);
    v.insert(v.end(), bv.begin(), bv.end());
  }
  return v;
}

cv::Mat extraBoxPattern() {
  cv::Mat pat(64, 64, CV_8UC3);
  cv::RNG rng(99);
  cv::Mat small(8, 8, CV_8U);
  rng.fill(small, cv::RNG::UNIFORM, 150, 256);
  cv::Mat big;
  cv::resize(small, big, cv::Size(64, 64), 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(big, pat, cv::COLOR_GRAY2BGR);
  return pat;
}

}  // namespace sim_internal
}  // namespace vmnav
