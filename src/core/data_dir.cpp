#include "vmnav/core/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {
bool isDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}
bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
}  // namespace

std::string dataDir() {
  if (const char* env = std::getenv("VMNAV_DATA_DIR"); env && *env) {
    if (isDir(env)) return env;
    throw InputError("VMNAV_DATA_DIR", "", std::string("is not a directory: '") + env + "'");
  }
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path installed = exe.parent_path().parent_path() / VMNAV_INSTALL_SHARE_SUBDIR;
    if (isDir(installed / "worlds")) return installed.string();
  }
  if (isDir(fs::path(VMNAV_BUILD_SHARE_DIR) / "worlds")) return VMNAV_BUILD_SHARE_DIR;
  throw InputError("", "", "cannot find vmnav's data directory; set VMNAV_DATA_DIR");
}

std::string resolveDataFile(const std::string& name, const std::string& subdir,
                            const std::string& ext) {
  if (isFile(name)) return name;
  if (!ext.empty() && isFile(name + ext)) return name + ext;
  if (fs::path(name).has_parent_path()) throw InputError(name, "", "file not found");
  const fs::path base = fs::path(dataDir()) / subdir;
  if (isFile(base / name)) return (base / name).string();
  if (!ext.empty() && isFile(base / (name + ext))) return (base / (name + ext)).string();
  throw InputError(name, "", "file not found (also looked in " + base.string() + ")");
}

}  // namespace vmnav
