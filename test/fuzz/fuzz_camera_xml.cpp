// libFuzzer target: the camera_xml loader (see fuzz_loaders.h).

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vmnav::fuzz::runLoader(vmnav::fuzz::Target::kCameraXml, data, size);
  return 0;
}
