#pragma once
// Private: writing a directory atomically (docs/memory_format.md, "How a memory is
// saved"): everything goes to a temporary sibling, each file and directory is
// fsync'ed, then one rename puts it in place, an atomic exchange when a previous
// copy exists. A crash leaves the previous or the new directory complete, plus at
// worst a stale temporary one.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vmnav {
namespace internal {

/// What writeDirectoryAtomically() may replace and which subdirectories it makes.
struct AtomicDirectoryOptions {
  /// Replace an existing destination (else it is an error).
  bool overwrite = true;
  /// An existing destination is replaced only when it is empty or holds this
  /// file (e.g. "memory.yaml").
  std::string marker_file;
  /// What the destination is, for the refusal message (e.g. "a visual memory").
  std::string kind;
  /// Subdirectories created first, in order, and fsync'ed last, in order.
  std::vector<std::string> subdirectories;
};

/// The temporary directory being filled.
class AtomicDirectory {
 public:
  /// `destination` the directory to write, `temporary` its temporary sibling.
  AtomicDirectory(std::filesystem::path destination, std::filesystem::path temporary)
      : destination_(std::move(destination)), temporary_(std::move(temporary)) {}

  /// The directory that will be replaced (normalized, without trailing slash).
  const std::filesystem::path& destination() const { return destination_; }
  /// The temporary directory (`.NAME.tmp-PID-N` beside the destination).
  const std::filesystem::path& temporary() const { return temporary_; }
  /// `relative` inside the temporary directory.
  std::filesystem::path operator/(const std::string& relative) const { return temporary_ / relative; }

  /// Writes `n` bytes to the file `relative`, fsync'ed. Throws InputError.
  void writeFile(const std::string& relative, const std::uint8_t* data, std::size_t n) const;
  /// Flushes a file that was written into the temporary directory by other code.
  void syncFile(const std::string& relative) const;

 private:
  std::filesystem::path destination_, temporary_;
};

/// Writes directory `dir` atomically: checks the destination (throws InputError
/// for one that exists and is not a directory, or may not be replaced), creates
/// the temporary sibling and its subdirectories, calls `fill` to write the
/// files, fsyncs the subdirectories and the temporary directory, moves it into
/// place (renameat2 RENAME_EXCHANGE over an existing copy, whose old content is
/// then deleted; without it, the old copy goes aside to `.NAME.old-PID` and is
/// moved back if the second rename fails), and fsyncs the parent. Any exception
/// removes the temporary directory and leaves the destination untouched; a
/// std::filesystem error becomes InputError(dir, "", "save failed: ...").
void writeDirectoryAtomically(const std::string& dir, const AtomicDirectoryOptions& options,
                              const std::function<void(const AtomicDirectory&)>& fill);

}  // namespace internal
}  // namespace vmnav
