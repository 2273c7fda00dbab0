// Furniture, pictures and windows of generated worlds (share/worlds/README.md,
// "Generated worlds"). Every box is kept at the clearance from the sampled
// paths; a candidate that does not fit is left out.
#include <algorithm>
#include <cstdio>

#include "sim/world_generator_internal.h"

namespace vmnav::internal {
namespace {

using Vec2 = Eigen::Vector2d;

Box makeBox(double cx, double cy, double sx, double sy, double sz, const std::string& tex, double tile = 1.0) {
  Box b;
  b.center = {mm(cx), mm(cy)};
  b.size = {mm(sx), mm(sy), mm(sz)};
  b.material.texture = tex;
  b.material.tile_width = b.material.tile_height = tile;
  return b;
}

/// An item that stands against a wall: footprint along the wall x depth, height.
struct Item {
  double len, depth, height;
  std::string tex;
};

/// The items of `style` that stand along walls; the same sizes every time, so
/// that repeated items are identical.
std::vector<Item> wallItems(WorldStyle style, const PaletteNames& t) {
  switch (style) {
    case WorldStyle::kOffice:
      return {{1.4, 0.7, 0.75, t.wood}, {1.0, 0.45, 1.2, t.metal}, {0.8, 0.45, 1.0, t.metal}, {1.8, 0.5, 1.9, t.books}};
    case WorldStyle::kCorridor: return {{1.6, 0.45, 0.45, t.wood}, {0.4, 0.4, 1.2, t.fabric}, {1.0, 0.45, 1.2, t.metal}};
    case WorldStyle::kLab: return {{2.0, 1.6, 2.2, t.machine}, {0.8, 0.5, 2.0, t.metal}, {2.0, 0.5, 2.1, t.load}};
    case WorldStyle::kFlat:
      return {{0.8, 0.3, 2.0, t.books}, {1.2, 0.6, 2.2, t.white}, {1.9, 0.85, 0.85, t.fabric}, {1.2, 0.45, 0.85, t.white}};
  }
  return {};
}

/// A wall face of a place: a point on it, its inward normal, its length.
struct Face {
  Vec2 a, inward;
  double len;
};

std::vector<Face> faces(const Place& p, double h) {
  const Vec2 lo = p.min + Vec2(h, h), hi = p.max - Vec2(h, h);
  std::vector<Face> f;
  // The wall towards the corridor (a room's doorway wall) carries no furniture.
  if (p.side >= 0 || p.kind != "room") f.push_back({{lo.x(), hi.y()}, {0, -1}, hi.x() - lo.x()});
  if (p.side <= 0 || p.kind != "room") f.push_back({{lo.x(), lo.y()}, {0, 1}, hi.x() - lo.x()});
  f.push_back({{lo.x(), lo.y()}, {1, 0}, hi.y() - lo.y()});
  f.push_back({{hi.x(), lo.y()}, {-1, 0}, hi.y() - lo.y()});
  return f;
}

/// The point `u` metres along face `f` (from its first corner), `d` metres in.
Vec2 along(const Face& f, double u, double d) {
  const Vec2 dir = f.inward.x() != 0 ? Vec2(0, 1) : Vec2(1, 0);
  return f.a + dir * u + f.inward * d;
}

double facing(const Face& f) { return std::round(std::atan2(f.inward.y(), f.inward.x()) * 180.0 / M_PI); }

void centrePiece(WorldStyle style, GenRng& rng, SceneBuilder& b, const Place& p,
                 const std::vector<PathSample>& samples, double c) {
  if (p.loop.size() < 2) return;
  Vec2 lo = p.loop[0], hi = p.loop[0];
  for (const Vec2& q : p.loop) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (p.kind == "zone" && p.side == 1) lo.y() = p.min.y() + 0.5;  // the lab's detour: the island north of the aisle
  const Vec2 mid = (lo + hi) / 2;
  Vec2 size = (hi - lo) - Vec2(2 * c + 0.2, 2 * c + 0.2);
  const Vec2 cap = style == WorldStyle::kFlat ? Vec2(1.6, 1.6) : Vec2(3.0, 1.6);
  size = size.cwiseMin(cap);
  if (size.minCoeff() < 0.4) return;
  std::string tex = b.tex.wood;
  double height = 0.74;
  if (style == WorldStyle::kLab) {
    tex = p.role == 1 ? b.tex.pallet : b.tex.metal;
    height = p.role == 1 ? 1.1 : 0.9;
  }
  if (style == WorldStyle::kFlat && rng.chance(0.5)) {  // a rug with a coffee table on it
    for (int k = 0; k < 4; ++k, size *= 0.85) {
      const Box rug = makeBox(mid.x(), mid.y(), size.x(), size.y(), 0.012, b.tex.rug, 1.6);
      if (samplesToBox(samples, rug) >= c) {
        b.world.boxes.push_back(rug);
        b.world.boxes.push_back(makeBox(mid.x(), mid.y(), 0.7, 0.6, 0.42, b.tex.wood));
        return;
      }
    }
    return;
  }
  if (style == WorldStyle::kLab && p.role == 1) {  // two identical pallets side by side
    for (int s : {-1, 1})
      placeBox(b, makeBox(mid.x() + s * 0.7, mid.y(), 1.2, 0.8, height, tex, 0.6), samples, c);
    return;
  }
  for (int k = 0; k < 5; ++k, size *= 0.85)
    if (placeBox(b, makeBox(mid.x(), mid.y(), size.x(), size.y(), height, tex), samples, c)) return;
}

}  // namespace

void furnish(WorldStyle style, GenRng& rng, SceneBuilder& b, const std::vector<Place>& places,
             const std::vector<PathSample>& samples, double c) {
  const double h = b.wall_thickness / 2;
  const std::vector<Item> items = wallItems(style, b.tex);
  for (const Place& p : places) {
    centrePiece(style, rng, b, p, samples, c);
    const std::vector<Face> fs = faces(p, h);
    const int tries = style == WorldStyle::kLab ? 14 : 8;
    for (int k = 0; k < tries; ++k) {
      const Face& f = fs[static_cast<std::size_t>(rng.integer(0, static_cast<int>(fs.size()) - 1))];
      const Item& it = items[static_cast<std::size_t>(rng.integer(0, static_cast<int>(items.size()) - 1))];
      if (f.len < it.len + 0.2) continue;
      const double u = mm(rng.uniform(it.len / 2 + 0.05, f.len - it.len / 2 - 0.05), 0.01);
      const Vec2 q = along(f, u, it.depth / 2 + 0.01);
      const bool x_wall = f.inward.x() == 0;
      placeBox(b, makeBox(q.x(), q.y(), x_wall ? it.len : it.depth, x_wall ? it.depth : it.len, it.height, it.tex),
               samples, c);
    }
  }
  if (style == WorldStyle::kLab) {  // shelving bays in rows south of the aisle, all alike; columns
    double x0 = 1e9, x1 = -1e9, y0 = 1e9;
    for (const Wall& w : b.world.walls) {
      x0 = std::min({x0, w.a.x(), w.b.x()});
      x1 = std::max({x1, w.a.x(), w.b.x()});
      y0 = std::min({y0, w.a.y(), w.b.y()});
    }
    for (double y : {y0 + h + 0.26, y0 / 2 - 0.25, y0 / 2 + 0.25})
      for (double x = x0 + 1.2; x + 1.0 < x1; x += 2.05)
        placeBox(b, makeBox(x, y, 2.0, 0.5, 2.1, b.tex.load, 2.0), samples, c, 0.0);
    const double aisle_y1 = places.size() > 2 ? places[2].min.y() : 3.0;
    for (double x = 3.0; x < x1 - 3.0; x += 6.5)
      for (double y : {-0.3, aisle_y1 + 0.3}) placeBox(b, makeBox(x, y, 0.3, 0.3, 4.0, b.tex.guard, 1.0), samples, c);
  }
  // Windows (the flat): bright glass over a radiator in the outer wall of each
  // visited room, all identical, with a light inside standing for the daylight.
  if (style == WorldStyle::kFlat) {
    for (const Place& p : places) {
      if (p.kind != "room") continue;
      const bool south = p.side < 0;
      const double y = south ? p.min.y() + h : p.max.y() - h, f = south ? 1.0 : -1.0;
      const double x = mm((p.min.x() + p.max.x()) / 2, 0.01);
      b.poster(x, y + f * 0.004, 1.55, south ? 90 : -90, 1.32, 1.42, b.tex.trim);
      b.poster(x, y + f * 0.006, 1.55, south ? 90 : -90, 1.2, 1.3, b.tex.glass, 1.6);
      b.poster(x, y + f * 0.004, 0.425, south ? 90 : -90, 1.0, 0.55, b.tex.radiator);
      b.light(x, y + f * 0.75, 1.55, 0.3, 2.0);
    }
  }
  // Pictures: few, high contrast; the first one twice, in two places.
  const int lo = style == WorldStyle::kCorridor ? 3 : 4, hi = style == WorldStyle::kCorridor ? 5 : 6;
  const int count = rng.integer(lo, hi);
  for (int i = 0; i < count; ++i) {
    const Place& p = places[static_cast<std::size_t>(i < 2 ? i : rng.integer(0, static_cast<int>(places.size()) - 1))];
    const std::vector<Face> fs = faces(p, h);
    const Face& f = fs[static_cast<std::size_t>(rng.integer(0, static_cast<int>(fs.size()) - 1))];
    const std::string& tex = b.tex.pictures[static_cast<std::size_t>(i < 2 ? 0 : 1 + (i - 2) % (b.tex.pictures.size() - 1))];
    const double w = style == WorldStyle::kLab ? 0.5 : rng.stepped(0.6, 1.0, 0.1), ht = mm(w * 0.75);
    if (f.len < w + 1.0) continue;
    const Vec2 q = along(f, mm(rng.uniform(w / 2 + 0.5, f.len - w / 2 - 0.5), 0.01), 0.006);
    b.poster(q.x(), q.y(), style == WorldStyle::kFlat ? 1.5 : 1.45, facing(f), w, ht, tex);
  }
}

}  // namespace vmnav::internal
