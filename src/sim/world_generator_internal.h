#pragma once
// Private parts of the world generator (include/vmnav/sim/world_generator.h):
// the portable random draws, the scene under construction, the layouts and the
// clearance check shared by them.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "vmnav/sim/world_generator.h"

namespace vmnav::internal {

/// Draws from std::mt19937_64 mapped from its raw 64-bit output, so that the
/// same seed gives the same values with every standard library.
class GenRng {
 public:
  explicit GenRng(std::uint64_t seed) : g_(seed) {}
  /// In [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(g_() >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }
  /// In [lo, hi], rounded to a multiple of `step` (m).
  double stepped(double lo, double hi, double step) {
    const double inv = std::round(1.0 / step);
    return std::round(uniform(lo, hi) * inv) / inv;
  }
  /// In [lo, hi] (inclusive).
  int integer(int lo, int hi) {
    return lo + static_cast<int>(g_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  /// True with probability `p`.
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  /// One raw output (for texture seeds).
  std::uint64_t raw() { return g_(); }

 private:
  std::mt19937_64 g_;
};

/// `v` rounded to `step` (m): every coordinate the generator writes is a
/// multiple of 1 mm, so that the written file loads back equal.
/// The result is the double nearest to the decimal it prints as.
inline double mm(double v, double step = 0.001) {
  const double inv = std::round(1.0 / step);
  return std::round(v * inv) / inv;
}
/// Degrees to radians as loadWorld converts them.
inline double deg(double d) { return d * (M_PI / 180.0); }

/// Texture names of one generated world, chosen by addPalette().
struct PaletteNames {
  std::string paint, accent, lintel, floor, ceiling, door, frame, handle, trim;
  std::vector<std::string> pictures;  ///< distinct pictures, the first one hung twice
  std::string wood, metal, fabric, white, books, rug, glass, radiator, machine, load, pallet, guard;
};

/// The scene under construction, its doorways and the places the paths visit.
struct SceneBuilder {
  World world;
  std::vector<GeneratedDoorway> doorways;
  std::vector<std::string> rooms;
  PaletteNames tex;
  double wall_height = 2.5;
  double wall_thickness = 0.1;
  /// A wall from `a` to `b` of the builder's height and thickness.
  void wall(double ax, double ay, double bx, double by, const std::string& texture);
  /// A box standing on the floor, axis-aligned (m).
  void box(double cx, double cy, double sx, double sy, double sz, const std::string& texture, double tile = 1.0);
  /// A poster centred at (x, y, z), facing `facing_deg` (m, degrees).
  void poster(double x, double y, double z, double facing_deg, double w, double h, const std::string& texture,
              double brightness = 1.0);
  /// A light at (x, y, z) (m).
  void light(double x, double y, double z, double intensity, double range);
  /// A procedural texture.
  void texture(const std::string& name, const std::string& generator, std::uint64_t seed, int w, int h,
               std::array<double, 3> a, std::array<double, 3> b, double scale = 1.0, int cells = 8);
  /// A texture from an image file of share/textures/.
  void fileTexture(const std::string& name, const std::string& file);
};

/// Chooses the world's textures (paint, floor, doors, furniture, pictures) for
/// `style` and declares them in `b.world`.
void addPalette(WorldStyle style, GenRng& rng, SceneBuilder& b);

/// One place the paths visit, in the canonical frame of the layout (see
/// world_generator_layout.cpp): a room behind a doorway, a lobby at a corridor
/// end, or an open zone of the lab hall.
struct Place {
  std::string name;        ///< e.g. "room B (north, 6.4 m x 4.8 m)"
  std::string kind;        ///< "room", "lobby" or "zone"
  Eigen::Vector2d min{0, 0}, max{0, 0};  ///< the place's floor, wall lines (m)
  std::vector<Eigen::Vector2d> loop;     ///< the visit's waypoints inside (m)
  bool dim = false;        ///< no light of its own
  int role = 0;            ///< 0: start place, 1: far end, 2: visited on the way back
  int side = 0;            ///< -1: south of the corridor, +1: north, 0: at an end
};

/// Builds the walls, doorways, lights and the chained paths of `style`, and
/// lists the visited places in `places`. Returns false when the draw does not
/// fit (the caller draws again).
bool buildLayout(WorldStyle style, GenRng& rng, SceneBuilder& b, std::vector<TaughtPath>& paths,
                 std::vector<Place>& places);

/// Furniture, pictures, shut doors and windows of `style`, kept at `clearance`
/// from the sampled paths.
void furnish(WorldStyle style, GenRng& rng, SceneBuilder& b, const std::vector<Place>& places,
             const std::vector<PathSample>& samples, double clearance);

/// Splits a closed tour (front() == back()) at `cuts` (indices into `tour`, the
/// first 0, the last tour.size() - 1) into the chained paths P0, P1, ... with
/// arcs of `turn_radius` (m), driven at 0.2 m/s.
std::vector<TaughtPath> splitTour(const std::vector<Eigen::Vector2d>& tour, const std::vector<std::size_t>& cuts,
                                  double turn_radius);

/// A point on the lane (y = a.y()) between two turn points `a` and `b` on it:
/// the middle, x to 1 cm.
inline Eigen::Vector2d laneCut(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return {mm((a.x() + b.x()) / 2, 0.01), mm(a.y())};
}

/// Samples of every path's reference curve, every `spacing` metres.
std::vector<PathSample> samplePaths(const std::vector<TaughtPath>& paths, double spacing = 0.02);

/// Least distance from `p` to the box's footprint (m; 0 inside).
double distanceToBox(const Eigen::Vector2d& p, const Box& box);
/// Least distance from `p` to the wall's footprint (a rectangle of its thickness, m).
double distanceToWall(const Eigen::Vector2d& p, const Wall& wall);

/// Least distance of `samples` to the box (m).
double samplesToBox(const std::vector<PathSample>& samples, const Box& box);

/// Checks every sample against every wall and box: at least `clearance` away,
/// or within `zone` of a doorway's centre at least `doorway_clearance` away and,
/// between its linings, on its centre line and square to the wall. Returns an
/// empty string when it holds, else what fails first.
std::string clearanceProblem(const World& world, const std::vector<GeneratedDoorway>& doorways,
                             const std::vector<PathSample>& samples, double clearance, double doorway_clearance,
                             double zone);

/// Adds `box` unless it comes closer than `clearance` to `samples` or overlaps a
/// box already placed (with `gap` between them, m). Returns whether it was added.
bool placeBox(SceneBuilder& b, const Box& box, const std::vector<PathSample>& samples, double clearance,
              double gap = 0.05);

}  // namespace vmnav::internal
