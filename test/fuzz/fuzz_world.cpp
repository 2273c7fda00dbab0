// libFuzzer target: the world loader (see fuzz_loaders.h).

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vmnav::fuzz::runLoader(vmnav::fuzz::Target::kWorld, data, size);
  return 0;
}
