#include "fuzz/fuzz_loaders.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "memory/memory_fixtures.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

namespace fs = std::filesystem;

namespace vmnav::fuzz {
namespace {

void writeFile(const fs::path& p, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

const std::vector<std::pair<Target, std::string>>& allTargets() {
  static const std::vector<std::pair<Target, std::string>> targets = {
      {Target::kMemory, "memory"},          {Target::kWorld, "world"},          {Target::kPaths, "paths"},
      {Target::kCameraYaml, "camera_yaml"}, {Target::kCameraXml, "camera_xml"},
  };
  return targets;
}

std::string scratchDir() {
  static const std::string dir =
      (fs::temp_directory_path() / ("vmnav_fuzz_" + std::to_string(::getpid()))).string();
  return dir;
}

void setUp(Target target) {
  static bool base_done = false;
  static std::set<Target> done;
  if (!base_done) {
    // The share directory (textures, camera presets) for loaders that resolve names.
    setenv("VMNAV_DATA_DIR", VMNAV_FUZZ_SHARE_DIR, 0);
    fs::create_directories(scratchDir());
    // Files a vmnav camera YAML may reference by relative name.
    const fs::path cams = fs::path(VMNAV_FUZZ_SHARE_DIR) / "cameras";
    for (const char* f : {"perspective_visp.xml", "catadioptric_omnidir.yaml"})
      fs::copy_file(cams / f, fs::path(scratchDir()) / f, fs::copy_options::overwrite_existing);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(scratchDir(), ec);
    });
    base_done = true;
  }
  if (done.count(target)) return;
  if (target == Target::kMemory) {
    // Deterministic (seeded) memory: the committed seed memory.yaml matches it.
    const CameraRig rig = test::smallPinholeRig(96, 72, 70.0);
    saveMemory(test::texturedMemory(rig, {2, 1}), (fs::path(scratchDir()) / "memory").string());
  }
  done.insert(target);
}

bool runLoader(Target target, const std::uint8_t* data, std::size_t size) {
  setUp(target);
  const fs::path dir(scratchDir());
  try {
    switch (target) {
      case Target::kMemory:
        writeFile(dir / "memory" / "memory.yaml", data, size);
        loadMemory((dir / "memory").string());
        break;
      case Target::kWorld:
        writeFile(dir / "world.yaml", data, size);
        loadWorld((dir / "world.yaml").string());
        break;
      case Target::kPaths:
        writeFile(dir / "paths.yaml", data, size);
        loadPaths((dir / "paths.yaml").string());
        break;
      case Target::kCameraYaml:
        writeFile(dir / "camera.yaml", data, size);
        loadCameraRig((dir / "camera.yaml").string());
        break;
      case Target::kCameraXml:
        writeFile(dir / "camera.xml", data, size);
        loadCameraRig((dir / "camera.xml").string());
        break;
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace vmnav::fuzz
