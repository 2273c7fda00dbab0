#pragma once
// Helpers shared by the simulator tests.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace test {

/// Writes `text` to a fresh file under the test binary directory; returns its path.
inline std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(VMNAV_TEST_BINARY_DIR) / "sim_test_files";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

/// A tiny solid texture (cheap to build a renderer with).
inline TextureSpec solidTexture(const std::string& name, double gray = 128) {
  TextureSpec t;
  t.name = name;
  t.generator = "solid";
  t.width = t.height = 8;
  t.color_a = {{gray, gray, gray}};
  return t;
}

/// The same geometry as `w` with every texture replaced by a tiny solid one:
/// physics and driver tests do not pay for texture generation.
inline World withPlainTextures(World w) {
  for (auto& t : w.textures) {
    const std::string name = t.name;
    t = solidTexture(name);
  }
  return w;
}

/// A 10 m x 6 m room (x in [0, 10], y in [0, 6]) with plain walls, a floor and a
/// ceiling; robot spawned at (1, 3) heading +x.
inline World plainRoom() {
  World w;
  w.name = "plain room";
  w.textures = {solidTexture("wall", 150), solidTexture("floor", 90), solidTexture("ceiling", 200)};
  auto wall = [&](double ax, double ay, double bx, double by) {
    Wall x;
    x.a = {ax, ay};
    x.b = {bx, by};
    x.material.texture = "wall";
    w.walls.push_back(x);
  };
  wall(0, 0, 10, 0);
  wall(10, 0, 10, 6);
  wall(10, 6, 0, 6);
  wall(0, 6, 0, 0);
  w.floor.min = {-0.5, -0.5};
  w.floor.max = {10.5, 6.5};
  w.floor.material.texture = "floor";
  w.ceiling = w.floor;
  w.ceiling.z = 2.5;
  w.ceiling.material.texture = "ceiling";
  w.spawn = {1.0, 3.0, 0.0};
  return w;
}

}  // namespace test
}  // namespace vmnav
