#pragma once
// The simulated world on the command line, shared by vmnav-navigate, vmnav-teach,
// vmnav-trials and vmnav-sim-view: --world, a name in share/worlds or a file.
// Header-only, private to apps/.

#include <string>

#include <CLI/CLI.hpp>

#include "vmnav/sim/world.h"
#include "vmnav/sim/world_change.h"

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
  /// A change file applied to the world (share/worlds/README.md, "World
  /// changes"); empty: none.
  std::string change;
  /// Adds --world-change to `cli` (the apps that repeat in a changed world).
  void addChange(CLI::App& cli) {
    cli.add_option("--world-change", change,
                   "a change of the world since the teach, applied to it (posters, boxes, lights, ambient, walls: "
                   "share/worlds/README.md, \"World changes\")");
  }
  /// The world the option names, resolved as loadWorld() resolves a name, with
  /// the change applied when one is given (InputError on a bad name or file).
  World load() const {
    World w = loadWorld(world);
    if (!change.empty()) w = applyWorldChange(w, loadWorldChange(change, w));
    return w;
  }
};

}  // namespace vmnav::app
