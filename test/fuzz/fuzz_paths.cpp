// libFuzzer target: the paths loader (see fuzz_loaders.h).

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vmnav::fuzz::runLoader(vmnav::fuzz::Target::kPaths, data, size);
  return 0;
}
