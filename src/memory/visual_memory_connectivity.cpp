// VisualMemory::connectivity(): the strongly connected components of the
// memory's graph, what each cannot reach, and a summary (visual_memory.h).
#include <algorithm>
#include <deque>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <boost/graph/strong_components.hpp>

#include "memory/visual_memory_graph_internal.h"

namespace vmnav {

namespace {

// "name[3..7], other[0]" for a set of key images.
std::string describeKeys(const std::vector<int>& ids, const VisualMemory& m) {
  std::map<int, std::vector<int>> by_path;  // path id -> indices
  for (int id : ids) {
    const KeyImage& k = m.keyImage(id);
    by_path[k.path_id].push_back(k.index);
  }
  std::ostringstream os;
  bool first = true;
  for (auto& [pid, idx] : by_path) {
    std::sort(idx.begin(), idx.end());
    const VisualPath& p = m.path(pid);
    const std::string name = p.name.empty() ? "path" + std::to_string(pid) : p.name;
    std::size_t i = 0;
    while (i < idx.size()) {
      std::size_t j = i;
      while (j + 1 < idx.size() && idx[j + 1] == idx[j] + 1) ++j;
      os << (first ? "" : ", ") << name << "[" << idx[i];
      if (j > i) os << ".." << idx[j];
      os << "]";
      first = false;
      i = j + 1;
    }
  }
  return os.str();
}

}  // namespace

ConnectivityReport VisualMemory::connectivity() const {
  ConnectivityReport r;
  const std::size_t n = keys_.size();
  if (n == 0) {
    r.summary = "empty memory";
    return r;
  }
  std::vector<int> comp(n);
  const int nc = boost::strong_components(
      graph_->g, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, graph_->g)));
  // Condensation DAG and its topological order (Kahn).
  std::vector<std::vector<int>> dag(nc);
  std::vector<int> indeg(nc, 0);
  for (auto [e, end] = boost::edges(graph_->g); e != end; ++e) {
    const int a = comp[boost::source(*e, graph_->g)], b = comp[boost::target(*e, graph_->g)];
    if (a != b) dag[a].push_back(b);
  }
  for (auto& s : dag) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    for (int b : s) ++indeg[b];
  }
  // Deterministic order: among ready components, the one holding the smallest key slot first.
  std::vector<std::size_t> first_slot(nc, n);
  for (std::size_t v = 0; v < n; ++v) first_slot[comp[v]] = std::min(first_slot[comp[v]], v);
  std::vector<int> order;
  order.reserve(nc);
  {
    auto cmp = [&](int a, int b) { return first_slot[a] > first_slot[b]; };
    std::vector<int> heap;
    std::vector<int> deg = indeg;
    for (int c = 0; c < nc; ++c)
      if (deg[c] == 0) heap.push_back(c);
    std::make_heap(heap.begin(), heap.end(), cmp);
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), cmp);
      const int c = heap.back();
      heap.pop_back();
      order.push_back(c);
      for (int b : dag[c])
        if (--deg[b] == 0) {
          heap.push_back(b);
          std::push_heap(heap.begin(), heap.end(), cmp);
        }
    }
  }
  assert(static_cast<int>(order.size()) == nc);
  std::vector<int> rank(nc);
  for (int i = 0; i < nc; ++i) rank[order[i]] = i;

  r.components.assign(nc, {});
  for (std::size_t v = 0; v < n; ++v) r.components[rank[comp[v]]].push_back(keys_[v].id);
  for (auto& c : r.components) std::sort(c.begin(), c.end());
  r.strongly_connected = nc == 1;

  // Which components reach everything: only a unique source can, when all is reachable from it.
  int sources = 0, source = -1;
  for (int c = 0; c < nc; ++c)
    if (indeg[c] == 0) ++sources, source = c;
  int full_reach_keys = 0;
  if (sources == 1) {
    std::vector<char> seen(nc, 0);
    std::vector<int> stack{source};
    seen[source] = 1;
    int count = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (int b : dag[c])
        if (!seen[b]) seen[b] = 1, ++count, stack.push_back(b);
    }
    if (count == nc) full_reach_keys = static_cast<int>(r.components[rank[source]].size());
  }
  r.num_key_images_with_unreachable_goals = static_cast<int>(n) - full_reach_keys;

  if (nc > kMaxReportedComponents) {
    r.unreachable_truncated = true;
  } else {
    // Reachability bitsets in reverse topological order (ranked components).
    const std::size_t words = (static_cast<std::size_t>(nc) + 63) / 64;
    std::vector<std::uint64_t> reach(static_cast<std::size_t>(nc) * words, 0);
    std::vector<std::vector<int>> dag_ranked(nc);
    for (int c = 0; c < nc; ++c)
      for (int b : dag[c]) dag_ranked[rank[c]].push_back(rank[b]);
    for (int c = nc - 1; c >= 0; --c) {
      std::uint64_t* rc = &reach[c * words];
      rc[c / 64] |= std::uint64_t{1} << (c % 64);
      for (int b : dag_ranked[c]) {
        const std::uint64_t* rb = &reach[b * words];
        for (std::size_t w = 0; w < words; ++w) rc[w] |= rb[w];
      }
    }
    r.unreachable.assign(nc, {});
    for (int c = 0; c < nc; ++c)
      for (int b = 0; b < nc; ++b)
        if (!((reach[c * words + b / 64] >> (b % 64)) & 1)) r.unreachable[c].push_back(b);
  }

  std::ostringstream os;
  if (r.strongly_connected) {
    os << "strongly connected: every key image can reach every other (" << n << " key images)\n";
  } else {
    os << "NOT strongly connected: " << nc << " components; " << r.num_key_images_with_unreachable_goals
       << " of " << n << " key images cannot reach some goal\n";
    const int shown = std::min(nc, 20);
    for (int c = 0; c < shown; ++c) os << "  component " << c << ": " << describeKeys(r.components[c], *this) << "\n";
    if (nc > shown) os << "  ... " << (nc - shown) << " more components\n";
    if (!r.unreachable_truncated) {
      int lines = 0;
      for (int c = 0; c < nc && lines < 20; ++c) {
        if (r.unreachable[c].empty()) continue;
        os << "  component " << c << " cannot reach component" << (r.unreachable[c].size() > 1 ? "s" : "");
        std::size_t k = 0;
        for (; k < r.unreachable[c].size() && k < 12; ++k) os << " " << r.unreachable[c][k];
        if (k < r.unreachable[c].size()) os << " ... (" << r.unreachable[c].size() << " in all)";
        os << "\n";
        ++lines;
      }
    }
  }
  r.summary = os.str();
  return r;
}

}  // namespace vmnav
