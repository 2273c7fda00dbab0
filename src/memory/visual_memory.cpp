#include "vmnav/memory/visual_memory.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "memory/visual_memory_graph_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {


namespace {

std::string keyField(std::size_t i, const char* field) {
  return "key_images[" + std::to_string(i) + "]." + field;
}

void validateKey(const KeyImage& k, std::size_t i, const CameraRig& rig) {
  const bool have_camera = rig.camera.width() > 0 && rig.camera.height() > 0;
  if (!k.image.empty()) {
    if (k.image.type() != CV_8UC1)
      throw InputError("", keyField(i, "image"), "must be 8-bit gray (CV_8UC1), got type " +
                                                     std::to_string(k.image.type()));
    if (have_camera && (k.image.cols != rig.camera.width() || k.image.rows != rig.camera.height()))
      throw InputError("", keyField(i, "image"),
                       "size " + std::to_string(k.image.cols) + "x" + std::to_string(k.image.rows) +
                           " differs from the camera's " + std::to_string(rig.camera.width()) + "x" +
                           std::to_string(rig.camera.height()));
  }
  if (!k.features.consistent())
    throw InputError("", keyField(i, "features"),
                     std::to_string(k.features.keypoints.size()) + " keypoints but " +
                         std::to_string(k.features.descriptors.rows) + " descriptor rows");
  if (k.features.descriptors.rows > 0 && k.features.descriptors.depth() != CV_8U)
    throw InputError("", keyField(i, "features.descriptors"), "must be CV_8U binary descriptors");
  if (!k.global_descriptor.empty() && (k.global_descriptor.type() != CV_32FC1 || k.global_descriptor.rows != 1))
    throw InputError("", keyField(i, "global_descriptor"), "must be one CV_32F row");
  for (int j = 0; j < 3; ++j)
    if (!std::isfinite(k.odo_from_previous[j]))
      throw InputError("", keyField(i, "odo_from_previous"),
                       "component " + std::to_string(j) + " is " + formatValue(k.odo_from_previous[j]));
  if (!std::isfinite(k.dk) || k.dk <= 0.0)
    throw InputError("", keyField(i, "dk"), "must be finite and > 0, got " + formatValue(k.dk));
}

// Dijkstra visitor that stops the search once the goal is settled.
struct GoalReached {};
struct StopAtGoal : boost::default_dijkstra_visitor {
  explicit StopAtGoal(std::size_t goal) : goal_(goal) {}
  template <class Vertex, class G>
  void examine_vertex(Vertex u, const G&) const {
    if (static_cast<std::size_t>(u) == goal_) throw GoalReached{};
  }
  std::size_t goal_;
};

}  // namespace

VisualMemory::VisualMemory() : graph_(std::make_unique<Graph>()) {}
VisualMemory::VisualMemory(CameraRig r) : rig(std::move(r)), graph_(std::make_unique<Graph>()) {}
VisualMemory::~VisualMemory() = default;

VisualMemory::VisualMemory(const VisualMemory& o)
    : rig(o.rig),
      descriptor_options(o.descriptor_options),
      keys_(o.keys_),
      paths_(o.paths_),
      junctions_(o.junctions_),
      graph_(std::make_unique<Graph>(*o.graph_)),
      next_id_(o.next_id_),
      next_path_id_(o.next_path_id_) {}

VisualMemory& VisualMemory::operator=(const VisualMemory& o) {
  if (this != &o) {
    VisualMemory copy(o);
    *this = std::move(copy);
  }
  return *this;
}

VisualMemory::VisualMemory(VisualMemory&& o) noexcept
    : rig(std::move(o.rig)),
      descriptor_options(o.descriptor_options),
      keys_(std::move(o.keys_)),
      paths_(std::move(o.paths_)),
      junctions_(std::move(o.junctions_)),
      graph_(std::move(o.graph_)),
      next_id_(o.next_id_),
      next_path_id_(o.next_path_id_) {
  o.graph_ = std::make_unique<Graph>();
  o.keys_.clear();
  o.paths_.clear();
  o.junctions_.clear();
  o.next_id_ = o.next_path_id_ = 0;
}

VisualMemory& VisualMemory::operator=(VisualMemory&& o) noexcept {
  if (this != &o) {
    rig = std::move(o.rig);
    descriptor_options = o.descriptor_options;
    keys_ = std::move(o.keys_);
    paths_ = std::move(o.paths_);
    junctions_ = std::move(o.junctions_);
    std::swap(graph_, o.graph_);
    next_id_ = o.next_id_;
    next_path_id_ = o.next_path_id_;
    o.graph_ = std::make_unique<Graph>();
    o.keys_.clear();
    o.paths_.clear();
    o.junctions_.clear();
    o.next_id_ = o.next_path_id_ = 0;
  }
  return *this;
}

