#pragma once
/// @file
/// A simulated indoor scene: textured walls, floor, ceiling, posters, boxes and
/// lights, and its YAML scene file (documented in `share/worlds/README.md`).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vmnav/sim/pose2d.h"

namespace vmnav {

/// A texture: an image file or a procedural, deterministic generator.
struct TextureSpec {
  std::string name;       ///< key used by surfaces
  std::string file;       ///< image file (resolved path); empty for a procedural texture
  /// Procedural generator when `file` is empty: "noise", "brick", "wood", "shapes",
  /// "tiles", "checker", "solid".
  std::string generator;
  int width = 512;        ///< generated image width (px)
  int height = 512;       ///< generated image height (px)
  std::uint64_t seed = 1; ///< generator seed
  std::array<double, 3> color_a{{180, 170, 150}};  ///< main colour, RGB 0-255
  std::array<double, 3> color_b{{60, 55, 50}};     ///< second colour, RGB 0-255
  /// Size of the generated pattern relative to the default (dimensionless): at 1,
  /// bricks of 256 x 85 px, tiles of 256 px, planks of 170 px, shapes of about
  /// 61 px, noise blobs of 128 px.
  double feature_scale = 1.0;
  int cells = 8;          ///< checker: number of squares along the width (and height)
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const TextureSpec& a, const TextureSpec& b);
/// Negation of operator==.
inline bool operator!=(const TextureSpec& a, const TextureSpec& b) { return !(a == b); }

/// How a surface is textured.
struct Material {
  std::string texture;        ///< name of a TextureSpec of the world
  double tile_width = 2.0;    ///< one texture repeat along the surface's width (m)
  double tile_height = 2.0;   ///< one texture repeat along the surface's height (m)
  double brightness = 1.0;    ///< multiplies the lit colour (dimensionless)
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Material& a, const Material& b);
/// Negation of operator==.
inline bool operator!=(const Material& a, const Material& b) { return !(a == b); }

/// A vertical wall: a box of `thickness` centred on the segment a-b, from the
/// floor up to `height`. Both faces carry the material.
struct Wall {
  Eigen::Vector2d a{0, 0};    ///< segment start in the world frame (m)
  Eigen::Vector2d b{1, 0};    ///< segment end (m)
  double height = 2.5;        ///< (m)
  double thickness = 0.1;     ///< (m)
  Material material;          ///< texture and colour of both faces
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Wall& a, const Wall& b);
/// Negation of operator==.
inline bool operator!=(const Wall& a, const Wall& b) { return !(a == b); }

/// A horizontal surface (floor at z = 0 or ceiling) over a rectangle.
struct HorizontalSurface {
  Eigen::Vector2d min{0, 0};  ///< lower corner (m)
  Eigen::Vector2d max{1, 1};  ///< upper corner (m)
  double z = 0.0;             ///< height (m)
  Material material;          ///< texture and colour
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const HorizontalSurface& a, const HorizontalSurface& b);
/// Negation of operator==.
inline bool operator!=(const HorizontalSurface& a, const HorizontalSurface& b) { return !(a == b); }

/// A flat rectangular picture: centre, facing direction and size. The picture's
/// top row is at the top; seen from the front, its first column is on the left.
struct Poster {
  Eigen::Vector3d center{0, 0, 1.2};  ///< (m)
  double facing = 0.0;  ///< direction of the poster's normal (towards the viewer), from x_w (rad)
  double width = 1.0;   ///< (m)
  double height = 1.0;  ///< (m)
  Material material;    ///< the texture spans the whole poster (tiles ignored)
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Poster& a, const Poster& b);
/// Negation of operator==.
inline bool operator!=(const Poster& a, const Poster& b) { return !(a == b); }

/// A box standing on the floor (static obstacle, collides with the robot).
struct Box {
  Eigen::Vector2d center{0, 0};      ///< (m)
  Eigen::Vector3d size{0.5, 0.5, 0.5}; ///< x, y, z extents before the yaw rotation (m)
  double yaw = 0.0;                  ///< (rad)
  Material material;                 ///< texture and colour of every face
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Box& a, const Box& b);
/// Negation of operator==.
inline bool operator!=(const Box& a, const Box& b) { return !(a == b); }

/// A point light (lighting is baked per vertex: Lambert, no shadows).
struct Light {
  Eigen::Vector3d position{0, 0, 2.4};  ///< (m)
  double intensity = 0.5;  ///< contribution at `range` metres, facing (dimensionless)
  double range = 3.0;      ///< distance where the intensity halves (m)
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Light& a, const Light& b);
/// Negation of operator==.
inline bool operator!=(const Light& a, const Light& b) { return !(a == b); }

/// A complete scene.
struct World {
  std::string name;            ///< informative
  std::string source;          ///< file it was loaded from (informative)
  std::vector<TextureSpec> textures;  ///< textures the materials refer to by name
  std::vector<Wall> walls;            ///< vertical walls
  HorizontalSurface floor;     ///< z = 0
  bool has_ceiling = true;     ///< false: open sky (no ceiling drawn)
  HorizontalSurface ceiling;   ///< seen from below
  std::vector<Poster> posters;  ///< textured rectangles on walls
  std::vector<Box> boxes;       ///< obstacles
  std::vector<Light> lights;    ///< point lights
  double ambient = 0.5;        ///< ambient light level (dimensionless, 0-1)
  Pose2D spawn;                ///< default robot pose

  /// The texture named `name`, or nullptr.
  const TextureSpec* findTexture(const std::string& name) const;
  /// Throws InputError naming every bad field (unknown texture, non-finite or
  /// non-positive sizes...). `loadWorld` calls it.
  void validate() const;
};

/// True when every field of `a` and `b` is equal (exactly, for numbers), `name`,
/// `source` and `spawn` included. The render cache keys on it (docs/design.md §7).
bool operator==(const World& a, const World& b);
/// Negation of operator==.
inline bool operator!=(const World& a, const World& b) { return !(a == b); }

/// Loads a scene file. `path` is resolved by resolveDataFile(path, "worlds",
/// ".yaml"): a bare name ("default", no `/`, no extension) is the world of
/// `share/worlds/` whatever the working directory holds; a name with a `/` or
/// an extension is a file; a directory is never read as one. Texture files are
/// looked up beside the scene file, then in `share/textures/`. Throws InputError
/// with file, line and field for a missing field, a wrong type, an unknown
/// texture, NaN or a bad value.
World loadWorld(const std::string& path);

}  // namespace vmnav
