// GraphViz export of the memory graph and the vmnav-memory app.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "memory_fixtures.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/graph_export.h"
#include "vmnav/memory/memory_storage.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

VisualMemory graphMemory() {
  VisualMemory m;
  m.addPath("room1", std::vector<KeyImage>(4));     // 0..3
  m.addPath("corridor", std::vector<KeyImage>(5));  // 4..8
  m.addPath("room \"2\"", std::vector<KeyImage>(3)); // 9..11
  m.addJunction(3, 4);
  m.addJunction(8, 9);
  m.addJunction(11, 0);
  m.addJunction(6, 9);  // mid-path junction
  return m;
}

TEST(GraphExport, FullGraphHasEveryKeyImagePathColoursAndDashedJunctions) {
  const VisualMemory m = graphMemory();
  const std::string dot = graphToDot(m);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u);
  for (int id = 0; id < 12; ++id) EXPECT_NE(dot.find("k" + std::to_string(id) + " [label="), std::string::npos) << id;
  EXPECT_EQ(countOf(dot, "style=dashed"), 4);           // junctions
  EXPECT_EQ(countOf(dot, "penwidth=2"), 3 + 4 + 2);      // path edges
  EXPECT_EQ(countOf(dot, "subgraph cluster_path_"), 3);
  EXPECT_NE(dot.find("#1f77b4"), std::string::npos);    // path colours differ
  EXPECT_NE(dot.find("#d62728"), std::string::npos);
  EXPECT_NE(dot.find("room \\\"2\\\""), std::string::npos);  // quotes escaped
}

TEST(GraphExport, CompactGraphLikeThePapersFigure2d) {
  const VisualMemory m = graphMemory();
  GraphDotOptions o;
  o.compact = true;
  const std::string dot = graphToDot(m, o);
  // Vertices: path ends and junction endpoints only (0, 3, 4, 6, 8, 9, 11).
  for (int id : {0, 3, 4, 6, 8, 9, 11}) EXPECT_NE(dot.find("k" + std::to_string(id) + " [label="), std::string::npos);
  for (int id : {1, 2, 5, 7, 10}) EXPECT_EQ(dot.find("k" + std::to_string(id) + " [label="), std::string::npos);
  EXPECT_NE(dot.find("k0 -> k3 [color=\"#1f77b4\", penwidth=2, label=\"4\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("k4 -> k6"), std::string::npos);
  EXPECT_NE(dot.find("k6 -> k8"), std::string::npos);
  EXPECT_EQ(countOf(dot, "style=dashed"), 4);
}

TEST(GraphExport, PngWhenGraphvizIsInstalled) {
  const fs::path dir = fs::path(VMNAV_TEST_BINARY_DIR) / "graph_export_scratch";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const VisualMemory m = graphMemory();
  writeGraphDot(m, (dir / "g.dot").string());
  EXPECT_GT(fs::file_size(dir / "g.dot"), 100u);
  std::string err;
  const bool ok = renderGraphPng(m, (dir / "g.png").string(), {}, &err);
  if (!graphvizAvailable()) {
    EXPECT_FALSE(ok);
    EXPECT_NE(err.find("not installed"), std::string::npos);
    GTEST_SKIP() << "GraphViz dot not installed";
  }
  ASSERT_TRUE(ok) << err;
  std::ifstream png(dir / "g.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_THROW(writeGraphDot(m, (dir / "missing_dir" / "g.dot").string()), InputError);
}

#ifdef VMNAV_MEMORY_APP
int run(const std::string& args, std::string* err_out = nullptr) {
  const fs::path err = fs::path(VMNAV_TEST_BINARY_DIR) / "app_stderr.txt";
  const std::string cmd = std::string("\"") + VMNAV_MEMORY_APP + "\" " + args + " > /dev/null 2> \"" + err.string() + "\"";
  const int status = std::system(cmd.c_str());
  if (err_out) {
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    *err_out = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MemoryApp, InfoGraphValidateAndExitCodes) {
  const fs::path dir = fs::path(VMNAV_TEST_BINARY_DIR) / "memory_app_scratch";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const CameraRig rig = test::smallPinholeRig();
  saveMemory(test::texturedMemory(rig, {3, 2}), (dir / "mem").string());
  EXPECT_EQ(run("info " + (dir / "mem").string()), 0);
  EXPECT_EQ(run("validate " + (dir / "mem").string()), 0);
  EXPECT_EQ(run("graph " + (dir / "mem").string() + " --out " + (dir / "g.dot").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "g.dot"));
  fs::remove(dir / "mem" / "keys" / "000002.png");
  std::string err;
  EXPECT_EQ(run("validate " + (dir / "mem").string(), &err), 2);
  EXPECT_NE(err.find("000002.png"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(run("validate " + (dir / "nowhere").string()), 2);
  EXPECT_EQ(run("frobnicate"), 2);
  EXPECT_EQ(run("--help"), 0);
}
#endif

}  // namespace
}  // namespace vmnav
