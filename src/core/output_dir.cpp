#include "vmnav/core/output_dir.h"

#include <filesystem>
#include <system_error>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {

OutputDir::OutputDir(const std::string& dir) {
  std::string d = dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  if (d.empty()) throw InputError("--out", "", "empty output directory name");
  final_ = d;
  partial_ = d + ".partial";
  std::error_code ec;
  if (fs::exists(final_, ec) && !fs::is_directory(final_, ec))
    throw InputError(final_, "", "exists and is not a directory");
  fs::remove_all(partial_, ec);
  fs::create_directories(partial_, ec);
  if (ec) throw InputError(partial_, "", "cannot create output directory: " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(partial_, ec);
  }
}

std::string OutputDir::file(const std::string& name) const { return (fs::path(partial_) / name).string(); }

void OutputDir::commit() {
  std::error_code ec;
  const std::string old = final_ + ".old";
  fs::remove_all(old, ec);
  if (fs::exists(final_, ec)) {
    fs::rename(final_, old, ec);
    if (ec) throw InputError(final_, "", "cannot move the previous output aside: " + ec.message());
  }
  fs::rename(partial_, final_, ec);
  if (ec) {
    fs::rename(old, final_, ec);
    throw InputError(final_, "", "cannot move the new output into place");
  }
  fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace vmnav
