// Errors, data directory, atomic output directories.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/core/output_dir.h"
#include "support/working_directory.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "core_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

using vmnav::test::WorkingDirectory;

/// The message of the InputError `f` throws ("" and a test failure when it throws none).
template <typename F>
std::string inputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}
}  // namespace

TEST(InputError, NamesFileFieldAndValue) {
  InputError e("cam.yaml:3", "gx", "must be positive, got " + formatValue(std::nan("")));
  EXPECT_EQ(std::string(e.what()), "cam.yaml:3: field 'gx': must be positive, got nan");
  EXPECT_EQ(e.file(), "cam.yaml:3");
  EXPECT_EQ(e.field(), "gx");
  EXPECT_EQ(formatValue(INFINITY), "inf");
  EXPECT_EQ(formatValue(-INFINITY), "-inf");
}

TEST(DataDir, ResolvesPresetsAndRejectsMissing) {
  EXPECT_TRUE(fs::is_directory(dataDir()));
  const std::string cam = resolveDataFile("perspective", "cameras", ".yaml");
  EXPECT_TRUE(fs::is_regular_file(cam));
  EXPECT_THROW(resolveDataFile("no_such_camera", "cameras", ".yaml"), InputError);
  EXPECT_THROW(resolveDataFile("/no/such/dir/file.yaml", "cameras"), InputError);
}

// A bare name is a preset whatever the working directory holds; a name with a
// '/' or an extension is a path; a directory is never taken for a file.
TEST(DataDir, BareNamesArePresetsWhateverTheWorkingDirectoryHolds) {
  const fs::path dir = scratch("cwd_presets");
  fs::create_directory(dir / "perspective");
  fs::create_directory(dir / "default");
  std::ofstream(dir / "catadioptric") << "a regular file named like a preset\n";
  std::ofstream(dir / "robot.yaml") << "camera: robot\n";
  std::ofstream(dir / "my_world") << "no preset of this name\n";
  std::ofstream(dir / "my_paths.yaml") << "paths: []\n";
  fs::create_directory(dir / "no_preset_dir");
  const fs::path share = dataDir();
  ASSERT_TRUE(share.is_absolute()) << share;
  WorkingDirectory cwd(dir);

  // Presets, with a directory or a file of that name in the way.
  EXPECT_EQ(fs::path(resolveDataFile("perspective", "cameras", ".yaml")), share / "cameras" / "perspective.yaml");
  EXPECT_EQ(fs::path(resolveDataFile("catadioptric", "cameras", ".yaml")), share / "cameras" / "catadioptric.yaml");
  EXPECT_EQ(fs::path(resolveDataFile("default", "worlds", ".yaml")), share / "worlds" / "default.yaml");
  EXPECT_EQ(fs::path(resolveDataFile("default", "paths", ".yaml")), share / "paths" / "default.yaml");

  // A path to a directory: an InputError naming it, never the preset.
  for (const std::string name : {"./perspective", "perspective/", "./default"}) {
    const std::string msg = inputErrorOf([&] { resolveDataFile(name, "cameras", ".yaml"); });
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  }
  {
    const std::string msg = inputErrorOf([&] { resolveDataFile((dir / "perspective").string(), "cameras", ".yaml"); });
    EXPECT_NE(msg.find((dir / "perspective").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  }

  // Explicit paths to files.
  EXPECT_EQ(resolveDataFile("./robot.yaml", "cameras", ".yaml"), "./robot.yaml");
  EXPECT_EQ(resolveDataFile("robot.yaml", "cameras", ".yaml"), "robot.yaml");
  EXPECT_EQ(resolveDataFile("./robot", "cameras", ".yaml"), "./robot.yaml");
  EXPECT_EQ(resolveDataFile((dir / "robot.yaml").string(), "cameras", ".yaml"), (dir / "robot.yaml").string());
  EXPECT_EQ(resolveDataFile("./catadioptric", "cameras", ".yaml"), "./catadioptric");
  // A bare file name with an extension: the working directory's, else the data directory's.
  EXPECT_EQ(resolveDataFile("my_paths.yaml", "paths", ".yaml"), "my_paths.yaml");
  EXPECT_EQ(fs::path(resolveDataFile("default.yaml", "worlds", ".yaml")), share / "worlds" / "default.yaml");

  // A bare name without a preset: a regular file of the working directory still
  // works (also with the extension added), a directory never does.
  EXPECT_EQ(resolveDataFile("my_world", "worlds", ".yaml"), "./my_world");
  EXPECT_EQ(resolveDataFile("my_paths", "paths", ".yaml"), "./my_paths.yaml");
  {
    const std::string msg = inputErrorOf([] { resolveDataFile("no_preset_dir", "worlds", ".yaml"); });
    EXPECT_NE(msg.find("no_preset_dir"), std::string::npos) << msg;
    EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  }
  {
    const std::string msg = inputErrorOf([] { resolveDataFile("no_such_world", "worlds", ".yaml"); });
    EXPECT_NE(msg.find("no_such_world"), std::string::npos) << msg;
    EXPECT_NE(msg.find((share / "worlds").string()), std::string::npos) << msg;
  }
  EXPECT_THROW(resolveDataFile("", "worlds", ".yaml"), InputError);

  EXPECT_FALSE(isPathName("perspective"));
  EXPECT_FALSE(isPathName("catadioptric_omnidir"));
  EXPECT_TRUE(isPathName("./perspective"));
  EXPECT_TRUE(isPathName("perspective/"));
  EXPECT_TRUE(isPathName("perspective.yaml"));
  EXPECT_TRUE(isPathName("calib.xml"));
}

TEST(OutputDir, ReplacesOnlyOnCommit) {
  const fs::path base = scratch("outdir");
  const std::string dir = (base / "run").string();
  fs::create_directories(dir);
  std::ofstream(dir + "/old.txt") << "previous";
  {
    OutputDir out(dir);
    std::ofstream(out.file("new.txt")) << "new";
    // Not committed: the previous content stays, the partial one goes away.
  }
  EXPECT_TRUE(fs::exists(dir + "/old.txt"));
  EXPECT_FALSE(fs::exists(dir + "/new.txt"));
  EXPECT_FALSE(fs::exists(dir + ".partial"));
  {
    OutputDir out(dir);
    std::ofstream(out.file("new.txt")) << "new";
    EXPECT_TRUE(fs::exists(dir + "/old.txt"));  // still intact while writing
    out.commit();
  }
  EXPECT_FALSE(fs::exists(dir + "/old.txt"));
  EXPECT_TRUE(fs::exists(dir + "/new.txt"));
  EXPECT_FALSE(fs::exists(dir + ".old"));
  std::ofstream(base / "afile") << "x";
  EXPECT_THROW(OutputDir((base / "afile").string()), InputError);
}