std::size_t VisualMemory::slot(int id, const char* what) const {
  auto it = graph_->slot_of.find(id);
  if (it == graph_->slot_of.end())
    throw InputError("", what, "no key image with id " + std::to_string(id) + " in the memory (" +
                                   std::to_string(keys_.size()) + " key images)");
  return it->second;
}

int VisualMemory::addPath(const std::string& name, std::vector<KeyImage> keys) {
  return insertPath(next_path_id_, name, std::move(keys), false);
}

int VisualMemory::restorePath(int path_id, const std::string& name, std::vector<KeyImage> keys) {
  return insertPath(path_id, name, std::move(keys), true);
}

int VisualMemory::insertPath(int path_id, const std::string& name, std::vector<KeyImage> keys, bool keep_ids) {
  if (keys.empty()) throw InputError("", "key_images", "a visual path needs at least one key image");
  if (path_id < 0) throw InputError("", "path.id", "must be >= 0, got " + std::to_string(path_id));
  if (graph_->path_slot_of.count(path_id))
    throw InputError("", "path.id", "duplicate path id " + std::to_string(path_id));
  if (keep_ids) {
    std::unordered_map<int, std::size_t> seen;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const int id = keys[i].id;
      if (id < 0) throw InputError("", keyField(i, "id"), "must be >= 0, got " + std::to_string(id));
      if (graph_->slot_of.count(id) || !seen.emplace(id, i).second)
        throw InputError("", keyField(i, "id"), "duplicate key image id " + std::to_string(id));
    }
  }
  const bool have_camera = rig.camera.width() > 0 && rig.camera.height() > 0;
  for (std::size_t i = 0; i < keys.size(); ++i) validateKey(keys[i], i, rig);
  // Everything validated: compute descriptors (may throw InputError on bad options)
  // before touching the memory, so that a failure leaves it unchanged.
  if (have_camera)
    for (auto& k : keys)
      if (k.global_descriptor.empty() && !k.image.empty())
        k.global_descriptor = computeGlobalDescriptor(k.image, rig.camera, descriptor_options);

  VisualPath path;
  path.id = path_id;
  path.name = name;
  const std::size_t first_slot = keys_.size();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    KeyImage& k = keys[i];
    if (!keep_ids) k.id = next_id_++;
    next_id_ = std::max(next_id_, k.id + 1);
    k.path_id = path_id;
    k.index = static_cast<int>(i);
    if (i == 0) k.odo_from_previous.setZero();
    path.key_ids.push_back(k.id);
    const std::size_t v = boost::add_vertex(graph_->g);
    assert(v == keys_.size());
    graph_->slot_of.emplace(k.id, v);
    keys_.push_back(std::move(k));
    if (i > 0) boost::add_edge(first_slot + i - 1, v, 1.0, graph_->g);
  }
  graph_->path_slot_of.emplace(path_id, paths_.size());
  paths_.push_back(std::move(path));
  next_path_id_ = std::max(next_path_id_, path_id + 1);
  return path_id;
}

bool VisualMemory::addJunction(int from, int to) {
  Junction j;
  j.from = from;
  j.to = to;
  return addJunction(j);
}

bool VisualMemory::addJunction(const Junction& j) {
  const std::size_t a = slot(j.from, "junction.from");
  const std::size_t b = slot(j.to, "junction.to");
  if (a == b) throw InputError("", "junction", "a junction cannot join key image " + std::to_string(j.from) + " to itself");
  if (!std::isfinite(j.weight) || j.weight <= 0.0)
    throw InputError("", "junction.weight", "must be finite and > 0, got " + formatValue(j.weight));
  for (const auto& e : junctions_)
    if (e.from == j.from && e.to == j.to) return false;
  boost::add_edge(a, b, j.weight, graph_->g);
  junctions_.push_back(j);
  return true;
}

void VisualMemory::clearJunctions() {
  Graph fresh;
  fresh.slot_of = graph_->slot_of;
  fresh.path_slot_of = graph_->path_slot_of;
  for (std::size_t i = 0; i < keys_.size(); ++i) boost::add_vertex(fresh.g);
  for (const auto& p : paths_)
    for (std::size_t i = 1; i < p.key_ids.size(); ++i)
      boost::add_edge(fresh.slot_of.at(p.key_ids[i - 1]), fresh.slot_of.at(p.key_ids[i]), 1.0, fresh.g);
  *graph_ = std::move(fresh);
  junctions_.clear();
}

bool VisualMemory::hasKeyImage(int id) const { return graph_->slot_of.count(id) != 0; }

const KeyImage& VisualMemory::keyImage(int id) const { return keys_[slot(id, "key_id")]; }

