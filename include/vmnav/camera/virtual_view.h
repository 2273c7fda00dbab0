#pragma once
/// @file
/// A virtual view: the image one central camera took, as another central camera
/// would have taken it from the same centre (docs/design.md §2.11, mixed
/// cameras).
///
/// Both cameras are central, so a pixel of the target camera is a ray, and the
/// same ray, turned into the source camera's frame, is a pixel of the source
/// image: the warp is exact for directions, whatever the scene's depth, as long
/// as the two centres coincide. When they do not (two rigs whose cameras sit at
/// different places on the robot), the warp is still the one of the rays through
/// the source centre, and a point at depth d is displaced by about
/// centre offset / d rad: centreOffset() says by how much the centres differ.
///
/// Where the target samples the source more coarsely than the source's pixels
/// (a narrow perspective view warped into a panorama), the source is low-passed
/// first, by the median ratio of pixel footprints over the target's valid pixels,
/// so that the virtual view does not alias.

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/central_camera.h"

namespace vmnav {

/// The map from a target camera's pixels to a source camera's pixels through
/// their shared centre, computed once, applied to any number of images.
class VirtualView {
 public:
  /// `tRs`: the rotation of the source camera frame in the target camera frame
  /// (a ray tX = tRs sX). Throws InputError when a camera is invalid or `tRs` is
  /// not a rotation.
  VirtualView(const CentralCamera& source, const CentralCamera& target, const Eigen::Matrix3d& tRs);
  /// The view of `source`'s camera as `target`'s camera would see it on the same
  /// robot: tRs from the two rigs' rMc; centreOffset() is the distance between
  /// the two camera centres in the robot frame.
  static VirtualView betweenRigs(const CameraRig& source, const CameraRig& target);

  /// The target camera's image of the source camera's `image` (CV_8UC1 or
  /// CV_8UC3, of the source camera's size; InputError otherwise): bilinear,
  /// low-passed first where the target samples coarsely; 0 where the target sees
  /// what the source does not (validMask()).
  cv::Mat warp(const cv::Mat& image) const;
  /// 255 on the target's pixels whose ray the source sees (inside its image and
  /// its field of view) and the target sees too, 0 elsewhere (CV_8UC1, target size).
  const cv::Mat& validMask() const { return valid_; }
  /// Share of the target's field of view that the source sees (0..1).
  double overlap() const { return overlap_; }
  /// Median, over the valid target pixels, of the source pixels per target pixel
  /// (> 1: the target samples the source coarsely; < 1: the virtual view is
  /// magnified, blurred compared with the target's own images).
  double scale() const { return scale_; }
  /// Distance between the camera centres (m; 0 unless made by betweenRigs()).
  double centreOffset() const { return centre_offset_; }

  /// The source pixel seen at target pixel `px_t` (nullopt outside the overlap).
  std::optional<Eigen::Vector2d> toSource(const Eigen::Vector2d& px_t) const;
  /// The target pixel that sees source pixel `px_s` (nullopt outside the overlap).
  std::optional<Eigen::Vector2d> toTarget(const Eigen::Vector2d& px_s) const;

  /// The source camera.
  const CentralCamera& source() const { return source_; }
  /// The target camera.
  const CentralCamera& target() const { return target_; }
  /// The rotation of the source camera frame in the target camera frame.
  const Eigen::Matrix3d& tRs() const { return tRs_; }

 private:
  CentralCamera source_, target_;
  Eigen::Matrix3d tRs_;
  cv::Mat map_x_, map_y_;  // CV_32F, target size: source pixel of each target pixel (-1: none)
  cv::Mat valid_;
  cv::Mat invalid_;  // valid_ == 0, once: warp() clears those pixels every frame
  double overlap_ = 0.0;
  double scale_ = 1.0;
  double centre_offset_ = 0.0;
};

}  // namespace vmnav
