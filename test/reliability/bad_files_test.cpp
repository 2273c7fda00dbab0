// Hand-made bad files for every loader (cameras in the three formats, worlds,
// paths, memories): each must give one InputError whose one-line message names the
// file (and the field where there is one); never a crash or another exception.
// Then the apps: with a bad file they exit with code 2, print exactly one line on
// stderr and leave an existing output untouched.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "memory/memory_fixtures.h"
#include "support/text_files.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

const fs::path kShare = VMNAV_TEST_SHARE_DIR;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "bad_files_scratch" / name;
  std::error_code ec;
  fs::remove_all(p, ec);
  fs::create_directories(p);
  return p;
}

using test::readText;
using test::writeText;

/// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Runs `load` and checks it throws one InputError naming `file` (its file name)
/// and `field` (when not empty), on one line.
void expectInputError(const std::function<void()>& load, const fs::path& file, const std::string& field = "") {
  try {
    load();
    ADD_FAILURE() << "loaded without error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.filename().string()), std::string::npos) << "message does not name the file: " << msg;
    if (!field.empty()) {
      EXPECT_NE(msg.find(field), std::string::npos) << "message does not name '" << field << "': " << msg;
    }
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
}

/// A fresh directory under the system's temporary directory, which every user
/// can reach: the build tree may sit below a directory closed to `nobody`
/// (then every file in it is unreachable, not just the unreadable one).
fs::path sharedScratchBase() { return fs::temp_directory_path() / ("vmnav_bad_files_" + std::to_string(getpid())); }

/// Removes the shared scratch directory when the test program exits.
struct SharedScratchCleanup {
  ~SharedScratchCleanup() {
    std::error_code ec;
    fs::remove_all(sharedScratchBase(), ec);
  }
} g_shared_scratch_cleanup;

fs::path sharedScratch(const std::string& name) {
  const fs::path base = sharedScratchBase();
  const fs::path p = base / name;
  std::error_code ec;
  fs::remove_all(p, ec);
  fs::create_directories(p);
  const fs::perms open = fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                         fs::perms::others_read | fs::perms::others_exec;
  fs::permissions(base, open);
  fs::permissions(p, open);
  return p;
}

/// Runs `load` as the unprivileged user `nobody` and checks it throws one
/// InputError naming `file`: root reads any file, so an unreadable file is only
/// unreadable to another user. As a non-root user, runs it in this process.
void expectInputErrorUnprivileged(const std::function<void()>& load, const fs::path& file) {
  if (geteuid() != 0) {
    expectInputError(load, file);
    return;
  }
  const pid_t pid = fork();
  ASSERT_GE(pid, 0) << "fork failed";
  if (pid == 0) {
    // Child: codes 0 (the expected error), 3 (loaded), 4 (message does not name
    // the file or is not one line), 5 (another exception), 6 (could not drop root).
    if (setgid(65534) != 0 || setuid(65534) != 0) _exit(6);
    try {
      load();
      _exit(3);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      _exit(msg.find(file.filename().string()) != std::string::npos && msg.find('\n') == std::string::npos ? 0 : 4);
    } catch (...) {
      _exit(5);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the unprivileged load died with signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "as nobody: 3 loaded, 4 message does not name " << file
                                    << " or is not one line, 5 not an InputError, 6 could not drop root";
}

/// The loaders under test, each taking a file path.
void loadCamera(const fs::path& p) { loadCameraRig(p.string()); }
void loadWorldFile(const fs::path& p) { loadWorld(p.string()); }
void loadPathsFile(const fs::path& p) { loadPaths(p.string()); }

/// The cases every file loader shares: empty, truncated, symlink loop, a directory
/// or an unreadable file in place of the file, a missing file.
void commonCases(const std::string& name, const fs::path& valid, const std::string& ext,
                 const std::function<void(const fs::path&)>& load) {
  const fs::path dir = scratch(name + "_common");
  const std::string text = readText(valid);
  ASSERT_FALSE(text.empty());
  ASSERT_NO_THROW(load(valid));
  {
    SCOPED_TRACE("empty");
    const fs::path f = dir / ("empty" + ext);
    writeText(f, "");
    expectInputError([&] { load(f); }, f);
  }
  {
    SCOPED_TRACE("truncated");
    const fs::path f = dir / ("truncated" + ext);
    // Cut inside the last flow sequence or XML element opened before two thirds
    // of the file, so that what remains is not itself a valid (shorter) file.
    std::size_t cut = text.find_last_of("[<", text.size() * 2 / 3);
    cut = cut == std::string::npos ? text.size() * 2 / 3 : cut + 3;
    writeText(f, text.substr(0, cut));
    expectInputError([&] { load(f); }, f);
  }
  {
    SCOPED_TRACE("binary garbage");
    const fs::path f = dir / ("garbage" + ext);
    std::string g;
    for (int i = 0; i < 4096; ++i) g.push_back(static_cast<char>((i * 7919) % 256));
    writeText(f, g);
    expectInputError([&] { load(f); }, f);
  }
  {
    SCOPED_TRACE("missing");
    const fs::path f = dir / ("missing" + ext);
    expectInputError([&] { load(f); }, f);
  }
  {
    SCOPED_TRACE("symlink loop");
    const fs::path a = dir / ("loop_a" + ext), b = dir / ("loop_b" + ext);
    fs::create_symlink(b.filename(), a);
    fs::create_symlink(a.filename(), b);
    expectInputError([&] { load(a); }, a);
  }
  {
    SCOPED_TRACE("directory instead of file");
    const fs::path f = dir / ("directory" + ext);
    fs::create_directories(f);
    expectInputError([&] { load(f); }, f);
  }
  {
    SCOPED_TRACE("unreadable");
    const fs::path f = sharedScratch(name + "_unreadable") / ("unreadable" + ext);
    writeText(f, text);
    fs::permissions(f, fs::perms::none);
    expectInputErrorUnprivileged([&] { load(f); }, f);
    fs::permissions(f, fs::perms::owner_all);
  }
}

/// Writes `text` as `name` in `dir` and checks `load` rejects it naming `field`.
void expectBad(const fs::path& dir, const std::string& name, const std::string& text, const std::string& field,
               const std::function<void(const fs::path&)>& load) {
  SCOPED_TRACE(name);
  const fs::path f = dir / name;
  writeText(f, text);
  expectInputError([&] { load(f); }, f, field);
}

// ===================================================================== cameras

TEST(BadFiles, VmnavCameraYaml) {
  const fs::path valid = kShare / "cameras" / "perspective.yaml";
  commonCases("camera_yaml", valid, ".yaml", loadCamera);
  const fs::path dir = scratch("camera_yaml");
  const std::string t = readText(valid);
  expectBad(dir, "type.yaml", replaced(t, "gx: 421.5", "gx: [1, 2]"), "gx", loadCamera);
  expectBad(dir, "text.yaml", replaced(t, "gx: 421.5", "gx: fast"), "gx", loadCamera);
  expectBad(dir, "width_float.yaml", replaced(t, "image_width: 640", "image_width: 640.5"), "image_width", loadCamera);
  expectBad(dir, "huge_width.yaml", replaced(t, "image_width: 640", "image_width: 1e308"), "image_width", loadCamera);
  expectBad(dir, "huge_gx.yaml", replaced(t, "gx: 421.5", "gx: 1e400"), "gx", loadCamera);
  expectBad(dir, "nan.yaml", replaced(t, "u0: 319.5", "u0: .nan"), "u0", loadCamera);
  expectBad(dir, "nan_rmc.yaml", replaced(t, "[0.10, 0.0, 0.30]", "[0.10, .nan, 0.30]"), "rMc", loadCamera);
  expectBad(dir, "short_rotation.yaml", replaced(t, "[0, 0, 1,  -1, 0, 0,  0, -1, 0]", "[0, 0, 1]"), "rotation",
            loadCamera);
  expectBad(dir, "version.yaml", replaced(t, "vmnav_camera: 1", "vmnav_camera: 7"), "vmnav_camera", loadCamera);
  // Unknown fields, at every level, are typos, not ignored.
  expectBad(dir, "unknown_top.yaml", t + "focus: 3\n", "focus", loadCamera);
  expectBad(dir, "unknown_intrinsics.yaml", replaced(t, "  gy: 421.5", "  fy: 421.5"), "intrinsics.fy", loadCamera);
  expectBad(dir, "unknown_rmc.yaml", replaced(t, "  translation:", "  translatoin:"), "rMc.translatoin", loadCamera);
  expectBad(dir, "missing_ref.yaml", "vmnav_camera: 1\nintrinsics_file: no_such_calibration.xml\n", "", loadCamera);
  {
    // The message names the missing referenced file.
    const fs::path f = dir / "missing_ref.yaml";
    expectInputError([&] { loadCamera(f); }, dir / "no_such_calibration.xml");
  }
}

TEST(BadFiles, VispXmlCamera) {
  const fs::path valid = kShare / "cameras" / "perspective_visp.xml";
  commonCases("camera_xml", valid, ".xml", loadCamera);
  const fs::path dir = scratch("camera_xml");
  const std::string t = readText(valid);
  const auto px_at = t.find("<px>");
  ASSERT_NE(px_at, std::string::npos);
  const std::string px = t.substr(px_at, t.find("</px>") - px_at + 5);
  expectBad(dir, "text.xml", replaced(t, px, "<px>fast</px>"), "", loadCamera);
  expectBad(dir, "huge.xml", replaced(t, px, "<px>1e400</px>"), "", loadCamera);
  expectBad(dir, "nan.xml", replaced(t, px, "<px>nan</px>"), "", loadCamera);
  expectBad(dir, "zero.xml", replaced(t, px, "<px>0</px>"), "", loadCamera);
  expectBad(dir, "no_camera.xml", "<?xml version=\"1.0\"?>\n<root></root>\n", "camera", loadCamera);
}

TEST(BadFiles, OmnidirCameraYaml) {
  const fs::path valid = kShare / "cameras" / "catadioptric_omnidir.yaml";
  commonCases("camera_omnidir", valid, ".yaml", loadCamera);
  const fs::path dir = scratch("camera_omnidir");
  const std::string t = readText(valid);
  const auto xi_at = t.find("xi:");
  ASSERT_NE(xi_at, std::string::npos);
  const std::string xi_line = t.substr(xi_at, t.find('\n', xi_at) - xi_at);
  const auto w_at = t.find("image_width:");
  ASSERT_NE(w_at, std::string::npos);
  const std::string w_line = t.substr(w_at, t.find('\n', w_at) - w_at);
  expectBad(dir, "nan_xi.yaml", replaced(t, xi_line, "xi: .nan"), "xi", loadCamera);
  expectBad(dir, "text_xi.yaml", replaced(t, xi_line, "xi: abc"), "xi", loadCamera);
  expectBad(dir, "huge_width.yaml", replaced(t, w_line, "image_width: 1e308"), "image_width", loadCamera);
  expectBad(dir, "inf_width.yaml", replaced(t, w_line, "image_width: 1e400"), "image_width", loadCamera);
  expectBad(dir, "no_xi.yaml", replaced(t, xi_line, ""), "xi", loadCamera);
}

// ====================================================================== worlds

TEST(BadFiles, World) {
  const fs::path valid = kShare / "worlds" / "default.yaml";
  commonCases("world", valid, ".yaml", loadWorldFile);
  const fs::path dir = scratch("world");
  const std::string t = readText(valid);
  expectBad(dir, "type.yaml", replaced(t, "ambient: 0.45", "ambient: [1]"), "ambient", loadWorldFile);
  expectBad(dir, "text.yaml", replaced(t, "ambient: 0.45", "ambient: bright"), "ambient", loadWorldFile);
  expectBad(dir, "nan.yaml", replaced(t, "x: 2.0, y: 1.3", "x: .nan, y: 1.3"), "spawn", loadWorldFile);
  expectBad(dir, "inf.yaml", replaced(t, "x: 2.0, y: 1.3", "x: 1e400, y: 1.3"), "spawn", loadWorldFile);
  expectBad(dir, "huge_texture.yaml", replaced(t, "size: [512, 512]", "size: [1e308, 512]"), "size", loadWorldFile);
  expectBad(dir, "missing_texture.yaml", replaced(t, "{file: klimt.png}", "{file: no_such_picture.png}"),
            "klimt", loadWorldFile);
  {
    const fs::path f = dir / "missing_texture.yaml";
    expectInputError([&] { loadWorldFile(f); }, "no_such_picture.png");
  }
}

// ======================================================================= paths

TEST(BadFiles, Paths) {
  const fs::path valid = kShare / "paths" / "default.yaml";
  commonCases("paths", valid, ".yaml", loadPathsFile);
  const fs::path dir = scratch("paths");
  const std::string t = readText(valid);
  expectBad(dir, "type.yaml", replaced(t, "speed: 0.2", "speed: {a: 1}"), "speed", loadPathsFile);
  expectBad(dir, "text.yaml", replaced(t, "speed: 0.2", "speed: quick"), "speed", loadPathsFile);
  expectBad(dir, "nan.yaml", replaced(t, "[[2.0, 1.3]", "[[.nan, 1.3]"), "waypoints", loadPathsFile);
  expectBad(dir, "inf.yaml", replaced(t, "[[2.0, 1.3]", "[[1e400, 1.3]"), "waypoints", loadPathsFile);
  expectBad(dir, "huge.yaml", replaced(t, "turn_radius: 0.8", "turn_radius: 1e308"), "", loadPathsFile);
  expectBad(dir, "one_waypoint.yaml", "paths:\n  - name: P\n    waypoints: [[0, 0]]\n", "waypoints", loadPathsFile);
  expectBad(dir, "no_paths.yaml", "something: else\n", "paths", loadPathsFile);
}

// ============================================================ shipped files

TEST(BadFiles, EveryShippedFileLoads) {
  // Unknown fields are errors: every file the project ships must still load.
  int files = 0;
  for (const auto& e : fs::directory_iterator(kShare / "cameras")) {
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(loadCameraRig(e.path().string()));
    ++files;
  }
  for (const auto& e : fs::directory_iterator(kShare / "worlds")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(loadWorld(e.path().string()));
    ++files;
  }
  for (const auto& e : fs::directory_iterator(kShare / "paths")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(loadPaths(e.path().string()));
    ++files;
  }
  EXPECT_GE(files, 12);
}

// ==================================================================== memories

/// A small valid memory saved at `dir` (2 paths, 3 key images).
void saveSmallMemory(const fs::path& dir) {
  const CameraRig rig = test::smallPinholeRig(96, 72, 70.0);
  saveMemory(test::texturedMemory(rig, {2, 1}), dir.string());
}

TEST(BadFiles, Memory) {
  const fs::path base = scratch("memory");
  const fs::path valid = base / "valid";
  saveSmallMemory(valid);
  ASSERT_NO_THROW(loadMemory(valid.string()));
  const std::string index = readText(valid / "memory.yaml");
  int n = 0;
  // A fresh copy of the valid memory, with `edit` applied; loading names `file`.
  auto bad = [&](const std::string& what, const std::function<void(const fs::path&)>& edit, const std::string& file,
                 const std::string& field = "") {
    SCOPED_TRACE(what);
    const fs::path m = base / ("case" + std::to_string(n++));
    fs::copy(valid, m, fs::copy_options::recursive);
    edit(m);
    expectInputError([&] { loadMemory(m.string()); }, file.empty() ? m : m / file, field);
  };
  auto index_as = [&](const std::string& text) { return [text](const fs::path& m) { writeText(m / "memory.yaml", text); }; };
  bad("empty index", index_as(""), "memory.yaml");
  bad("truncated index", index_as(index.substr(0, index.size() / 2)), "memory.yaml");
  bad("wrong version", index_as(replaced(index, "schema_version: 1", "schema_version: 99")), "memory.yaml",
      "schema_version");
  bad("wrong type", index_as(replaced(index, "schema_version: 1", "schema_version: [1]")), "memory.yaml",
      "schema_version");
  const auto dk_at = index.find("dk: ");
  ASSERT_NE(dk_at, std::string::npos);
  const std::string dk = index.substr(dk_at, index.find_first_of(",}\n", dk_at) - dk_at);
  bad("NaN dk", index_as(replaced(index, dk, "dk: .nan")), "memory.yaml", "dk");
  bad("infinite dk", index_as(replaced(index, dk, "dk: 1e400")), "memory.yaml", "dk");
  bad("huge dk", index_as(replaced(index, dk, "dk: -1e308")), "memory.yaml", "dk");
  bad("no index", [](const fs::path& m) { fs::remove(m / "memory.yaml"); }, "memory.yaml");
  bad("index is a directory", [](const fs::path& m) {
        fs::remove(m / "memory.yaml");
        fs::create_directory(m / "memory.yaml");
      }, "memory.yaml");
  bad("index symlink loop", [](const fs::path& m) {
        fs::remove(m / "memory.yaml");
        fs::create_symlink("loop", m / "memory.yaml");
        fs::create_symlink("memory.yaml", m / "loop");
      }, "memory.yaml");
  bad("missing key image", [](const fs::path& m) { fs::remove(m / "keys" / "000001.png"); }, "keys/000001.png");
  bad("missing features", [](const fs::path& m) { fs::remove(m / "features" / "000001.bin"); },
      "features/000001.bin");
  bad("missing camera", [](const fs::path& m) { fs::remove(m / "camera.yaml"); }, "camera.yaml");
  bad("wrong image size", [](const fs::path& m) {
        cv::imwrite((m / "keys" / "000001.png").string(), test::texturedImage(3, 64, 48));
      }, "keys/000001.png");
  bad("colour image", [](const fs::path& m) {
        cv::imwrite((m / "keys" / "000001.png").string(), cv::Mat(72, 96, CV_8UC3, cv::Scalar(1, 2, 3)));
      }, "keys/000001.png");
  bad("image not a PNG", [](const fs::path& m) { writeText(m / "keys" / "000001.png", "not a picture"); },
      "keys/000001.png");
  bad("truncated features", [](const fs::path& m) {
        const std::string f = readText(m / "features" / "000001.bin");
        writeText(m / "features" / "000001.bin", f.substr(0, f.size() / 2));
      }, "features/000001.bin");
  bad("image is a directory", [](const fs::path& m) {
        fs::remove(m / "keys" / "000001.png");
        fs::create_directory(m / "keys" / "000001.png");
      }, "keys/000001.png");
  bad("memory is a file", [](const fs::path& m) {
        fs::remove_all(m);
        writeText(m, "memory.yaml");
      }, "");
  {
    SCOPED_TRACE("unreadable image");
    const fs::path m = sharedScratch("memory_unreadable") / "memory";
    fs::copy(valid, m, fs::copy_options::recursive);
    fs::permissions(m / "keys" / "000001.png", fs::perms::none);
    expectInputErrorUnprivileged([&] { loadMemory(m.string()); }, m / "keys" / "000001.png");
  }
  {
    SCOPED_TRACE("memory inside a directory the user cannot search");
    const fs::path closed = sharedScratch("memory_closed") / "closed";
    fs::create_directories(closed);
    fs::copy(valid, closed / "memory", fs::copy_options::recursive);
    fs::permissions(closed, fs::perms::none);
    expectInputErrorUnprivileged([&] { loadMemory((closed / "memory").string()); }, closed / "memory");
    fs::permissions(closed, fs::perms::owner_all);
  }
}

// ======================================================================== apps

/// Every regular file under `root` (relative path → content); a plain file maps to
/// itself.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  if (fs::is_regular_file(root)) {
    s[""] = readText(root);
    return s;
  }
  for (const auto& e : fs::recursive_directory_iterator(root))
    s[fs::relative(e.path(), root).string()] = e.is_regular_file() ? readText(e.path()) : "<dir>";
  return s;
}

struct RunResult {
  int exit_code = -1;
  std::string err;
};

/// Runs `app args` (shell words, already quoted), capturing stderr.
RunResult runApp(const std::string& app, const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = "'" + app + "' " + args + " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readText(err);
  return r;
}

/// Runs the app and checks exit code 2, one stderr line naming `names` and that
/// `output` (an existing directory or file) is unchanged.
void expectBadInputRun(const std::string& app, const std::string& args, const fs::path& output,
                       const std::string& names, const fs::path& dir) {
  SCOPED_TRACE(fs::path(app).filename().string() + " " + args);
  const auto before = snapshot(output);
  ASSERT_FALSE(before.empty());
  const RunResult r = runApp(app, args, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(snapshot(output), before) << "the existing output was modified";
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class BadFilesApps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch("apps");
    memory_ = dir_ / "memory";
    saveSmallMemory(memory_);
    bad_yaml_ = dir_ / "bad.yaml";
    writeText(bad_yaml_, "ambient: [unterminated\n");
    bad_camera_ = dir_ / "bad_camera.yaml";
    writeText(bad_camera_, replaced(readText(kShare / "cameras" / "perspective.yaml"), "gx: 421.5", "gx: .nan"));
    bad_memory_ = dir_ / "bad_memory";
    fs::copy(memory_, bad_memory_, fs::copy_options::recursive);
    fs::remove(bad_memory_ / "keys" / "000001.png");
    run_ = dir_ / "run";
    fs::create_directories(run_);
    writeText(run_ / "summary.json", "{\"previous\": true}\n");
    writeText(run_ / "log.csv", "previous run\n");
  }
  fs::path dir_, memory_, bad_yaml_, bad_camera_, bad_memory_, run_;
};

#ifdef VMNAV_APP_TEACH
TEST_F(BadFilesApps, Teach) {
  const std::string app = VMNAV_APP_TEACH;
  expectBadInputRun(app, "--world " + q(bad_yaml_) + " --out " + q(memory_), memory_, "bad.yaml", dir_);
  expectBadInputRun(app, "--paths " + q(bad_yaml_) + " --out " + q(memory_), memory_, "bad.yaml", dir_);
  expectBadInputRun(app, "--camera " + q(bad_camera_) + " --out " + q(memory_), memory_, "bad_camera.yaml", dir_);
  expectBadInputRun(app, "--camera " + q(dir_ / "missing.xml") + " --out " + q(memory_), memory_, "missing.xml",
                    dir_);
  ASSERT_NO_THROW(loadMemory(memory_.string()));
}
#endif

#ifdef VMNAV_APP_NAVIGATE
TEST_F(BadFilesApps, Navigate) {
  const std::string app = VMNAV_APP_NAVIGATE;
  expectBadInputRun(app, "--world " + q(bad_yaml_) + " --memory " + q(memory_) + " --out " + q(run_), run_,
                    "bad.yaml", dir_);
  expectBadInputRun(app, "--memory " + q(bad_memory_) + " --out " + q(run_), run_, "000001.png", dir_);
  expectBadInputRun(app, "--memory " + q(dir_ / "no_memory") + " --out " + q(run_), run_, "no_memory", dir_);
  expectBadInputRun(app, "--memory " + q(memory_) + " --camera " + q(bad_camera_) + " --out " + q(run_), run_,
                    "bad_camera.yaml", dir_);
  const fs::path change = dir_ / "bad_change.yaml";
  writeText(change, "posters:\n  remove: [999]\n");
  expectBadInputRun(app, "--memory " + q(memory_) + " --world-change " + q(change) + " --out " + q(run_), run_,
                    "posters.remove[0]", dir_);
  expectBadInputRun(app, "--memory " + q(memory_) + " --world-change " + q(dir_ / "no_change.yaml") + " --out " +
                    q(run_), run_, "no_change.yaml", dir_);
}
#endif

#ifdef VMNAV_APP_MEMORY
TEST_F(BadFilesApps, Memory) {
  const std::string app = VMNAV_APP_MEMORY;
  const fs::path dot = dir_ / "graph.dot";
  writeText(dot, "digraph previous {}\n");
  for (const char* cmd : {"info", "validate"})
    expectBadInputRun(app, std::string(cmd) + " " + q(bad_memory_), memory_, "000001.png", dir_);
  expectBadInputRun(app, "graph " + q(bad_memory_) + " --out " + q(dot), dot, "000001.png", dir_);
}
#endif

#ifdef VMNAV_APP_SIM_VIEW
TEST_F(BadFilesApps, SimView) {
  const std::string app = VMNAV_APP_SIM_VIEW;
  const fs::path png = dir_ / "view.png";
  writeText(png, "previous image");
  expectBadInputRun(app, "--world " + q(bad_yaml_) + " --out " + q(png), png, "bad.yaml", dir_);
  expectBadInputRun(app, "--camera " + q(bad_camera_) + " --out " + q(png), png, "bad_camera.yaml", dir_);
}
#endif

#ifdef VMNAV_APP_WORLDGEN
TEST_F(BadFilesApps, Worldgen) {
  const std::string app = VMNAV_APP_WORLDGEN;
  const fs::path out = dir_ / "world";
  fs::create_directories(out);
  writeText(out / "world.yaml", "previous world\n");
  for (const char* seed : {"-3", "x", "18446744073709551616"})
    expectBadInputRun(app, std::string("--seed ") + seed + " --out " + q(out), out, "--seed", dir_);
  expectBadInputRun(app, "--style castle --out " + q(out), out, "castle", dir_);
  // The largest seed is a seed.
  EXPECT_EQ(runApp(app, "--seed 18446744073709551615 --style flat --out " + q(dir_ / "w2"), dir_).exit_code, 0);
  EXPECT_NO_THROW(loadWorld((dir_ / "w2" / "world.yaml").string()));
}
#endif

}  // namespace
}  // namespace vmnav
