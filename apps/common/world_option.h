#pragma once
// The simulated world on the command line, shared by vmnav-navigate, vmnav-teach,
// vmnav-trials and vmnav-sim-view: --world, a name in share/worlds or a file.
// Header-only, private to apps/.

#include <string>

#include "common/world_name.h"
#include "vmnav/sim/world.h"

namespace vmnav::app {

/// The world option of one app, and its loading.
struct WorldArgs : WorldName {
  /// The world the option names, resolved as loadWorld() resolves a name
  /// (InputError on a bad name or file).
  World load() const { return loadWorld(world); }
};

}  // namespace vmnav::app
