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
  if (name.empty()) throw InputError("", "", "empty file name (expected a preset name or a file path)");
  const fs::path given(name);
  // name + ext, unless name already ends with ext.
  const bool add_ext =
      !ext.empty() && (name.size() < ext.size() || name.compare(name.size() - ext.size(), ext.size(), ext) != 0);
  const std::string with_ext = add_ext ? name + ext : std::string();
  if (isPathName(name)) {
    // A path: relative to the working directory. Anything that exists and is
    // not a directory is read (a FIFO, /dev/stdin); a directory never is.
    for (const std::string& candidate : {name, with_ext}) {
      if (candidate.empty()) continue;
      std::error_code ec;
      const fs::file_status st = fs::status(candidate, ec);
      if (!ec && fs::exists(st) && !fs::is_directory(st)) return candidate;
    }
    // A bare file name with an extension ("default.yaml", "klimt.png") not in
    // the working directory: also the data directory's file of that name.
    if (!given.has_parent_path()) {
      const fs::path base = fs::path(dataDir()) / subdir;
      if (isFile(base / name)) return (base / name).string();
      if (add_ext && isFile(base / with_ext)) return (base / with_ext).string();
      if (isDir(name))
        throw InputError(name, "", "is a directory, expected a file (also looked in " + base.string() + ")");
      throw InputError(name, "", "file not found (also looked in " + base.string() + ")");
    }
    if (isDir(name)) throw InputError(name, "", "is a directory, expected a file");
    throw InputError(name, "", "file not found");
  }
  // A bare name: a preset of the data directory, whatever the working directory holds.
  const fs::path base = fs::path(dataDir()) / subdir;
  if (add_ext && isFile(base / with_ext)) return (base / with_ext).string();
  if (isFile(base / name)) return (base / name).string();
  // No such preset: a regular file of that name in the working directory
  // (backwards compatible), never a directory.
  if (isFile(given)) return (fs::path(".") / given).string();
  if (add_ext && isFile(with_ext)) return (fs::path(".") / with_ext).string();
  if (isDir(given))
    throw InputError(name, "", "no preset '" + name + "' in " + base.string() + ", and './" + name +
                                   "' is a directory, not a file (a path to a file needs a '/' or an extension)");
  throw InputError(name, "", "no preset '" + name + "' in " + base.string() + " and no file '" + name + "'" +
                                 (add_ext ? " or '" + with_ext + "'" : std::string()) + " in the working directory");
}

bool isPathName(const std::string& name) {
  const fs::path p(name);
  return name.find('/') != std::string::npos || p.has_extension();
}

}  // namespace vmnav
