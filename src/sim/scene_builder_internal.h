#pragma once
// Private: the renderer's static scene as lit triangles, built on the CPU from a
// World (docs/design.md §7): tessellation, per-surface gains and baked lighting.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace sim_internal {

/// One vertex as the renderer draws it: position in the world (m), texture
/// coordinates (texture repeats) and the baked light as an RGB colour (0-1).
struct SceneVertex {
  float x, y, z;
  float s, t;
  float r, g, b;
};

/// A piece of static geometry with one texture, culled and sorted per view.
struct SceneItem {
  int texture = 0;                   ///< index into World::textures
  bool poster = false;               ///< drawn with a polygon offset over its wall
  Eigen::Vector3d lo, hi;            ///< bounding box in the world (m)
  std::vector<SceneVertex> vertices; ///< triangles, three vertices each
};

/// The tessellated scene and how its textures are used.
struct SceneGeometry {
  std::vector<SceneItem> items;  ///< in drawing-list order
  std::vector<bool> used;        ///< per world texture: drawn by some item
  std::vector<bool> tiled;       ///< per world texture: repeated (else clamped, posters)
};

/// Tessellates a World into lit triangles. Surfaces are cut into cells of
/// `RendererOptions::lighting_cell` for the per-vertex Lambert lighting, long
/// walls and large floors into pieces so that culling stays effective. The
/// per-surface gains are drawn from `appearance_seed` in a fixed order.
class SceneBuilder {
 public:
  /// Keeps a reference to `world`, which must outlive the builder.
  SceneBuilder(const World& world, const RendererOptions& options);

  /// The static scene: walls, floor, ceiling, boxes, then posters. Throws
  /// InputError on a material naming an unknown texture. Call once (it draws the
  /// per-surface gains).
  SceneGeometry build();
  /// The triangles of extra boxes (occluders): uniform gray modulated by the light.
  std::vector<SceneVertex> extraBoxes(const std::vector<RenderBox>& boxes) const;

 private:
  double surfaceGain();
  Eigen::Vector3d lightAt(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double gain) const;
  void addFace(std::vector<SceneVertex>& out, const Eigen::Vector3d& o, const Eigen::Vector3d& R,
               const Eigen::Vector3d& U, double w, double h, double tw, double th, double gain) const;
  void addFaceTex(std::vector<SceneVertex>& out, const Eigen::Vector3d& o, const Eigen::Vector3d& R,
                  const Eigen::Vector3d& U, double w, double h, double tw, double th, double gain, double s0,
                  double t0 = 0.0) const;
  void addBox(std::vector<SceneVertex>& out, const Eigen::Vector3d& c, const Eigen::Vector3d& ex,
              const Eigen::Vector3d& ey, const Eigen::Vector3d& size, double tw, double th, double gain,
              bool bottom = false) const;
  int textureIndex(const std::string& name) const;
  void addItem(SceneGeometry& scene, std::vector<SceneVertex>& v, int texture, bool poster) const;
  void addWall(SceneGeometry& scene, const Wall& w);
  void addHorizontal(SceneGeometry& scene, const HorizontalSurface& s, bool up);

  const World& world_;
  RendererOptions opt_;
  cv::RNG gain_rng_;
};

/// The 64 x 64 coarse gray pattern (BGR) that textures the extra boxes.
cv::Mat extraBoxPattern();

}  // namespace sim_internal
}  // namespace vmnav
