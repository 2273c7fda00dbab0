#pragma once
/// @file
/// A key image of a visual path and the visual path itself (paper §2.1.1).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vmnav/tracking/key_features.h"

namespace vmnav {

/// One key image of the visual memory: a view stored at teach time, with what
/// navigation needs to servo onto it and localization needs to recognise it.
/// No absolute pose: only the odometric displacement from the previous key image
/// of the same path.
struct KeyImage {
  int id = -1;        ///< unique id in the memory (>= 0), assigned by VisualMemory::addPath()
  int path_id = -1;   ///< id of the visual path it belongs to (filled by VisualMemory)
  int index = -1;     ///< position in its path, from 0 (filled by VisualMemory)
  cv::Mat image;      ///< 8-bit gray image (CV_8UC1) of the camera's size; may be empty in graph-only uses
  KeyFeatures features;  ///< point features for matching (ORB-like binary descriptors)
  /// Global descriptor (one CV_32F row, see global_descriptor.h). Empty: computed by
  /// VisualMemory::addPath() from `image` when the memory's camera is valid.
  cv::Mat global_descriptor;
  /// Odometric displacement from the previous key image of the path, expressed in
  /// the previous key image's robot frame: (dx (m), dy (m), dyaw (rad)).
  /// Zero for the first key image of a path.
  Eigen::Vector3d odo_from_previous = Eigen::Vector3d::Zero();
  double dk = 1.0;            ///< distance of the reference plane to this key camera (m), > 0
  bool dk_estimated = false;  ///< true when `dk` was estimated (odometry + homography), false: nominal
  /// Unit normal of that plane in the key camera frame, estimated with `dk` at
  /// teach time (odometry + homography); zero when unknown. Navigation keeps it
  /// fixed when it sees the same plane, which removes the yaw / lateral ambiguity
  /// of a distant plane and gives the state the metric scale of `dk`.
  Eigen::Vector3d nk = Eigen::Vector3d::Zero();
  /// Share of this key image's features that the navigating camera can see
  /// (0..1): 1 for the memory's own camera; for a key view of another camera
  /// (memory/virtual_memory.h), the share of the taught features that fall in
  /// its view. Navigation reports a key view left with fewer features than an
  /// estimate needs (NavigatorOptions::min_correspondences). Not stored.
  double view_share = 1.0;
};

/// An ordered sequence of key images taught in one go (paper's Ψ_p). Its weight
/// is its cardinality (number of key images).
struct VisualPath {
  int id = -1;                ///< unique path id in the memory (>= 0)
  std::string name;           ///< human-readable name (e.g. "room1", "corridor"); may be empty
  std::vector<int> key_ids;   ///< key image ids in teach order
  /// The weight of the path (paper §2.1.1): its number of key images.
  int weight() const { return static_cast<int>(key_ids.size()); }
};

}  // namespace vmnav
