#pragma once
// The simulated world on the command line, shared by vmnav-navigate, vmnav-teach,
// vmnav-trials and vmnav-sim-view: --world, a name in share/worlds or a file,
// and --world-change. Header-only, private to apps/.

#include <string>

#include "common/world_name.h"
#include "vmnav/sim/world.h"
#include "vmnav/sim/world_change.h"

namespace vmnav::app {

/// The world `w` names, resolved as loadWorld() resolves a name, with its
/// change applied when one is given (InputError on a bad name or file).
inline World loadWorldOption(const WorldName& w) {
  World world = loadWorld(w.world);
  if (!w.change.empty()) world = applyWorldChange(world, loadWorldChange(w.change, world));
  return world;
}

/// The world options of one app, and their loading.
struct WorldArgs : WorldName {
  /// The world the options name (loadWorldOption()).
  World load() const { return loadWorldOption(*this); }
};

}  // namespace vmnav::app
