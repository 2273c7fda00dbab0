#include "core/atomic_directory_internal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "vmnav/core/error.h"

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#endif

namespace fs = std::filesystem;

namespace vmnav {
namespace internal {
namespace {

std::string errnoText() { return std::strerror(errno); }

void fsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw InputError(p.string(), "", "cannot open to flush: " + errnoText());
  const int rc = ::fsync(fd);
  const std::string err = rc != 0 ? errnoText() : "";
  ::close(fd);
  if (rc != 0 && !directory) throw InputError(p.string(), "", "fsync failed: " + err);
}

void writeFileSynced(const fs::path& p, const std::uint8_t* data, std::size_t n) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(p.string(), "", "cannot create: " + errnoText());
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string err = errnoText();
      ::close(fd);
      throw InputError(p.string(), "", "write failed: " + err);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) {
    const std::string err = errnoText();
    ::close(fd);
    throw InputError(p.string(), "", "fsync failed: " + err);
  }
  if (::close(fd) != 0) throw InputError(p.string(), "", "close failed: " + errnoText());
}

bool renameExchange(const fs::path& a, const fs::path& b) {
#ifdef SYS_renameat2
  return ::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a;
  (void)b;
  errno = ENOSYS;
  return false;
#endif
}

std::atomic<int> g_save_counter{0};

/// Whether `dir` exists; throws InputError when it may not be replaced.
bool checkDestination(const fs::path& dir, const AtomicDirectoryOptions& o) {
  std::error_code ec;
  const fs::file_status dir_status = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(dir.string(), "", "cannot access: " + ec.message());
  const bool exists = fs::exists(dir_status);
  if (exists) {
    if (!fs::is_directory(dir_status)) throw InputError(dir.string(), "", "exists and is not a directory");
    if (!o.overwrite) throw InputError(dir.string(), "", "exists (overwrite disabled)");
    if (!fs::exists(dir / o.marker_file) && !fs::is_empty(dir))
      throw InputError(dir.string(), "", "exists and is not " + o.kind + " (no " + o.marker_file +
                                             "): refusing to replace it");
  }
  return exists;
}

/// Moves the filled temporary directory `tmp` into place at `dir`.
void moveIntoPlace(const fs::path& tmp, const fs::path& dir, const fs::path& parent, bool exists) {
  std::error_code ec;
  if (exists) {
    if (!renameExchange(tmp, dir)) {
      // No atomic exchange on this file system: move the old one aside, then in.
      const fs::path old = parent / ("." + dir.filename().string() + ".old-" + std::to_string(::getpid()));
      fs::remove_all(old, ec);
      fs::rename(dir, old);
      try {
        fs::rename(tmp, dir);
      } catch (...) {
        fs::rename(old, dir, ec);
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::remove_all(tmp, ec);  // now holds the previous copy
    }
  } else {
    fs::rename(tmp, dir);
  }
}

}  // namespace

void AtomicDirectory::writeFile(const std::string& relative, const std::uint8_t* data, std::size_t n) const {
  writeFileSynced(temporary_ / relative, data, n);
}

void AtomicDirectory::syncFile(const std::string& relative) const { fsyncPath(temporary_ / relative, false); }

void writeDirectoryAtomically(const std::string& dir_in, const AtomicDirectoryOptions& options,
                              const std::function<void(const AtomicDirectory&)>& fill) {
  fs::path dir = fs::path(dir_in).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // trailing slash
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  const std::string name = dir.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string(), "", "cannot create directory: " + ec.message());
  const bool exists = checkDestination(dir, options);
  const fs::path tmp = parent / ("." + name + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(g_save_counter.fetch_add(1)));
  fs::remove_all(tmp, ec);
  try {
    fs::create_directories(tmp);
    for (const std::string& sub : options.subdirectories) fs::create_directories(tmp / sub);
    fill(AtomicDirectory(dir, tmp));
    for (const std::string& sub : options.subdirectories) fsyncPath(tmp / sub, true);
    fsyncPath(tmp, true);
    moveIntoPlace(tmp, dir, parent, exists);
    fsyncPath(parent, true);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw InputError(dir.string(), "", std::string("save failed: ") + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace internal
}  // namespace vmnav
