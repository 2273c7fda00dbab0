#pragma once
/// @file
/// Offscreen rendering (OSMesa) of a World through a CentralCamera.

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/central_camera.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// Options of Renderer.
struct RendererOptions {
  double near_clip = 0.02;   ///< nearest rendered distance (m)
  double far_clip = 80.0;    ///< farthest rendered distance (m)
  /// Side of each cube-map face (px) for catadioptric or distorted cameras;
  /// 0 chooses it from the camera's finest angular resolution.
  int cube_face_size = 0;
  /// Scales the automatic face size (dimensionless). At 1 no face pixel is larger
  /// than an image pixel anywhere; the default trades a little sharpness at the
  /// finest part of the image (a catadioptric image's rim) for speed.
  double cube_resolution_scale = 0.75;
  /// Maximum anisotropic texture filtering (1 = off). Sharper floors at grazing
  /// angles, but about 3x the rendering time in the software rasterizer.
  int anisotropy = 1;
  /// How textures are filtered between mip levels (docs/design.md §7.2).
  enum class MipFilter {
    trilinear,      ///< blend of the two nearest mip levels (GL_LINEAR_MIPMAP_LINEAR): the images of the memories
    nearest_level,  ///< bilinear in the nearest mip level only: about a third less rasterization, other images
  };
  /// Mip filtering; `nearest_level` is faster but changes every image (by a few
  /// gray levels on average), so the default keeps the images the memories, the
  /// figures and the closed-loop tests were made with.
  MipFilter mip_filter = MipFilter::trilinear;
  /// Renders a catadioptric or distorted camera as before docs/design.md §7.2's
  /// savings: every pixel of the faces' read rectangles shaded, and the cube map
  /// resampled by the original single-thread loop. The default (false) skips the
  /// blocks no pixel reads and splits the resampling over threads, with the same
  /// pixels bit for bit; the reference is kept to compare against (the test
  /// sim_render_paths_test, bench/sim_bench.cpp). No effect on a direct
  /// perspective render.
  bool reference_path = false;
  double lighting_cell = 1.0; ///< surfaces are subdivided into cells this size for the baked lighting (m)
  /// Relative standard deviation of a per-surface brightness factor (lighting
  /// that differs from surface to surface, drawn once from `appearance_seed`).
  double surface_gain_sigma = 0.0;
  std::uint64_t appearance_seed = 1;  ///< seed of the per-surface factors
  /// Throws InputError naming every bad field and value.
  void validate() const;
};

/// An extra box drawn in the scene for one frame (e.g. an occluder); not in the
/// physics.
struct RenderBox {
  vpHomogeneousMatrix wMb;             ///< box centre and orientation in the world (m)
  Eigen::Vector3d size{0.3, 0.3, 0.3}; ///< extents along the box axes (m)
  double gray = 90.0;                  ///< uniform colour, 0-255, modulated by a coarse pattern
};

/// Renders a World as seen by a central camera.
///
/// A pinhole camera without distortion is rendered directly with a projection
/// built from K (pixel (0, 0) is the centre of the top-left pixel). Any other
/// camera (xi > 0 or distortion) is rendered as a cube map of perspective faces
/// around the camera centre, resampled per pixel (bilinear) through a lookup table
/// of `CentralCamera::lift` built once; pixels outside the field-of-view mask are
/// black (0).
///
/// Each Renderer owns an OSMesa context (creation takes tens of ms); reuse it.
/// A Renderer may be used from one thread at a time. Renderers in different
/// threads are safe together: their calls into Mesa (creation, drawing and
/// read-back, destruction) take one process-wide lock, as Mesa's llvmpipe reads
/// the other contexts' state unsynchronized; the work outside Mesa (culling,
/// the cube-map resampling, colour conversion) runs in parallel.
class Renderer {
 public:
  /// Builds the GL scene (textures, baked lighting). Throws InputError on bad
  /// options or textures, std::runtime_error when OSMesa fails.
  Renderer(const World& world, const CentralCamera& camera, const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Colour image (CV_8UC3, BGR) seen from camera pose `wMc` (camera frame: x
  /// right, y down, z along the optical / mirror axis).
  cv::Mat renderBgr(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra = {});
  /// 8-bit gray image (CV_8UC1) seen from `wMc`.
  cv::Mat renderGray(const vpHomogeneousMatrix& wMc, const std::vector<RenderBox>& extra = {});

  /// The camera rendered.
  const CentralCamera& camera() const;
  /// The options in use.
  const RendererOptions& options() const;
  /// Side of the largest cube-map face (px; faces are sized to the image resolution
  /// they serve), 0 for a direct perspective render.
  int cubeFaceSize() const;
  /// Number of cube faces rendered per frame (0 for a direct perspective render).
  int cubeFacesUsed() const;
  /// Releases the renderer's GL context from the calling thread when it is
  /// current there, so that another thread can render (a GL context is current
  /// in one thread at a time; rendering makes it current in the calling thread).
  void releaseContext();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renders one gray view of `world` from `wMc` with the rig's camera, without
/// physics or image effects. Keeps a small per-thread cache of Renderers keyed on
/// the world and the camera (their operator==, every field), so repeated calls are
/// fast and a changed world or camera gets a renderer of its own.
cv::Mat renderView(const World& world, const CameraRig& rig, const vpHomogeneousMatrix& wMc);
/// Same, with the camera given directly.
cv::Mat renderView(const World& world, const CentralCamera& camera, const vpHomogeneousMatrix& wMc);
/// Colour (BGR) variant of renderView.
cv::Mat renderViewBgr(const World& world, const CentralCamera& camera,
                      const vpHomogeneousMatrix& wMc);

}  // namespace vmnav
