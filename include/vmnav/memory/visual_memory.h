#pragma once
/// @file
/// The visual memory: key images organised in visual paths, and the directed
/// graph over key images used for route planning (docs/design.md §2.7, paper §2).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/connectivity.h"
#include "vmnav/memory/global_descriptor.h"
#include "vmnav/memory/junction.h"
#include "vmnav/memory/key_image.h"
#include "vmnav/memory/visual_route.h"

namespace vmnav {

/// Key images, visual paths and junctions, with a directed graph over key images
/// (Boost.Graph inside): one edge `k → k+1` of weight 1 between consecutive key
/// images of each path, plus one edge per junction.
///
/// The graph is kept in step with addPath() and addJunction(); queries
/// (connectivity(), planRoute()) are const and may run concurrently.
/// Key image ids are unique over the memory; path ids too.
class VisualMemory {
 public:
  /// More strongly connected components than this: ConnectivityReport leaves the
  /// pairwise `unreachable` table out.
  static constexpr int kMaxReportedComponents = 4096;

  /// An empty memory with no camera (graph-only uses).
  VisualMemory();
  /// An empty memory for images of `rig`.
  explicit VisualMemory(CameraRig rig);
  ~VisualMemory();
  /// Deep copy (key images share their cv::Mat pixel buffers, as cv::Mat copies do).
  VisualMemory(const VisualMemory& other);
  /// Deep copy assignment, see the copy constructor.
  VisualMemory& operator=(const VisualMemory& other);
  /// Move; `other` is left an empty memory (no camera).
  VisualMemory(VisualMemory&& other) noexcept;
  /// Move assignment; `other` is left an empty memory.
  VisualMemory& operator=(VisualMemory&& other) noexcept;

  /// The camera the key images were taken with, and its pose on the robot.
  CameraRig rig;
  /// Options the global descriptors were (and queries must be) computed with.
  GlobalDescriptorOptions descriptor_options;

  /// Appends a visual path. Assigns the key images fresh ids (one more than the
  /// largest id so far, increasing), fills `path_id` and `index`, computes missing
  /// global descriptors when the rig's camera is valid and the image present, and
  /// adds the path edges. Returns the new path id.
  /// Throws InputError (file "", field "key_images[i].<field>") on an empty list,
  /// a non-CV_8UC1 image or one of another size than the camera's, inconsistent
  /// features, non-finite odometry, or a non-finite or non-positive dk.
  int addPath(const std::string& name, std::vector<KeyImage> keys);

  /// Like addPath() but keeps the key images' own ids and the given path id (for
  /// loaders). Throws InputError on an id already in the memory or negative.
  int restorePath(int path_id, const std::string& name, std::vector<KeyImage> keys);

  /// Adds a junction edge `from → to` of weight 1. Returns false (and changes
  /// nothing) when the same junction already exists. Throws InputError on unknown
  /// ids or `from == to`.
  bool addJunction(int from, int to);
  /// Adds a junction with its evidence and weight (same checks, weight > 0 finite).
  bool addJunction(const Junction& junction);
  /// Removes every junction (e.g. before running findJunctions() again).
  void clearJunctions();

  /// True when a key image with this id exists.
  bool hasKeyImage(int id) const;
  /// The key image with this id. Throws InputError on an unknown id.
  const KeyImage& keyImage(int id) const;
  /// All key images, in insertion order (path after path, in path order).
  const std::vector<KeyImage>& keyImages() const { return keys_; }
  /// Number of key images.
  std::size_t size() const { return keys_.size(); }
  /// True when there is no key image.
  bool empty() const { return keys_.empty(); }
  /// The visual paths, in insertion order.
  const std::vector<VisualPath>& paths() const { return paths_; }
  /// The path with this id. Throws InputError on an unknown id.
  const VisualPath& path(int path_id) const;
  /// The junctions, in insertion order.
  const std::vector<Junction>& junctions() const { return junctions_; }

  /// Sets the plane distance of a key image (m, finite, > 0).
  void setPlaneDistance(int id, double dk, bool estimated);
  /// Sets a key image's global descriptor (CV_32F row).
  void setGlobalDescriptor(int id, const cv::Mat& descriptor);

  /// Ids of the key images reachable by one edge from `id` (path edge or junction).
  std::vector<int> successors(int id) const;
  /// Ids of the key images with an edge to `id`.
  std::vector<int> predecessors(int id) const;

  /// Strongly connected components and who cannot reach whom (Boost
  /// strong_components on the graph).
  ConnectivityReport connectivity() const;
  /// True when a route from `from_id` to `to_id` exists. Throws InputError on
  /// unknown ids.
  bool canReach(int from_id, int to_id) const;

  /// The minimum-cost route (Dijkstra, Boost.Graph) from `start_id` to `goal_id`,
  /// both included, as the concatenation of path subsets. `found = false` with a
  /// reason when the goal cannot be reached. Throws InputError on unknown ids.
  Route planRoute(int start_id, int goal_id) const;
  /// The route through `key_ids` in this order (e.g. a route a navigator
  /// reported by its key image ids), with its path segments as planRoute()
  /// builds them; `found` when it is not empty, `cost` 0. Throws InputError on
  /// an unknown id.
  Route routeOf(const std::vector<int>& key_ids) const;

 private:
  struct Graph;  // Boost adjacency_list and the id <-> vertex maps
  int insertPath(int path_id, const std::string& name, std::vector<KeyImage> keys, bool keep_ids);
  std::size_t slot(int id, const char* what) const;

  std::vector<KeyImage> keys_;
  std::vector<VisualPath> paths_;
  std::vector<Junction> junctions_;
  std::unique_ptr<Graph> graph_;
  int next_id_ = 0;       // one more than the largest key image id
  int next_path_id_ = 0;  // one more than the largest path id
};

}  // namespace vmnav
