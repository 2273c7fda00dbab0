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

/// Resolves a data file named on a command line (`--camera`, `--world`,
/// `--paths`) or in a file (a world's textures). One rule decides whether
/// `name` is a preset or a path, whatever the working directory holds:
/// - **A path** when it contains a `/` (`./perspective`, `cams/robot`,
///   `/abs/cam.yaml`) or its file name has an extension (`robot.yaml`,
///   `calib.xml`, `klimt.png`): a file relative to the working directory,
///   `name` itself or else `name + ext` (when `ext`, e.g. ".yaml", is given and
///   `name` does not end with it). Any existing entry but a directory is taken.
///   A bare file name with an extension that is not in the working directory
///   is then looked for in `dataDir()/subdir` (`default.yaml`,
///   `perspective_visp.xml`).
/// - **A preset** when it is a bare name (no `/`, no extension: `perspective`,
///   `catadioptric`, `default`): `dataDir()/subdir/name + ext`, else
///   `dataDir()/subdir/name`, even when the working directory holds an entry
///   of that name. Only when there is no such preset, a *regular file* `name`
///   (or `name + ext`) in the working directory is taken (backwards compatible;
///   returned as `./name`).
/// A directory is never taken for a file. Throws InputError naming `name` and
/// what was tried (a directory in the way is named as such).
std::string resolveDataFile(const std::string& name, const std::string& subdir,
                            const std::string& ext = "");

/// True when resolveDataFile() reads `name` as a path (it contains a `/` or its
/// file name has an extension), false when it is a preset name.
bool isPathName(const std::string& name);

}  // namespace vmnav
