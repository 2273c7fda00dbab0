#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "support/working_directory.h"

namespace vmnav {
namespace {

namespace fs = std::filesystem;

/// A scratch directory removed at the end of each test.
class CameraFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(VMNAV_TEST_BINARY_DIR) /
           ("camera_files_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  fs::path dir_;
};

/// Loads `path` with `load` and checks the InputError message names every string in `needles`.
template <typename F>
void expectInputError(F load, const std::string& path, const std::vector<std::string>& needles) {
  try {
    load(path);
    ADD_FAILURE() << path << ": no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(fs::path(path).filename().string()), std::string::npos) << "file not named: " << msg;
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": wrong exception type: " << e.what();
  }
}

std::string vispXml(const std::string& px, const std::string& u0, bool with_size = true) {
  return std::string("<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>cam</name>\n") +
         (with_size ? "    <image_width>640</image_width>\n    <image_height>480</image_height>\n" : "") +
         "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>" + px +
         "</px>\n      <py>420</py>\n      <u0>" + u0 + "</u0>\n      <v0>239.5</v0>\n    </model>\n  </camera>\n</root>\n";
}

std::string omnidirYaml(const std::string& fx, const std::string& cx, const std::string& xi, bool with_width = true) {
  return std::string("%YAML:1.0\n---\n") + (with_width ? "image_width: 640\n" : "") +
         "image_height: 640\n"
         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ " +
         fx + ", 0., " + cx +
         ", 0., 173.2, 319.5, 0., 0., 1. ]\n"
         "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n   data: [ 0., 0., 0., 0. ]\n"
         "xi: " +
         xi + "\n";
}

std::string vmnavYaml(const std::string& gx, const std::string& xi, const std::string& u0, bool with_height = true) {
  return std::string("vmnav_camera: 1\nname: t\nintrinsics:\n  image_width: 640\n") +
         (with_height ? "  image_height: 480\n" : "") + "  xi: " + xi + "\n  gx: " + gx +
         "\n  gy: 420\n  u0: " + u0 + "\n  v0: 239.5\nrMc:\n  translation: [0.1, 0, 0.3]\n  rotation: [0, 0, 1, -1, 0, 0, 0, -1, 0]\n";
}

// ViSP's XML parser reports the camera it found on stdout; the loader keeps
// stdout for the apps' report, and leaves std::cout working afterwards.
TEST_F(CameraFiles, VispXmlLoadsWithoutWritingToStdout) {
  const std::string path = write("quiet.xml", vispXml("421.5", "319.5"));
  ::testing::internal::CaptureStdout();
  const CentralCamera v = loadVispXmlCamera(path);
  std::cout << "after";
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(out, "after");
  EXPECT_TRUE(std::cout.good());
  EXPECT_DOUBLE_EQ(v.parameters().gx, 421.5);
}

TEST_F(CameraFiles, GoodFilesLoad) {
  const CentralCamera v = loadVispXmlCamera(write("good.xml", vispXml("421.5", "319.5")));
  EXPECT_DOUBLE_EQ(v.parameters().gx, 421.5);
  EXPECT_EQ(v.width(), 640);
  const CentralCamera o = loadOmnidirCamera(write("good_omni.yaml", omnidirYaml("173.2", "319.5", "0.9")));
  EXPECT_DOUBLE_EQ(o.xi(), 0.9);
  const CameraRig r = loadCameraRig(write("good_rig.yaml", vmnavYaml("421.5", "0.0", "319.5")));
  EXPECT_DOUBLE_EQ(r.camera.parameters().gx, 421.5);
  EXPECT_DOUBLE_EQ(r.rMc[0][3], 0.1);
  // A saved rig loads back identically.
  const std::string saved = (dir_ / "saved.yaml").string();
  saveCameraRig(r, saved);
  const CameraRig back = loadCameraRig(saved);
  EXPECT_DOUBLE_EQ(back.camera.parameters().u0, r.camera.parameters().u0);
  EXPECT_EQ(back.rMc, r.rMc);
}

TEST_F(CameraFiles, BadVispXml) {
  auto load = [](const std::string& p) { return loadVispXmlCamera(p); };
  expectInputError(load, write("neg_focal.xml", vispXml("-400", "319.5")), {"gx", "-400"});
  expectInputError(load, write("zero_focal.xml", vispXml("0", "319.5")), {"px", "0"});  // rejected by ViSP itself
  expectInputError(load, write("nan_focal.xml", vispXml("nan", "319.5")), {"gx", "nan"});
  expectInputError(load, write("pp_outside.xml", vispXml("420", "900")), {"u0", "900"});
  expectInputError(load, write("no_size.xml", vispXml("420", "319.5", false)), {"image_width"});
  expectInputError(load, write("not_camera.xml", "<?xml version=\"1.0\"?>\n<root><other/></root>\n"), {"camera"});
  auto rig = [](const std::string& p) { return loadCameraRig(p); };
  expectInputError(rig, write("neg_focal_rig.xml", vispXml("-400", "319.5")), {"gx", "-400"});
}

TEST_F(CameraFiles, BadOmnidirYaml) {
  auto load = [](const std::string& p) { return loadOmnidirCamera(p); };
  expectInputError(load, write("zero_fx.yaml", omnidirYaml("0.", "319.5", "1.0")), {"gx", "0"});
  expectInputError(load, write("nan_fx.yaml", omnidirYaml(".nan", "319.5", "1.0")), {"nan"});
  expectInputError(load, write("neg_xi.yaml", omnidirYaml("173.2", "319.5", "-0.5")), {"xi", "-0.5"});
  expectInputError(load, write("nan_xi.yaml", omnidirYaml("173.2", "319.5", ".nan")), {"xi", "nan"});
  expectInputError(load, write("pp_outside.yaml", omnidirYaml("173.2", "700.", "1.0")), {"u0", "700"});
  expectInputError(load, write("no_width.yaml", omnidirYaml("173.2", "319.5", "1.0", false)), {"image_width"});
  std::string no_xi = omnidirYaml("173.2", "319.5", "1.0");
  no_xi = no_xi.substr(0, no_xi.find("xi:"));
  expectInputError(load, write("no_xi.yaml", no_xi), {"xi"});
  auto rig = [](const std::string& p) { return loadCameraRig(p); };
  expectInputError(rig, write("neg_xi_rig.yaml", omnidirYaml("173.2", "319.5", "-0.5")), {"xi", "-0.5"});
}

TEST_F(CameraFiles, BadVmnavYaml) {
  auto load = [](const std::string& p) { return loadCameraRig(p); };
  expectInputError(load, write("neg_gx.yaml", vmnavYaml("-1", "0.0", "319.5")), {"gx", "-1"});
  expectInputError(load, write("zero_gx.yaml", vmnavYaml("0", "0.0", "319.5")), {"gx", "0"});
  expectInputError(load, write("nan_gx.yaml", vmnavYaml(".nan", "0.0", "319.5")), {"gx", "nan"});
  expectInputError(load, write("nan_xi.yaml", vmnavYaml("420", ".nan", "319.5")), {"xi", "nan"});
  expectInputError(load, write("neg_xi.yaml", vmnavYaml("420", "-0.2", "319.5")), {"xi", "-0.2"});
  expectInputError(load, write("pp_outside.yaml", vmnavYaml("420", "0.0", "1000")), {"u0", "1000"});
  expectInputError(load, write("pp_negative.yaml", vmnavYaml("420", "0.0", "-3")), {"u0", "-3"});
  expectInputError(load, write("no_height.yaml", vmnavYaml("420", "0.0", "319.5", false)), {"image_height"});
  expectInputError(load, write("text_gx.yaml", vmnavYaml("abc", "0.0", "319.5")), {"gx", "abc"});
  expectInputError(load, write("empty.yaml", ""), {});
  expectInputError(load, write("not_camera.yaml", "foo: 1\n"), {"vmnav_camera"});
  // Several bad fields: every one is named.
  expectInputError(load, write("many.yaml", vmnavYaml("-5", "-1", "2000")), {"gx", "-5", "xi", "-1", "u0", "2000"});
}

TEST_F(CameraFiles, MissingFileAndPresets) {
  EXPECT_THROW(loadCameraRig((dir_ / "does_not_exist.yaml").string()), InputError);
  EXPECT_THROW(loadCameraRig(dir_.string()), InputError);  // a directory
  for (const char* preset : {"perspective", "catadioptric"}) {
    const CameraRig r = loadCameraRig(preset);
    EXPECT_GT(r.camera.width(), 0) << preset;
    EXPECT_EQ(r.camera.isPerspective(), std::string(preset) == "perspective");
  }
}

using vmnav::test::WorkingDirectory;

// `--camera perspective` run where the working directory holds a `perspective/`
// folder (or a file named like a preset): still the preset; `./perspective` is
// a path, and a directory is an InputError naming it.
TEST_F(CameraFiles, PresetsWhateverTheWorkingDirectoryHolds) {
  const fs::path share = fs::path(VMNAV_TEST_SHARE_DIR) / "cameras";
  const fs::path cwd_dir = dir_ / "cwd";
  fs::create_directories(cwd_dir / "perspective");
  fs::create_directories(cwd_dir / "default");
  std::ofstream(cwd_dir / "catadioptric") << "foo: 1\n";  // a file named like a preset
  fs::copy_file(share / "perspective.yaml", cwd_dir / "robot.yaml");
  WorkingDirectory cwd(cwd_dir);

  for (const char* preset : {"perspective", "catadioptric"}) {
    SCOPED_TRACE(preset);
    CameraRig r;
    ASSERT_NO_THROW(r = loadCameraRig(preset));
    EXPECT_EQ(r.camera.isPerspective(), std::string(preset) == "perspective");
    EXPECT_EQ(fs::path(r.source).filename(), std::string(preset) + ".yaml");
    EXPECT_TRUE(fs::path(r.source).is_absolute()) << r.source;
  }
  for (const std::string name : {"./perspective", "./default", "perspective/"}) {
    try {
      loadCameraRig(name);
      ADD_FAILURE() << name << ": no InputError";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
      EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
    }
  }
  // A path names the file itself, even when it is named like a preset.
  expectInputError([](const std::string& p) { loadCameraRig(p); }, "./catadioptric", {"vmnav_camera"});
  // Explicit paths to a file.
  for (const std::string& name :
       std::vector<std::string>{"robot.yaml", "./robot.yaml", "./robot", (cwd_dir / "robot.yaml").string()}) {
    SCOPED_TRACE(name);
    CameraRig r;
    ASSERT_NO_THROW(r = loadCameraRig(name));
    EXPECT_TRUE(r.camera.isPerspective());
    EXPECT_EQ(fs::path(r.source).filename(), "robot.yaml");
    EXPECT_EQ(r.name, "perspective");  // the file's own name field
  }
}

}  // namespace
}  // namespace vmnav
