#pragma once
// The simulated world on the command line, shared by vmnav-navigate, vmnav-teach,
// vmnav-trials and vmnav-sim-view: --world, a name in share/worlds or a file.
// Header-only, private to apps/.

#include <string>

#include <CLI/CLI.hpp>

#include "vmnav/sim/world.h"

namespace vmnav::app {

/// The world option of one app.
struct WorldArgs {
  /// A name in share/worlds (`default`, `long_corridor`, ...) or a file path.
  std::string world = "default";
  /// Adds --world to `cli` (with its default in --help).
  void add(CLI::App& cli) {
    cli.add_option("--world", world,
                   "world: a name in share/worlds (default, long_corridor) or a file path (with a / or an "
                   "extension)")
        ->capture_default_str();
  }
  /// The world the option names, resolved as loadWorld() resolves a name
  /// (InputError on a bad name or file).
  World load() const { return loadWorld(world); }
};

}  // namespace vmnav::app
