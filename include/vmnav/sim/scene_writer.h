#pragma once
/// @file
/// Writes a World and taught paths as YAML text in the formats that loadWorld
/// and loadPaths read (share/worlds/README.md, share/paths/README.md).

#include <string>
#include <vector>

#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// The scene file of `world`, headed by `comment` (each line prefixed with "# ").
/// Numbers are written with at most 4 decimals (m, degrees, colour levels), so a
/// world whose values are multiples of 0.1 mm (and angles whole degrees) loads
/// back equal, file textures aside (the loader resolves their path). Texture
/// files are written by their file name only.
std::string worldToYaml(const World& world, const std::string& comment = "");

/// The path file of `paths`, headed by `comment`; same number format.
std::string pathsToYaml(const std::vector<TaughtPath>& paths, const std::string& comment = "");

/// `value` with at most 4 decimals, trailing zeros dropped ("2", "0.125", "-3.5").
std::string formatYamlNumber(double value);

}  // namespace vmnav
