#pragma once
// The --world option's text, without the simulator: what the apps that run both
// in the simulator and on recorded data parse in their recorded-run code
// (world_option.h adds loading it, which needs vmnav::sim). Header-only,
// private to apps/.

#include <string>

#include <CLI/CLI.hpp>

namespace vmnav::app {

/// The world option of one app, as given.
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
};

}  // namespace vmnav::app
