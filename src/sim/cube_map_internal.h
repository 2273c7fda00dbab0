#pragma once
// Private: the cube-map resampling of the renderer (docs/design.md §7). Cameras
// that are not distortion-free pinholes are rendered as up to six perspective
// faces around the camera centre, stacked in one buffer, and each image pixel is
// resampled from them through a lookup table of bilinear taps built once from
// CentralCamera::lift. Pure CPU work: nothing here calls GL.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vmnav/camera/central_camera.h"

namespace vmnav {
namespace sim_internal {

/// Rotation cRf of cube face `i` (0-5: looking along +X, -X, +Y, -Y, +Z, -Z of the
/// camera frame). Each face frame has z along its axis; (x, y) are the face
/// image's right and down directions.
Eigen::Matrix3d cubeFaceRotation(int i);

/// The cube face (0-5, as cubeFaceRotation) that ray `r` (camera frame, any norm)
/// crosses: the axis of its largest component, ties towards X, then Y.
int cubeFaceOf(const Eigen::Vector3d& r);

/// The layout of the cube buffer and the per-pixel lookup table.
///
/// Face `i` is a square of faceSize(i) px with focal faceFocal(i) px and principal
/// point ((n - 1) / 2, (n - 1) / 2): face pixel (x, y) looks along
/// cRf [(x - c) / f, (y - c) / f, 1]. Used faces are stacked in the buffer, face i
/// from row faceOffset(i), in rows of bufferWidth() px.
class CubeMapTable {
 public:
  /// One bilinear sample of the cube buffer.
  struct Tap {
    std::int32_t offset;   ///< pixel index of the top-left neighbour in the buffer (row-major)
    std::uint16_t fx, fy;  ///< fractions towards the right and lower neighbours, times 256
  };

  /// Builds the table of `camera`'s visible pixels. Faces are `face_size` px
  /// (16-4096), or with 0, sized so that no face pixel is larger than an image
  /// pixel anywhere times `resolution_scale` (dimensionless). A pixel covering
  /// several face pixels gets up to 3 x 3 taps (anti-aliasing).
  CubeMapTable(const CentralCamera& camera, int face_size, double resolution_scale);

  /// True when some pixel samples face `i`.
  bool faceUsed(int i) const { return face_used_[i]; }
  /// Number of faces sampled.
  int facesUsed() const;
  /// Side of face `i` (px), 0 when unused.
  int faceSize(int i) const { return face_size_[i]; }
  /// Side of the largest face (px).
  int largestFace() const { return largest_face_; }
  /// Focal of face `i` (px).
  double faceFocal(int i) const { return (face_size_[i] - 2) / 2.0; }
  /// First buffer row of face `i`.
  int faceOffset(int i) const { return face_off_[i]; }
  /// Part of face `i` that the taps read (px, face coordinates); empty when unused.
  const cv::Rect& faceRect(int i) const { return face_rect_[i]; }
  /// Rectangles of face `i` (px, buffer coordinates: x, and the row from the
  /// buffer's first) inside faceRect(i) that no tap reads, made of whole 4 x 4
  /// blocks of the buffer in which no tap reads any pixel: the rasterizer can skip
  /// them (docs/design.md §7.2).
  const std::vector<cv::Rect>& unreadBlocks(int i) const { return unread_[i]; }
  /// Rotation cRf of face `i` (cubeFaceRotation(i)).
  const Eigen::Matrix3d& faceRotation(int i) const { return cRf_[i]; }
  /// Buffer width (px): the largest face side.
  int bufferWidth() const { return buf_stride_; }
  /// Buffer height (px): the sum of the used faces' sides.
  int bufferRows() const { return buf_rows_; }

  /// The taps of image pixel (u, v), [first, last); none for a pixel outside the
  /// field of view. One tap samples the pixel centre's ray; n x n taps sample the
  /// rays of (u + (i + 0.5) / n - 0.5, v + (j + 0.5) / n - 0.5), j major.
  std::pair<const Tap*, const Tap*> taps(int u, int v) const;

  /// The image (CV_8UC3 BGR, or CV_8UC1 gray from a gray copy of the faces)
  /// resampled from a cube buffer `bgra` of bufferRows() x bufferWidth() BGRA
  /// pixels: each pixel is the rounded mean of its taps, 0 without any.
  /// Rows of the image are split over threads, and a gray image takes a path of
  /// its own; integer arithmetic throughout, so the pixels are those of
  /// resampleReference() bit for bit.
  cv::Mat resample(const std::uint8_t* bgra, bool gray);
  /// The same image by the original single-thread loop (kept to compare against).
  cv::Mat resampleReference(const std::uint8_t* bgra, bool gray);

 private:
  void sizeFaces(const std::vector<char>& valid, const std::vector<signed char>& fid,
                 const std::array<double, 6>& spacing_min, int face_size, double resolution_scale);
  void addTap(const Eigen::Vector3d& r);
  Eigen::Vector2d onFace(int i, const Eigen::Vector3d& r) const;

  int width_ = 0, height_ = 0;  // image size (px)
  std::array<Eigen::Matrix3d, 6> cRf_;
  std::array<bool, 6> face_used_{};
  std::array<int, 6> face_size_{};
  std::array<int, 6> face_off_{};
  std::array<cv::Rect, 6> face_rect_;
  std::array<bool, 6> any_tap_{};  // while building: some tap reads the face
  int largest_face_ = 0;
  int buf_stride_ = 0, buf_rows_ = 0;
  void findUnreadBlocks();
  std::array<std::vector<cv::Rect>, 6> unread_;
  std::vector<std::int32_t> tap_start_;  // per image pixel, size W*H+1
  std::vector<Tap> taps_;
  cv::Mat gray_faces_;  // gray copy of the cube buffer
};

}  // namespace sim_internal
}  // namespace vmnav