const VisualPath& VisualMemory::path(int path_id) const {
  auto it = graph_->path_slot_of.find(path_id);
  if (it == graph_->path_slot_of.end())
    throw InputError("", "path_id", "no visual path with id " + std::to_string(path_id));
  return paths_[it->second];
}

void VisualMemory::setPlaneDistance(int id, double dk, bool estimated) {
  if (!std::isfinite(dk) || dk <= 0.0)
    throw InputError("", "dk", "must be finite and > 0, got " + formatValue(dk));
  KeyImage& k = keys_[slot(id, "key_id")];
  k.dk = dk;
  k.dk_estimated = estimated;
}

void VisualMemory::setGlobalDescriptor(int id, const cv::Mat& d) {
  if (d.type() != CV_32FC1 || d.rows != 1)
    throw InputError("", "global_descriptor", "must be one CV_32F row");
  keys_[slot(id, "key_id")].global_descriptor = d.clone();
}

std::vector<int> VisualMemory::successors(int id) const {
  std::vector<int> out;
  for (auto [e, end] = boost::out_edges(slot(id, "key_id"), graph_->g); e != end; ++e)
    out.push_back(keys_[boost::target(*e, graph_->g)].id);
  return out;
}

std::vector<int> VisualMemory::predecessors(int id) const {
  std::vector<int> out;
  for (auto [e, end] = boost::in_edges(slot(id, "key_id"), graph_->g); e != end; ++e)
    out.push_back(keys_[boost::source(*e, graph_->g)].id);
  return out;
}

bool VisualMemory::canReach(int from_id, int to_id) const {
  const std::size_t a = slot(from_id, "from"), b = slot(to_id, "to");
  if (a == b) return true;
  std::vector<char> seen(keys_.size(), 0);
  std::deque<std::size_t> queue{a};
  seen[a] = 1;
  while (!queue.empty()) {
    const std::size_t u = queue.front();
    queue.pop_front();
    for (auto [e, end] = boost::out_edges(u, graph_->g); e != end; ++e) {
      const std::size_t v = boost::target(*e, graph_->g);
      if (v == b) return true;
      if (!seen[v]) {
        seen[v] = 1;
        queue.push_back(v);
      }
    }
  }
  return false;
}

Route VisualMemory::planRoute(int start_id, int goal_id) const {
  const std::size_t s = slot(start_id, "start"), t = slot(goal_id, "goal");
  Route route;
  const std::size_t n = keys_.size();
  std::vector<std::size_t> pred(n);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  for (std::size_t v = 0; v < n; ++v) pred[v] = v;
  try {
    boost::dijkstra_shortest_paths(
        graph_->g, s,
        boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, graph_->g)))
            .distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, graph_->g)))
            .distance_inf(std::numeric_limits<double>::infinity())
            .visitor(StopAtGoal(t)));
  } catch (const GoalReached&) {
  }
  if (!(dist[t] < std::numeric_limits<double>::max())) {
    const KeyImage& a = keys_[s];
    const KeyImage& b = keys_[t];
    route.reason = "goal key image " + std::to_string(goal_id) + " (path " + std::to_string(b.path_id) + " index " +
                   std::to_string(b.index) + ") cannot be reached from key image " + std::to_string(start_id) +
                   " (path " + std::to_string(a.path_id) + " index " + std::to_string(a.index) +
                   "): no chain of path and junction edges leads there (see the connectivity report)";
    return route;
  }
  std::vector<std::size_t> chain;
  for (std::size_t v = t;; v = pred[v]) {
    chain.push_back(v);
    if (v == s) break;
    if (pred[v] == v || chain.size() > n) {  // cannot happen: the goal was settled
      route.reason = "internal error: broken predecessor chain";
      return route;
    }
  }
  std::reverse(chain.begin(), chain.end());
  std::vector<int> ids;
  ids.reserve(chain.size());
  for (std::size_t v : chain) ids.push_back(keys_[v].id);
  Route planned = routeOf(ids);
  planned.cost = dist[t];
  return planned;
}

Route VisualMemory::routeOf(const std::vector<int>& key_ids) const {
  Route route;
  for (int id : key_ids) {
    const KeyImage& k = keys_[slot(id, "route")];
    RouteStep step{k.id, k.path_id, k.index};
    const bool extends = !route.segments.empty() && route.segments.back().path_id == k.path_id &&
                         route.segments.back().last_index + 1 == k.index;
    if (extends) {
      route.segments.back().last_index = k.index;
    } else {
      route.segments.push_back(RouteSegment{k.path_id, k.index, k.index, static_cast<int>(route.steps.size())});
    }
    route.steps.push_back(step);
  }
  route.found = !route.steps.empty();
  return route;
}

}  // namespace vmnav
