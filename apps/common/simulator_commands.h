#pragma once
// The simulator's part of an app that also runs on recorded robot data
// (vmnav-teach, vmnav-navigate): each app declares its SimulatorCommands, a
// table of functions that its simulator source file fills (it links vmnav::eval)
// and that its no-simulator source file leaves null (VMNAV_BUILD_SIM=OFF,
// apps/CMakeLists.txt picks one of the two). The recorded-run code never
// includes vmnav/sim or vmnav/eval. Header-only, private to apps/.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vmnav/core/error.h"

namespace vmnav::app {

/// The line a simulator option gets when vmnav was built without the simulator.
inline const char* kNoSimulator =
    "vmnav was built without the simulator (VMNAV_BUILD_SIM=OFF): use --images or --bag";

/// Throws InputError naming `option` (e.g. "--world") with kNoSimulator.
[[noreturn]] inline void failNoSimulator(const std::string& option) { throw InputError(option, "", kNoSimulator); }

/// Throws InputError (kNoSimulator) naming the first of `options` given on `cli`
/// (after parsing); does nothing when none was given.
inline void refuseSimulatorOptions(const CLI::App& cli, const std::vector<std::string>& options) {
  for (const std::string& o : options)
    if (cli.get_option(o)->count() > 0) failNoSimulator(o);
}

}  // namespace vmnav::app
