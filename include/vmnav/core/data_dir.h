#pragma once
/// @file
/// Locating vmnav's data files (worlds, paths, cameras, textures).

#include <string>

namespace vmnav {

/// The directory holding vmnav's shared data (the `share/` tree of the sources,
/// installed as `<prefix>/share/vmnav`). Searched in order:
/// 1. the environment variable `VMNAV_DATA_DIR`;
/// 2. `<dir of the executable>/../share/vmnav` (an installed prefix);
/// 3. the source tree's `share/` recorded at build time.
/// Throws InputError when none of them exists.
std::string dataDir();

/// Resolves a data file: returns `name` unchanged when it names an existing file,
/// else `dataDir()/subdir/name` when that exists (also trying `name + ext` when
/// `ext` is given, e.g. ".yaml"). Throws InputError naming what was tried.
std::string resolveDataFile(const std::string& name, const std::string& subdir,
                            const std::string& ext = "");

}  // namespace vmnav
