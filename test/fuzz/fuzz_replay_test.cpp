// Replays every committed fuzz input (test/fuzz/corpus/<target>/ and
// test/fuzz/regressions/<target>/) through the loaders the fuzzers drive: each
// must load or throw vmnav::InputError, never crash or throw anything else.

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/fuzz_loaders.h"

namespace fs = std::filesystem;

namespace vmnav::fuzz {
namespace {

std::vector<std::uint8_t> readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzReplay : public ::testing::TestWithParam<std::pair<Target, std::string>> {};

TEST_P(FuzzReplay, EveryInputLoadsOrThrowsInputError) {
  const auto& [target, name] = GetParam();
  int files = 0;
  if (target == Target::kMemory) {
    // The index of the harness's own valid memory is always a seed.
    setUp(target);
    const std::vector<std::uint8_t> bytes = readBytes(fs::path(scratchDir()) / "memory" / "memory.yaml");
    EXPECT_TRUE(runLoader(target, bytes.data(), bytes.size()));
    ++files;
  }
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(VMNAV_FUZZ_INPUT_DIR) / kind / name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      const std::vector<std::uint8_t> bytes = readBytes(entry.path());
      SCOPED_TRACE(entry.path().string());
      try {
        runLoader(target, bytes.data(), bytes.size());
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
      } catch (...) {
        ADD_FAILURE() << "non-standard exception";
      }
      ++files;
    }
  }
  // Every target has at least its seed corpus.
  EXPECT_GT(files, 0) << "no inputs for " << name;
}

TEST(FuzzReplay, SeedsOfShareLoad) {
  // The seed corpora are valid files: they must load (a sanity check of the harness).
  const fs::path corpus = fs::path(VMNAV_FUZZ_INPUT_DIR) / "corpus";
  for (const auto& [target, name] : allTargets()) {
    const fs::path seed = corpus / name / "seed_0";
    if (!fs::exists(seed)) continue;
    const std::vector<std::uint8_t> bytes = readBytes(seed);
    EXPECT_TRUE(runLoader(target, bytes.data(), bytes.size())) << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Loaders, FuzzReplay, ::testing::ValuesIn(allTargets()),
                         [](const auto& info) { return info.param.second; });

}  // namespace
}  // namespace vmnav::fuzz
