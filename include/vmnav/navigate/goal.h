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

}  // namespace vmnav
