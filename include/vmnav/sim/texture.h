#pragma once
/// @file
/// Texture images of a world: image files and deterministic procedural patterns.

#include <opencv2/core.hpp>

#include "vmnav/sim/world.h"

namespace vmnav {

/// The image of a texture, 8-bit BGR (OpenCV order). Procedural textures are
/// generated deterministically from the spec (same spec, same pixels); files are
/// read from disk. Results are cached per process (thread-safe); the returned Mat
/// shares the cached pixels and must not be modified.
/// Throws InputError when a file cannot be read or the generator is unknown.
cv::Mat textureImage(const TextureSpec& spec);

/// The names of the procedural generators ("noise", "brick", ...).
const std::vector<std::string>& textureGenerators();

}  // namespace vmnav
