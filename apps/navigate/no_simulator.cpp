// vmnav-navigate built without the simulator (VMNAV_BUILD_SIM=OFF): no simulator
// commands; the simulator's options exit with 2, a replay writes the
// navigator's own figures (navigate_app.h).

#include "navigate/navigate_app.h"

namespace vmnav::navigate_app {

const SimulatorCommands* simulatorCommands() { return nullptr; }

}  // namespace vmnav::navigate_app
