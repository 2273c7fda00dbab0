#pragma once
/// @file
/// A change of a world between teach and repeat (share/worlds/README.md,
/// "World changes"): posters removed, added or swapped, boxes moved, added or
/// removed, lights switched off, dimmed or added, the ambient level changed,
/// walls removed or added (doors opened or closed). A change file names the
/// world's entries by their index in the scene file's lists and uses the
/// world's textures. It is applied at navigate time (`vmnav-navigate
/// --world-change FILE`); the memory was taught in the world as it was.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vmnav/sim/world.h"

namespace vmnav {

/// A box moved by a change.
struct BoxMove {
  int index = -1;               ///< in World::boxes
  Eigen::Vector2d by{0, 0};     ///< translation on the floor (m)
  double turn = 0.0;            ///< rotation about its centre (rad, counter-clockwise)
};

/// A light dimmed by a change.
struct LightDim {
  int index = -1;       ///< in World::lights
  double factor = 1.0;  ///< its intensity multiplied by this, in [0, 1]
};

/// Everything a change file can say. Indices refer to the unchanged world's lists.
struct WorldChange {
  std::string source;                            ///< file it was read from (informative)
  std::vector<int> remove_posters;               ///< taken down
  std::vector<std::pair<int, int>> swap_posters; ///< two posters exchange their pictures (materials)
  std::vector<Poster> add_posters;               ///< hung
  std::vector<int> remove_boxes;                 ///< taken away
  std::vector<BoxMove> move_boxes;               ///< moved
  std::vector<Box> add_boxes;                    ///< brought in
  std::vector<int> lights_off;                   ///< switched off (intensity 0)
  std::vector<LightDim> dim_lights;              ///< dimmed
  std::vector<Light> add_lights;                 ///< added
  std::optional<double> ambient;                 ///< the new ambient level (dimensionless, >= 0)
  std::vector<int> remove_walls;                 ///< removed (a door opened)
  std::vector<Wall> add_walls;                   ///< added (a door closed)
  /// Nothing is changed.
  bool empty() const;
};

/// Reads a change file for `world`: unknown fields, indices outside the world's
/// lists, an entry both removed and changed, an index removed twice, unknown
/// textures and bad values throw InputError naming the file, the field and the
/// line.
WorldChange loadWorldChange(const std::string& path, const World& world);

/// `world` with `change` applied: indexed changes (moves, dims, swaps, lights
/// off) first, then the removals, then the additions (appended). Throws
/// InputError (naming `change.source`) for an index outside the world's lists;
/// the result passes World::validate().
World applyWorldChange(const World& world, const WorldChange& change);

}  // namespace vmnav
