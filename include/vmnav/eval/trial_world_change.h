#pragma once
/// @file
/// Changes of the world drawn per trial (docs/design.md §8, "Changed
/// worlds"): at each level, a share of the posters taken down and pairs of
/// posters swapped, a share of the boxes moved and turned (never onto the
/// taught paths), lights switched off or dimmed, and the ambient light lowered.
/// The draw uses its own random stream, seeded from the trial's, so every
/// other draw of the trial is the same at every level.

#include <cstdint>
#include <random>
#include <string>

#include "vmnav/eval/ground_truth.h"
#include "vmnav/sim/world.h"
#include "vmnav/sim/world_change.h"

namespace vmnav {

/// How much the building changed between teach and repeat.
enum class ChangeLevel {
  kNone,      ///< nothing (the default)
  kMild,      ///< see ChangeLevelSpec::of()
  kModerate,  ///< see ChangeLevelSpec::of()
  kStrong,    ///< see ChangeLevelSpec::of()
};

/// "none", "mild", "moderate" or "strong".
std::string toString(ChangeLevel level);
/// The level named `text` (as toString); InputError naming `option` otherwise.
ChangeLevel parseChangeLevel(const std::string& text, const std::string& option = "--changes");

/// What a level changes, in numbers (README, "A changed building").
struct ChangeLevelSpec {
  double posters_removed = 0.0;  ///< share of the posters taken down, in [0, 1]
  int poster_swaps = 0;          ///< pairs of the remaining posters that exchange pictures
  double boxes_moved = 0.0;      ///< share of the boxes moved, in [0, 1]
  double max_box_shift = 0.0;    ///< each moved by up to this on the floor (m)
  double max_box_turn = 0.0;     ///< and turned by up to ±this (rad)
  int lights_off = 0;            ///< lights switched off
  int lights_dimmed = 0;         ///< other lights dimmed, each to `dim_factor`
  double dim_factor = 1.0;       ///< intensity factor of a dimmed light, in [0, 1]
  double ambient_factor = 1.0;   ///< the ambient level multiplied by this, in [0, 1]
  /// A moved box keeps at least this from every pose of the taught paths (m):
  /// a box pushed onto a taught path makes the route impassable, which is a
  /// change no teach-and-repeat system can follow.
  double path_clearance = 0.45;
  /// The numbers of `level` (all zero for kNone).
  static ChangeLevelSpec of(ChangeLevel level);
};

/// The seed of trial `index`'s change in a run of base seed `seed` (a stream of
/// its own, not the trial's draw).
std::uint64_t changeSeed(std::uint64_t seed, int index);

/// Draws a change of `world` at `level` from `rng` (portable draws on its raw
/// output); `truth` gives the taught paths moved boxes must stay clear of. An
/// empty change for kNone. `source` of the result names the level.
WorldChange drawWorldChange(const World& world, const TeachGroundTruth& truth, ChangeLevel level,
                            std::mt19937_64& rng);

}  // namespace vmnav
