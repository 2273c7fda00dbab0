#pragma once
// The --world option's text, without the simulator: what the apps that run both
// in the simulator and on recorded data parse in their recorded-run code
// (world_option.h adds loading them, which needs vmnav::sim). Header-only,
// private to apps/.

#include <string>

#include <CLI/CLI.hpp>

namespace vmnav::app {

/// The world options of one app, as given.
struct WorldName {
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
};

}  // namespace vmnav::app
