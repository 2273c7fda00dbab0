// Helper process of save_interrupt_test: builds a small synthetic visual memory
// and saves it over DIR, for the parent to SIGKILL mid-save.
//
//   save_child DIR SEED loop         save forever (until killed)
//   save_child DIR SEED pause N      print "paused <file>" after the N-th file of
//                                    the save is written, then sleep until killed
//   save_child DIR SEED once         save once and exit 0

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "memory/memory_fixtures.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: save_child DIR SEED loop|once|pause N\n";
    return 2;
  }
  const std::string dir = argv[1];
  const unsigned seed = static_cast<unsigned>(std::stoul(argv[2]));
  const std::string mode = argv[3];
  const vmnav::CameraRig rig = vmnav::test::smallPinholeRig(160, 120, 110.0);
  const vmnav::VisualMemory memory = vmnav::test::texturedMemory(rig, {4, 3}, seed);
  try {
    if (mode == "once") {
      vmnav::saveMemory(memory, dir);
      return 0;
    }
    if (mode == "loop") {
      std::cout << "saving" << std::endl;
      for (;;) vmnav::saveMemory(memory, dir);
    }
    if (mode == "pause" && argc >= 5) {
      const int n = std::atoi(argv[4]);
      int written = 0;
      vmnav::SaveMemoryOptions options;
      options.after_file_written = [&](const std::string& file) {
        if (++written == n) {
          std::cout << "paused " << file << std::endl;
          for (;;) pause();
        }
      };
      vmnav::saveMemory(memory, dir, options);
      std::cout << "done" << std::endl;  // fewer than N files
      return 0;
    }
  } catch (const vmnav::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::cerr << "unknown mode '" << mode << "'\n";
  return 2;
}
