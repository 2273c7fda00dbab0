// Loads the default world from the installed data directory.
#include <exception>
#include <iostream>

#include "vmnav/sim/world.h"

int main() {
  try {
    const vmnav::World world = vmnav::loadWorld(VMNAV_PACKAGE_DATA_DIR "/worlds/default.yaml");
    std::cout << "sim_consumer: loaded " VMNAV_PACKAGE_DATA_DIR "/worlds/default.yaml\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sim_consumer: " << e.what() << '\n';
    return 2;
  }
}
