// vmnav-teach built without the simulator (VMNAV_BUILD_SIM=OFF): no simulator
// commands; the simulator's options exit with 2 (teach_app.h).

#include "teach/teach_app.h"

namespace vmnav::teach_app {

const SimulatorCommands* simulatorCommands() { return nullptr; }

}  // namespace vmnav::teach_app
