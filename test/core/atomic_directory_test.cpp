// The atomic directory writer of core: a new directory appears complete, an
// existing one is replaced only when it is empty or holds the marker file, and a
// failure while filling leaves the previous content and no temporary directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "core/atomic_directory_internal.h"
#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

using internal::AtomicDirectory;
using internal::AtomicDirectoryOptions;
using internal::writeDirectoryAtomically;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "atomic_directory_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

AtomicDirectoryOptions options() {
  AtomicDirectoryOptions o;
  o.marker_file = "index.txt";
  o.kind = "a test directory";
  o.subdirectories = {"a", "b"};
  return o;
}

/// Fills the directory with a/x.bin and index.txt holding `text`.
void fill(const AtomicDirectory& out, const std::string& text) {
  EXPECT_TRUE(fs::is_directory(out / "a"));
  EXPECT_TRUE(fs::is_directory(out / "b"));
  out.writeFile("a/x.bin", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  write(out / "index.txt", text);
  out.syncFile("index.txt");
}

/// Number of entries of `dir` (temporary siblings included).
int entries(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicDirectory, WritesThenReplacesAPreviousCopy) {
  const fs::path parent = scratch("replace");
  const fs::path dir = parent / "d";
  writeDirectoryAtomically(dir.string(), options(), [](const AtomicDirectory& out) { fill(out, "one"); });
  EXPECT_EQ(read(dir / "index.txt"), "one");
  EXPECT_EQ(read(dir / "a" / "x.bin"), "one");
  write(dir / "stale.txt", "old");
  // A trailing slash names the same directory.
  writeDirectoryAtomically(dir.string() + "/", options(), [&](const AtomicDirectory& out) {
    EXPECT_EQ(out.destination(), dir);
    EXPECT_EQ(out.temporary().parent_path(), parent);
    fill(out, "two");
  });
  EXPECT_EQ(read(dir / "a" / "x.bin"), "two");
  EXPECT_FALSE(fs::exists(dir / "stale.txt"));  // replaced, not merged
  EXPECT_EQ(entries(parent), 1);                 // no temporary left
}

TEST(AtomicDirectory, RefusesWhatItMayNotReplace) {
  const fs::path parent = scratch("refuse");
  const fs::path other = parent / "other";
  fs::create_directories(other);
  write(other / "precious.txt", "keep");
  EXPECT_THROW(writeDirectoryAtomically(other.string(), options(), [](const AtomicDirectory& out) { fill(out, "x"); }),
               InputError);
  EXPECT_EQ(read(other / "precious.txt"), "keep");
  write(parent / "file", "f");
  EXPECT_THROW(writeDirectoryAtomically((parent / "file").string(), options(),
                                        [](const AtomicDirectory& out) { fill(out, "x"); }),
               InputError);
  AtomicDirectoryOptions keep = options();
  keep.overwrite = false;
  const fs::path dir = parent / "d";
  writeDirectoryAtomically(dir.string(), keep, [](const AtomicDirectory& out) { fill(out, "one"); });
  EXPECT_THROW(writeDirectoryAtomically(dir.string(), keep, [](const AtomicDirectory& out) { fill(out, "two"); }),
               InputError);
  EXPECT_EQ(read(dir / "index.txt"), "one");
  // An empty directory may be replaced.
  const fs::path empty = parent / "empty";
  fs::create_directories(empty);
  writeDirectoryAtomically(empty.string(), options(), [](const AtomicDirectory& out) { fill(out, "e"); });
  EXPECT_EQ(read(empty / "index.txt"), "e");
  EXPECT_EQ(entries(parent), 4);
}

TEST(AtomicDirectory, AFailureLeavesThePreviousCopy) {
  const fs::path parent = scratch("failure");
  const fs::path dir = parent / "d";
  writeDirectoryAtomically(dir.string(), options(), [](const AtomicDirectory& out) { fill(out, "one"); });
  EXPECT_THROW(writeDirectoryAtomically(dir.string(), options(),
                                        [](const AtomicDirectory& out) {
                                          fill(out, "two");
                                          throw std::runtime_error("interrupted");
                                        }),
               std::runtime_error);
  EXPECT_EQ(read(dir / "index.txt"), "one");
  EXPECT_EQ(entries(parent), 1);
  // A file system error becomes an InputError naming the destination.
  try {
    writeDirectoryAtomically(dir.string(), options(), [](const AtomicDirectory& out) {
      fs::create_directory(out / "a" / "missing" / "deeper");
    });
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("save failed"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), dir.string());
  }
  EXPECT_EQ(read(dir / "index.txt"), "one");
  EXPECT_EQ(entries(parent), 1);
}

}  // namespace
}  // namespace vmnav
