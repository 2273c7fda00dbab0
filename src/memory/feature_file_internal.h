#pragma once
// Private: the feature file of a key image (`features/<id>.bin`, format in
// memory/memory_storage.h and docs/memory_format.md): keypoints, binary
// descriptors and the global descriptor, checked exactly on reading.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/memory/key_image.h"
#include "vmnav/tracking/key_features.h"

namespace vmnav {
namespace memory_internal {

/// The content of a feature file.
struct FeatureData {
  KeyFeatures features;  ///< keypoints and descriptors
  cv::Mat global;        ///< global descriptor (1 x g CV_32F), empty when g = 0
};

/// True on a little-endian host (the format's byte order, written as is).
bool hostIsLittleEndian();

/// The feature file of `key` (its id, features and global descriptor).
std::vector<std::uint8_t> encodeFeatures(const KeyImage& key);

/// Reads and checks the feature file `path` of key image `expected_id`. Throws
/// InputError naming the file and the field: missing or unreadable, truncated
/// header, wrong magic, another format version or key id, invalid descriptor
/// width, implausible counts, a size that does not match them, a bad checksum,
/// non-finite values.
FeatureData readFeatureFile(const std::filesystem::path& path, int expected_id);

}  // namespace memory_internal
}  // namespace vmnav
