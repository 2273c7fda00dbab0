#pragma once
/// @file
/// A visual memory on disk (docs/design.md §5): a directory
///
///     MEMORY/
///       memory.yaml          index: schema version, camera file, descriptor options,
///                            paths, key images (odometry from the previous key
///                            image, dk), junctions. No absolute pose.
///       camera.yaml          the camera rig (saveCameraRig format)
///       keys/<id>.png        8-bit gray key images, ids zero-padded to 6 digits
///       features/<id>.bin    keypoints, binary descriptors and global descriptor
///
/// Feature file (little-endian): magic "VMNVFEAT", u32 format version (1), i32 key
/// id, u32 keypoint count n, u32 descriptor bytes per row, u32 global descriptor
/// length g, u64 FNV-1a checksum of the payload, then the payload: n keypoints
/// (f32 x, y, size, angle, response; i32 octave, class_id), n descriptor rows,
/// g f32 values. Sizes are checked exactly.

#include <functional>
#include <string>

#include "vmnav/memory/visual_memory.h"

namespace vmnav {

/// Schema version written to `memory.yaml` (field `schema_version`); loadMemory()
/// accepts exactly this version.
constexpr int kMemorySchemaVersion = 1;

/// Options of saveMemory().
struct SaveMemoryOptions {
  /// Replace an existing memory at the destination (only a directory holding a
  /// `memory.yaml`, or an empty one, is ever replaced).
  bool overwrite = true;
  /// Called after each file of the new memory has been written and flushed, with
  /// its path relative to the memory directory. An exception thrown from it aborts
  /// the save like an I/O failure would (used by tests to interrupt a save
  /// half-way): the temporary directory is removed and the previous memory is left
  /// untouched.
  std::function<void(const std::string& relative_path)> after_file_written;
};

/// Writes the memory atomically: everything goes to a sibling temporary directory
/// (named `.NAME.tmp-PID-N`), each file and directory is fsync'ed, then the
/// directory replaces the destination in one rename (an atomic exchange with an
/// existing memory, whose old copy is then deleted). A crash at any point leaves
/// either the old or the new memory complete (plus, at worst, a stale temporary
/// directory). Throws InputError when the memory cannot be saved (a key image
/// without image, no camera, a destination that is not a memory, I/O errors).
void saveMemory(const VisualMemory& memory, const std::string& dir, const SaveMemoryOptions& options = {});

/// Loads and validates a memory directory. Throws InputError naming the file, the
/// field and the value on any problem: unreadable or invalid YAML, wrong schema
/// version, missing or unreadable image or feature files, images of another size
/// than the camera's or not 8-bit gray, truncated or corrupt feature files
/// (sizes, checksum), descriptor shapes, duplicate ids, paths or junctions
/// referring to missing key images, key images in no path or in two, non-finite
/// numbers, non-positive plane distances.
VisualMemory loadMemory(const std::string& dir);

}  // namespace vmnav
