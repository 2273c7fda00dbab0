#pragma once
// Private: the index of a memory directory, `memory.yaml` (docs/memory_format.md):
// writing it, and reading it with every cross-check that needs no image or
// feature file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/global_descriptor.h"
#include "vmnav/memory/junction.h"
#include "vmnav/memory/key_image.h"
#include "vmnav/memory/visual_memory.h"

namespace vmnav {
namespace memory_internal {

/// The index file of a memory directory.
constexpr const char* kIndexFile = "memory.yaml";
/// The camera file of a memory directory.
constexpr const char* kCameraFile = "camera.yaml";

/// The file stem of key image `id`: its id zero-padded to 6 digits.
std::string keyFileStem(int id);

/// The text of `memory.yaml` for `memory` (numbers with 17 significant digits).
std::string indexYaml(const VisualMemory& memory);

/// A key image as the index gives it, before its files are read.
struct IndexedKeyImage {
  KeyImage key;                        ///< every field but the image, features and global descriptor
  YAML::Node node;                     ///< its entry, for error lines
  std::string field;                   ///< `key_images[i]`
  std::filesystem::path image, features;  ///< its files
};

/// A path as the index gives it.
struct IndexedPath {
  int id = 0;                        ///< path id
  std::string name;                  ///< may be empty
  std::vector<std::size_t> members;  ///< indices into MemoryIndex::keys, in path order
};

/// `memory.yaml` read and cross-checked, with its camera loaded.
struct MemoryIndex {
  std::string file;                             ///< the index file's path
  CameraRig rig;                                ///< from the camera file
  GlobalDescriptorOptions descriptor_options;   ///< validated
  std::vector<IndexedKeyImage> keys;            ///< in index order
  std::unordered_map<int, std::size_t> by_id;   ///< key image id -> index into keys
  std::vector<IndexedPath> paths;               ///< in index order
  std::vector<Junction> junctions;              ///< in index order
};

/// Reads `dir/memory.yaml` and the camera file it names. Throws InputError naming
/// the file, the field, the value and the line: missing index, invalid YAML,
/// schema version, unknown fields, types, file names leaving the directory,
/// descriptor options, ids, path membership and order, junction ends.
MemoryIndex readMemoryIndex(const std::filesystem::path& dir);

}  // namespace memory_internal
}  // namespace vmnav
