// vmnav-memory: inspect, export and validate a visual memory directory.
//   vmnav-memory info MEMORY                 paths, key images, junctions, connectivity
//   vmnav-memory graph MEMORY --out G.dot    GraphViz export (and --png G.png)
//   vmnav-memory validate MEMORY             exit 0 when valid (suspect junctions listed), 2 with the reason otherwise

#include <iomanip>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "vmnav/core/error.h"
#include "vmnav/memory/graph_export.h"
#include "vmnav/memory/junction_consensus.h"
#include "vmnav/memory/memory_storage.h"

using namespace vmnav;

namespace {

int info(const std::string& dir) {
  const VisualMemory m = loadMemory(dir);
  const auto& p = m.rig.camera.parameters();
  std::cout << "memory      " << dir << "\n";
  std::cout << "camera      " << (m.rig.name.empty() ? "(unnamed)" : m.rig.name) << ", " << p.width << "x" << p.height
            << " px, xi " << p.xi << (m.rig.camera.isPerspective() ? " (perspective)" : " (catadioptric)") << "\n";
  std::cout << "key images  " << m.size() << "\n";
  std::cout << "paths       " << m.paths().size() << "\n";
  for (const VisualPath& path : m.paths()) {
    int estimated = 0;
    double odo = 0.0;
    for (int id : path.key_ids) {
      const KeyImage& k = m.keyImage(id);
      estimated += k.dk_estimated ? 1 : 0;
      odo += k.odo_from_previous.head<2>().norm();
    }
    std::cout << "  [" << path.id << "] " << std::left << std::setw(16) << (path.name.empty() ? "-" : path.name)
              << std::right << " " << std::setw(4) << path.weight() << " key images (ids " << path.key_ids.front()
              << ".." << path.key_ids.back() << "), " << std::fixed << std::setprecision(2) << odo
              << " m of odometry, dk estimated for " << estimated << "\n";
    std::cout.unsetf(std::ios::floatfield);
  }
  std::cout << "junctions   " << m.junctions().size() << "\n";
  for (const Junction& j : m.junctions()) {
    const KeyImage& a = m.keyImage(j.from);
    const KeyImage& b = m.keyImage(j.to);
    std::cout << "  " << j.from << " (" << m.path(a.path_id).name << ":" << a.index << ") -> " << j.to << " ("
              << m.path(b.path_id).name << ":" << b.index << ")";
    if (j.automatic)
      std::cout << "  auto, " << j.inliers << "/" << j.matches << " inliers, s " << j.s << " m, y " << j.y
                << " m, theta " << j.theta << " rad";
    else
      std::cout << "  manual";
    std::cout << "\n";
  }
  std::cout << "connectivity\n" << m.connectivity().summary;
  return 0;
}

int graph(const std::string& dir, const std::string& out, const std::string& png, bool compact) {
  const VisualMemory m = loadMemory(dir);
  GraphDotOptions o;
  o.compact = compact;
  o.title = dir;
  writeGraphDot(m, out, o);
  std::cout << "wrote " << out << "\n";
  if (!png.empty()) {
    std::string err;
    if (!renderGraphPng(m, png, o, &err)) throw InputError(png, "--png", err);
    std::cout << "wrote " << png << "\n";
  }
  return 0;
}

int validate(const std::string& dir) {
  const VisualMemory m = loadMemory(dir);
  const ConnectivityReport r = m.connectivity();
  std::cout << dir << ": valid, " << m.size() << " key images, " << m.paths().size() << " paths, "
            << m.junctions().size() << " junctions, "
            << (r.strongly_connected ? "strongly connected" : "not strongly connected") << "\n";
  // Junctions that the others between the same paths, or chains of junctions
  // through other paths, contradict (aliasing).
  int alone = 0;
  const std::vector<SuspectJunction> suspect = suspectJunctions(m, JunctionFinderOptions{}, &alone);
  for (const SuspectJunction& s : suspect) {
    const KeyImage& a = m.keyImage(s.junction.from);
    const KeyImage& b = m.keyImage(s.junction.to);
    std::cout << "  suspect junction " << s.junction.from << " (" << m.path(a.path_id).name << ":" << a.index
              << ") -> " << s.junction.to << " (" << m.path(b.path_id).name << ":" << b.index << "): " << s.reason
              << "\n";
  }
  std::cout << "  junctions: " << suspect.size() << " suspect, " << alone
            << " uncorroborated (alone between their two paths, on no cycle of paths that agrees)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmnav-memory: inspect, export and validate a visual memory"};
  app.require_subcommand(1);
  std::string dir, out = "graph.dot", png;
  bool compact = false;
  auto* info_cmd = app.add_subcommand("info", "paths, key images, junctions and connectivity of a memory");
  info_cmd->add_option("MEMORY", dir, "memory directory")->required();
  auto* graph_cmd = app.add_subcommand("graph", "export the memory's graph to GraphViz DOT (and PNG)");
  graph_cmd->add_option("MEMORY", dir, "memory directory")->required();
  graph_cmd->add_option("--out", out, "DOT file to write")->capture_default_str();
  graph_cmd->add_option("--png", png, "also render a PNG with GraphViz dot");
  graph_cmd->add_flag("--compact", compact, "draw only path ends and junction endpoints (paper Fig. 2d)");
  auto* validate_cmd = app.add_subcommand("validate", "check a memory: exit 0 when valid, 2 with the reason otherwise");
  validate_cmd->add_option("MEMORY", dir, "memory directory")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (*info_cmd) return info(dir);
    if (*graph_cmd) return graph(dir, out, png, compact);
    return validate(dir);
  } catch (const InputError& e) {
    std::cerr << "vmnav-memory: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vmnav-memory: internal error: " << e.what() << "\n";
    return 1;
  }
}
