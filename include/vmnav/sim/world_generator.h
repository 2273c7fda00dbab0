#pragma once
/// @file
/// Generated realistic worlds: a scene and its taught paths drawn from a seed, in
/// one of four styles after the hand-made realistic worlds of `share/worlds/`
/// (office, corridor, lab, flat). The same options always give the same world.
/// Documented in `share/worlds/README.md`, "Generated worlds".

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// The kind of interior a generated world imitates.
enum class WorldStyle {
  kOffice,    ///< a corridor with rooms off it through wide door openings, one room possibly dim
  kCorridor,  ///< a long corridor (>= 30 m) with repeated identical doors between two lobbies
  kLab,       ///< one hall: shelving rows, a main aisle, machines round a workbench, goods-in
  kFlat,      ///< a hallway with rooms through 0.85-0.9 m doorways, furniture, rugs, bright windows
};

/// "office", "corridor", "lab" or "flat".
std::string worldStyleName(WorldStyle style);
/// The style named `name` (as worldStyleName); throws InputError naming `option` otherwise.
WorldStyle parseWorldStyle(const std::string& name, const std::string& option = "style");

/// What to generate.
struct WorldGeneratorOptions {
  WorldStyle style = WorldStyle::kOffice;  ///< kind of interior
  std::uint64_t seed = 1;                  ///< every random choice follows from it
  /// Least total length of the taught paths (m); layouts are drawn again until met.
  double min_total_length = 40.0;
  /// Draws of a whole layout before giving up (a draw is rejected when a path
  /// misses its clearance or the total length is short).
  int max_attempts = 200;
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// A doorway of a generated world: an opening in a wall that paths cross straight
/// on its centre line.
struct GeneratedDoorway {
  Eigen::Vector2d center{0, 0};  ///< the opening's centre on the wall line (m)
  Eigen::Vector2d normal{0, 1};  ///< unit normal of the wall (either side)
  double half_width = 0.45;      ///< half the clear opening, between the linings or jambs (m)
  double half_depth = 0.06;      ///< half the depth of the linings or jambs across the wall (m)
};

/// The generated scene, its paths, and what they were built to satisfy.
struct GeneratedWorld {
  WorldGeneratorOptions options;           ///< what it was generated from
  World world;                             ///< the scene (World::validate passes)
  std::vector<TaughtPath> paths;           ///< chained: each ends on the next one's start pose, the last on the first's
  std::vector<GeneratedDoorway> doorways;  ///< every opening the paths cross
  std::vector<std::string> rooms;          ///< names of the places the paths visit, e.g. "room A (dim)"
  /// Least distance of the paths to walls and boxes outside the doorways (m).
  double clearance = 0.5;
  /// Near a doorway (within `doorway_zone` of its centre) the least distance is
  /// this instead (m): the half opening of a narrow doorway less a margin.
  double doorway_clearance = 0.4;
  double doorway_zone = 1.0;  ///< radius round a doorway's centre where `doorway_clearance` applies (m)
  Eigen::Vector2d size{0, 0}; ///< extent of the walls' bounding box (m)
  int attempts = 1;           ///< layouts drawn until one passed
  std::string world_yaml;     ///< the scene file's text (share/worlds/README.md format)
  std::string paths_yaml;     ///< the path file's text (share/paths/README.md format)
  /// Total length of the paths' reference curves (m).
  double totalLength() const;
  /// A few lines: style, seed, size, rooms, each path's length, the total.
  std::string report() const;
};

/// Generates a world and its paths. Throws InputError for bad options, or when
/// no layout passes in `max_attempts` draws. Deterministic: the same options give
/// byte-identical `world_yaml` and `paths_yaml` on every platform (the random
/// draws use the raw output of std::mt19937_64).
GeneratedWorld generateWorld(const WorldGeneratorOptions& options);

}  // namespace vmnav
