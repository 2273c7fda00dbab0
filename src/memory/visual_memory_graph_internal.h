#pragma once
// The Boost graph behind VisualMemory (its pimpl), shared by the files that
// implement VisualMemory: visual_memory.cpp (paths, junctions, routes) and
// visual_memory_connectivity.cpp (strongly connected components).

#include <cstddef>
#include <unordered_map>

#include <boost/graph/adjacency_list.hpp>

#include "vmnav/memory/visual_memory.h"

namespace vmnav {

struct VisualMemory::Graph {
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, boost::no_property,
                                  boost::property<boost::edge_weight_t, double>>;
  G g;
  std::unordered_map<int, std::size_t> slot_of;       // key id -> vertex (= index in keys_)
  std::unordered_map<int, std::size_t> path_slot_of;  // path id -> index in paths_
};

}  // namespace vmnav
