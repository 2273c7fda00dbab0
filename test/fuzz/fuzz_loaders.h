#pragma once
// Loader entry points shared by the libFuzzer targets and the corpus replay test:
// each writes the input bytes to a file in a per-process scratch directory and
// calls the corresponding vmnav loader. vmnav::InputError is the expected outcome
// for bad input and is swallowed; anything else (another exception, a crash, a
// sanitizer report) escapes and is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vmnav::fuzz {

/// One fuzzed loader.
enum class Target {
  kMemory,      ///< `memory.yaml` of a valid memory directory, loadMemory()
  kWorld,       ///< scene file, loadWorld()
  kPaths,       ///< path file, loadPaths()
  kCameraYaml,  ///< `*.yaml` camera (vmnav or cv::omnidir format), loadCameraRig()
  kCameraXml,   ///< `*.xml` camera (ViSP format), loadCameraRig()
};

/// The targets and their names (also the corpus sub-directory names).
const std::vector<std::pair<Target, std::string>>& allTargets();

/// Prepares the scratch directory (and, for kMemory, a small valid memory whose
/// `memory.yaml` is then replaced by each input). Idempotent; called by runLoader().
void setUp(Target target);

/// Runs the loader of `target` on `data`. Returns true when it loaded, false when
/// it threw vmnav::InputError; lets every other exception propagate.
bool runLoader(Target target, const std::uint8_t* data, std::size_t size);

/// The scratch directory of this process (created by setUp()).
std::string scratchDir();

}  // namespace vmnav::fuzz
