#pragma once
/// @file
/// Naming the goal key image of a mission.

#include <string>

#include "vmnav/memory/localizer.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// Resolves a goal given as
/// - a key image id (`17`),
/// - a path and an index in it (`P1:4`, `P1:-1` for its last key image, `P1:mid`),
/// - an image file (localized in the memory; must be found with confidence).
/// Throws InputError naming `option` and the value when it names no key image.
int resolveGoal(const VisualMemory& memory, const std::string& spec, const LocalizerOptions& localizer = {},
                const std::string& option = "--goal");

/// The goal of a replay of recorded images when none is given: the last key image
/// of the path being replayed, which is the memory's path named like the replayed
/// directory `images_dir` (vmnav-teach --images names each path after its
/// directory), else the memory's only path. When neither determines it, throws
/// InputError for `option` asking for a goal and listing the memory's paths with
/// their numbers of key images.
int defaultReplayGoal(const VisualMemory& memory, const std::string& images_dir,
                      const std::string& option = "--goal");

}  // namespace vmnav
