// Paths of one recorded run as time segments (robot/run_segments.h): the file
// reader and its checks.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "vmnav/core/error.h"
#include "vmnav/robot/run_segments.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(VMNAV_TEST_BINARY_DIR) / "run_segments_scratch";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

/// The InputError of loading `text`, which must name the file and every needle.
void expectError(const std::string& name, const std::string& text, const std::vector<std::string>& needles) {
  const std::string path = writeFile(name, text);
  try {
    loadRunSegments(path);
    ADD_FAILURE() << name << ": no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(RunSegments, ReadsNamesAndSpansInOrder) {
  const std::string path = writeFile("good.yaml",
                                     "# two paths of one bag\n"
                                     "paths:\n"
                                     "  - {name: P0, start: 0, end: 61.5}\n"
                                     "  - name: corridor back\n"
                                     "    start: 61.5\n"  // may start where the previous one ends
                                     "    end: 118.25\n");
  const std::vector<RunSegment> s = loadRunSegments(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "P0");
  EXPECT_EQ(s[0].start, 0.0);
  EXPECT_EQ(s[0].end, 61.5);
  EXPECT_EQ(s[1].name, "corridor back");
  EXPECT_EQ(s[1].start, 61.5);
  EXPECT_EQ(s[1].end, 118.25);
}

TEST(RunSegments, BadFilesNameTheFileTheFieldAndTheValue) {
  expectError("empty_list.yaml", "paths: []\n", {"paths", "at least one"});
  expectError("no_paths.yaml", "segments: []\n", {"unknown field 'segments'"});
  expectError("not_a_list.yaml", "paths: 3\n", {"paths", "expected a list"});
  expectError("overlap.yaml", "paths:\n  - {name: A, start: 0, end: 10}\n  - {name: B, start: 9.5, end: 20}\n",
              {"paths[1].start", "9.5", "10"});
  expectError("order.yaml", "paths:\n  - {name: A, start: 4, end: 4}\n", {"paths[0].end", "got 4"});
  expectError("negative.yaml", "paths:\n  - {name: A, start: -1, end: 4}\n", {"paths[0].start", "-1"});
  expectError("nan.yaml", "paths:\n  - {name: A, start: .nan, end: 4}\n", {"paths[0].start", "finite"});
  expectError("inf.yaml", "paths:\n  - {name: A, start: 0, end: .inf}\n", {"paths[0].end"});
  expectError("twice.yaml", "paths:\n  - {name: A, start: 0, end: 1}\n  - {name: A, start: 2, end: 3}\n",
              {"paths[1].name", "'A'"});
  expectError("noname.yaml", "paths:\n  - {name: '', start: 0, end: 1}\n", {"paths[0].name", "empty"});
  expectError("missing.yaml", "paths:\n  - {name: A, start: 0}\n", {"paths[0].end", "missing"});
  expectError("typo.yaml", "paths:\n  - {name: A, start: 0, stop: 1}\n", {"paths[0].stop", "unknown field"});
  expectError("word.yaml", "paths:\n  - {name: A, start: zero, end: 1}\n", {"paths[0].start", "'zero'"});
  expectError("syntax.yaml", "paths: [\n", {"invalid YAML"});
  EXPECT_THROW(loadRunSegments(writeFile("", "")), InputError);  // a directory
  EXPECT_THROW(loadRunSegments("/nonexistent/segments.yaml"), InputError);
}

TEST(RunSegments, ValidatesSegmentsBuiltInCode) {
  EXPECT_NO_THROW(validateRunSegments({{"A", 0, 1}, {"B", 1, 2}}, "code"));
  EXPECT_THROW(validateRunSegments({}, "code"), InputError);
  EXPECT_THROW(validateRunSegments({{"A", 0, std::numeric_limits<double>::quiet_NaN()}}, "code"), InputError);
  EXPECT_THROW(validateRunSegments({{"A", 2, 3}, {"B", 0, 1}}, "code"), InputError);  // out of order
}

}  // namespace
