// The world generator's texture palette (share/worlds/README.md, "Generated
// worlds"): each surface gets the contrast of the hand-made realistic worlds,
// which was set against real photographs. Paint: two colours 6 grey levels
// apart (or one plain colour); floors 12 levels; veneer 19-30; pictures high
// contrast but few.
#include <array>

#include "sim/world_generator_internal.h"

namespace vmnav::internal {
namespace {

using Rgb = std::array<double, 3>;

Rgb shade(const Rgb& c, double d) { return {c[0] + d, c[1] + d, c[2] + d}; }

/// Picks one of `options`.
template <class T, std::size_t N>
const T& pick(GenRng& rng, const std::array<T, N>& options) {
  return options[static_cast<std::size_t>(rng.integer(0, static_cast<int>(N) - 1))];
}

/// Matt paint: `noise` of two colours 6 levels apart with blobs of about 1 m, or
/// (one draw in four) a plain `solid`.
void paint(SceneBuilder& b, GenRng& rng, const std::string& name, const Rgb& base) {
  const Rgb c = shade(base, rng.integer(-4, 4));
  if (rng.chance(0.25))
    b.texture(name, "solid", 1, 64, 64, c, c);
  else
    b.texture(name, "noise", rng.raw() % 100000, 1024, 512, c, shade(c, -6), 2.0);
}

}  // namespace

void addPalette(WorldStyle style, GenRng& rng, SceneBuilder& b) {
  PaletteNames& n = b.tex;
  // Walls: off-white, cream or light grey; an accent of pale green, blue, warm grey or yellow.
  static const std::array<Rgb, 4> whites{{{226, 222, 212}, {216, 214, 198}, {232, 229, 222}, {222, 222, 220}}};
  static const std::array<Rgb, 4> accents{{{198, 208, 192}, {204, 214, 222}, {200, 194, 186}, {226, 218, 180}}};
  const Rgb wall = pick(rng, whites);
  n.paint = "paint";
  paint(b, rng, n.paint, wall);
  n.accent = "accent";
  paint(b, rng, n.accent, pick(rng, accents));
  n.lintel = "lintel";
  b.texture(n.lintel, "solid", 1, 64, 64, shade(wall, -3), shade(wall, -3));
  n.ceiling = "ceiling";
  b.texture(n.ceiling, "noise", rng.raw() % 100000, 512, 512, {236, 236, 232}, {226, 226, 222},
            style == WorldStyle::kLab ? 1.0 : 0.2);
  // Floors, 12 grey levels between the two colours.
  n.floor = "floor";
  switch (style) {
    case WorldStyle::kOffice: {  // carpet tiles: a fine grain of 2-8 mm
      static const std::array<Rgb, 3> carpets{{{118, 120, 128}, {120, 116, 110}, {104, 112, 110}}};
      const Rgb c = pick(rng, carpets);
      b.texture(n.floor, "noise", rng.raw() % 100000, 512, 512, c, shade(c, -12), 0.06);
      break;
    }
    case WorldStyle::kCorridor: {  // smooth vinyl: a faint cloud, no grain
      static const std::array<Rgb, 3> vinyls{{{166, 164, 158}, {150, 156, 160}, {170, 160, 146}}};
      const Rgb c = pick(rng, vinyls);
      b.texture(n.floor, "noise", rng.raw() % 100000, 256, 256, c, shade(c, -12), 4.0);
      break;
    }
    case WorldStyle::kLab: {  // concrete: sand and pores of 2-13 mm
      static const std::array<Rgb, 2> concretes{{{150, 150, 146}, {160, 156, 150}}};
      const Rgb c = pick(rng, concretes);
      b.texture(n.floor, "noise", rng.raw() % 100000, 512, 512, c, shade(c, -12), 0.1);
      break;
    }
    case WorldStyle::kFlat: {  // oak-look laminate, planks of 19 cm x 1.28 m
      static const std::array<Rgb, 3> oaks{{{180, 145, 104}, {170, 150, 124}, {150, 120, 90}}};
      const Rgb c = pick(rng, oaks);
      b.texture(n.floor, "wood", rng.raw() % 100000, 1024, 1024, c, shade(c, -12), 0.753);
      break;
    }
  }
  // Doors: veneer leaves (30 levels) or white painted ones (4 levels); plain frames and handles.
  n.door = "door";
  if (style == WorldStyle::kFlat)
    b.texture(n.door, "noise", rng.raw() % 100000, 256, 512, {238, 237, 232}, {234, 233, 228}, 1.0);
  else
    b.texture(n.door, "wood", rng.raw() % 100000, 256, 512, {196, 164, 124}, {166, 134, 96}, 1.5);
  n.frame = "frame";
  const double f = style == WorldStyle::kFlat ? 242 : rng.integer(120, 150);
  b.texture(n.frame, "solid", 1, 64, 64, {f, f, f - 2}, {f, f, f - 2});
  n.handle = "handle";
  b.texture(n.handle, "solid", 1, 16, 16, {205, 205, 210}, {205, 205, 210});
  n.trim = "trim";
  b.texture(n.trim, "solid", 1, 16, 16, {242, 241, 236}, {242, 241, 236});
  // Furniture: veneer 19-25 levels, painted steel 8, fabric 10, white fronts 4, books 44.
  static const std::array<Rgb, 3> woods{{{206, 178, 140}, {198, 162, 118}, {124, 90, 64}}};
  const Rgb w = pick(rng, woods);
  n.wood = "wood";
  b.texture(n.wood, "wood", rng.raw() % 100000, 512, 512, w, shade(w, -rng.integer(19, 25)), 1.0);
  n.metal = "metal";
  b.texture(n.metal, "noise", rng.raw() % 100000, 256, 256, {186, 188, 190}, {178, 180, 182}, 0.5);
  n.fabric = "fabric";
  b.texture(n.fabric, "noise", rng.raw() % 100000, 256, 256, {98, 106, 120}, {88, 96, 110}, 0.05);
  n.white = "white";
  b.texture(n.white, "noise", rng.raw() % 100000, 256, 256, {238, 238, 236}, {234, 234, 232}, 1.0);
  n.books = "books";
  b.texture(n.books, "wood", rng.raw() % 100000, 512, 512, {176, 150, 120}, {122, 106, 100}, 0.2);
  if (style == WorldStyle::kFlat) {
    n.rug = "rug";
    b.texture(n.rug, "noise", rng.raw() % 100000, 512, 512, {160, 132, 110}, {128, 104, 88}, 0.3);
    n.glass = "window";
    b.texture(n.glass, "noise", rng.raw() % 100000, 128, 128, {252, 252, 252}, {236, 240, 244}, 1.0);
    n.radiator = "radiator";
    b.texture(n.radiator, "checker", 1, 64, 8, {238, 238, 234}, {224, 224, 220}, 1.0, 32);
  }
  if (style == WorldStyle::kLab) {
    n.machine = "machine";  // hammer paint, 6 levels
    b.texture(n.machine, "noise", rng.raw() % 100000, 256, 256, {170, 176, 172}, {164, 170, 166}, 0.3);
    n.load = "cartons";     // shelving loads: a checker of two shades, 9 levels
    b.texture(n.load, "checker", 1, 64, 64, {176, 150, 112}, {167, 141, 103}, 1.0, 2);
    n.pallet = "pallet";
    b.texture(n.pallet, "wood", rng.raw() % 100000, 256, 256, {190, 160, 120}, {160, 130, 95}, 0.6);
    n.guard = "guard";      // column guards: yellow and black bands
    b.texture(n.guard, "checker", 1, 8, 64, {220, 180, 40}, {40, 40, 40}, 1.0, 16);
  }
  // Pictures: two photographs and two or three generated prints (shapes, 112-209
  // levels apart); the first one drawn is hung twice.
  b.fileTexture("klimt", "klimt.png");
  b.fileTexture("solvay", "solvay.png");
  n.pictures = {"klimt", "solvay"};
  static const std::array<std::pair<Rgb, Rgb>, 4> prints{{{{235, 230, 215}, {150, 110, 70}},
                                                          {{240, 240, 240}, {30, 60, 140}},
                                                          {{250, 250, 245}, {40, 40, 40}},
                                                          {{245, 245, 240}, {160, 60, 50}}}};
  const int nprints = rng.integer(2, 3);
  for (int i = 0; i < nprints; ++i) {
    const auto& p = prints[static_cast<std::size_t>((i + rng.integer(0, 3)) % 4)];
    const std::string name = "print" + std::to_string(i + 1);
    b.texture(name, "shapes", rng.raw() % 100000, 512, 384, p.first, p.second, 0.5);
    n.pictures.push_back(name);
  }
  // The twice-hung picture first.
  std::swap(n.pictures[0], n.pictures[static_cast<std::size_t>(rng.integer(0, 1))]);
}

}  // namespace vmnav::internal
