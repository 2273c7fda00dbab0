#include "vmnav/memory/graph_export.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "vmnav/core/error.h"

extern char** environ;

namespace vmnav {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                                "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string pathName(const VisualPath& p) { return p.name.empty() ? "path " + std::to_string(p.id) : p.name; }

}  // namespace

std::string graphToDot(const VisualMemory& m, const GraphDotOptions& o) {
  std::ostringstream os;
  os << "digraph visual_memory {\n";
  os << "  graph [rankdir=LR, fontname=\"Helvetica\"";
  if (!o.title.empty()) os << ", label=" << quoted(o.title) << ", labelloc=t";
  os << "];\n";
  os << "  node [shape=circle, style=filled, fillcolor=\"#dbe9f6\", fontname=\"Helvetica\", fontsize=10];\n";
  os << "  edge [fontname=\"Helvetica\", fontsize=9];\n";

  std::set<int> shown;  // vertices drawn
  if (o.compact) {
    for (const auto& p : m.paths()) {
      shown.insert(p.key_ids.front());
      shown.insert(p.key_ids.back());
    }
    for (const auto& j : m.junctions()) {
      shown.insert(j.from);
      shown.insert(j.to);
    }
  } else {
    for (const auto& k : m.keyImages()) shown.insert(k.id);
  }

  int pi = 0;
  for (const auto& p : m.paths()) {
    const char* colour = kPalette[pi++ % kPaletteSize];
    if (o.cluster_paths) {
      os << "  subgraph cluster_path_" << p.id << " {\n";
      os << "    label=" << quoted(pathName(p) + " (" + std::to_string(p.weight()) + " key images)")
         << "; color=" << quoted(colour) << "; fontcolor=" << quoted(colour) << ";\n";
    }
    for (std::size_t i = 0; i < p.key_ids.size(); ++i) {
      const int id = p.key_ids[i];
      if (!shown.count(id)) continue;
      os << (o.cluster_paths ? "    " : "  ") << "k" << id << " [label="
         << quoted(std::to_string(id) + "\n" + std::to_string(p.id) + ":" + std::to_string(i)) << ", color="
         << quoted(colour) << "];\n";
    }
    if (o.cluster_paths) os << "  }\n";
    // Path edges.
    int prev = -1;
    std::size_t prev_i = 0;
    for (std::size_t i = 0; i < p.key_ids.size(); ++i) {
      const int id = p.key_ids[i];
      if (!shown.count(id)) continue;
      if (prev >= 0) {
        os << "  k" << prev << " -> k" << id << " [color=" << quoted(colour) << ", penwidth=2";
        if (o.compact) os << ", label=" << quoted(std::to_string(i - prev_i + 1));
        os << "];\n";
      }
      prev = id;
      prev_i = i;
    }
  }
  for (const auto& j : m.junctions()) {
    os << "  k" << j.from << " -> k" << j.to << " [style=dashed, color=\"#333333\"";
    if (j.automatic) os << ", label=" << quoted(std::to_string(j.inliers) + " inl.");
    os << "];\n";
  }
  os << "}\n";
  return os.str();
}

void writeGraphDot(const VisualMemory& m, const std::string& path, const GraphDotOptions& o) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot create the DOT file");
  out << graphToDot(m, o);
  out.close();
  if (!out) throw InputError(path, "", "write failed");
}

bool graphvizAvailable() {
  const char* p = std::getenv("PATH");
  std::string path = p ? p : "/usr/bin:/bin";
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string f = dir + "/dot";
    if (::access(f.c_str(), X_OK) == 0) return true;
  }
  return false;
}

bool renderGraphPng(const VisualMemory& m, const std::string& png_path, const GraphDotOptions& o, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!graphvizAvailable()) return fail("GraphViz 'dot' is not installed (not on PATH)");
  const std::string dot_path = png_path + ".tmp-" + std::to_string(::getpid()) + ".dot";
  try {
    writeGraphDot(m, dot_path, o);
  } catch (const InputError& e) {
    return fail(e.what());
  }
  std::vector<std::string> args = {"dot", "-Tpng", dot_path, "-o", png_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "dot", nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    std::remove(dot_path.c_str());
    return fail("cannot run dot: error " + std::to_string(rc));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::remove(dot_path.c_str());
      return fail("waiting for dot failed");
    }
  }
  std::remove(dot_path.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return fail("dot failed (status " + std::to_string(status) + ")");
  return true;
}

}  // namespace vmnav
