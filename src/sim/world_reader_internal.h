#pragma once
// Private: the readers of a scene file's entries (share/worlds/README.md), shared
// by the scene loader (world.cpp) and the world change loader (world_change.cpp)
// so that an entry reads the same in both. Each throws InputError naming the
// file, the field and the line.

#include <set>
#include <string>

#include "core/yaml_reader_internal.h"
#include "vmnav/sim/world.h"

namespace vmnav::internal {

/// `texture` (one of `textures`), `tile` and `brightness` of a surface entry.
Material readMaterial(const yamlio::YamlFile& f, const YAML::Node& n, const std::string& field,
                      const std::set<std::string>& textures);
/// A wall entry (`from`, `to`, `height`, `thickness`, material); the defaults
/// for the optional height and thickness (m).
Wall readWall(const yamlio::YamlFile& f, const YAML::Node& n, const std::string& field,
              const std::set<std::string>& textures, double default_height, double default_thickness);
/// A poster entry (`center`, `facing_deg`, `size`, material).
Poster readPoster(const yamlio::YamlFile& f, const YAML::Node& n, const std::string& field,
                  const std::set<std::string>& textures);
/// A box entry (`center`, `size`, `yaw_deg`, material).
Box readBox(const yamlio::YamlFile& f, const YAML::Node& n, const std::string& field,
            const std::set<std::string>& textures);
/// A light entry (`position`, `intensity`, `range`).
Light readLight(const yamlio::YamlFile& f, const YAML::Node& n, const std::string& field);

}  // namespace vmnav::internal
