// Scene files: the default world loads and matches its description; bad files
// give InputError naming the file, the line and the field.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "sim_test_util.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/texture.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace {

TEST(World, DefaultWorldIsTwoRoomsAndACorridor) {
  const World w = loadWorld("default");
  EXPECT_EQ(w.walls.size(), 12u);
  EXPECT_GE(w.posters.size(), 12u);
  EXPECT_GE(w.lights.size(), 4u);
  EXPECT_TRUE(w.has_ceiling);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& wall : w.walls) {
    lo = lo.cwiseMin(wall.a).cwiseMin(wall.b);
    hi = hi.cwiseMax(wall.a).cwiseMax(wall.b);
    EXPECT_NE(w.findTexture(wall.material.texture), nullptr);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 12.0, 0.2);
  EXPECT_NEAR(hi.y() - lo.y(), 8.0, 0.2);
  // Photographs are used and resolved to files in share/textures.
  ASSERT_NE(w.findTexture("klimt"), nullptr);
  EXPECT_NE(w.findTexture("klimt")->file.find("klimt.png"), std::string::npos);
  ASSERT_NE(w.findTexture("solvay"), nullptr);
}

/// A world with one of each element, every field away from its default.
World everyElement() {
  World w = test::plainRoom();
  w.source = "room.yaml";
  w.textures[0].file = "wall.png";
  Poster p;
  p.material.texture = "wall";
  w.posters.push_back(p);
  Box b;
  b.material.texture = "floor";
  w.boxes.push_back(b);
  w.lights.push_back(Light{});
  return w;
}

/// Changes of the world's own fields and of its first texture's, one field each.
std::vector<std::function<void(World&)>> worldAndTextureChanges() {
  return {
      [](World& w) { w.name += "x"; },
      [](World& w) { w.source += "x"; },
      [](World& w) { w.textures.push_back(w.textures[0]); },
      [](World& w) { w.textures[0].name += "x"; },
      [](World& w) { w.textures[0].file += "x"; },
      [](World& w) { w.textures[0].generator = "noise"; },
      [](World& w) { w.textures[0].width += 1; },
      [](World& w) { w.textures[0].height += 1; },
      [](World& w) { w.textures[0].seed += 1; },
      [](World& w) { w.textures[0].color_a[0] += 1; },
      [](World& w) { w.textures[0].color_a[1] += 1; },
      [](World& w) { w.textures[0].color_a[2] += 1; },
      [](World& w) { w.textures[0].color_b[0] += 1; },
      [](World& w) { w.textures[0].color_b[1] += 1; },
      [](World& w) { w.textures[0].color_b[2] += 1; },
      [](World& w) { w.textures[0].feature_scale *= 2; },
      [](World& w) { w.textures[0].cells += 1; },
  };
}

TEST(World, EqualityCoversEveryField) {
  const World base = everyElement();
  EXPECT_TRUE(base == everyElement());
  EXPECT_FALSE(base != everyElement());
  using Change = std::function<void(World&)>;
  const auto material = [](std::function<Material&(World&)> of) {
    return std::vector<Change>{[of](World& w) { of(w).texture += "x"; },
                               [of](World& w) { of(w).tile_width += 0.5; },
                               [of](World& w) { of(w).tile_height += 0.5; },
                               [of](World& w) { of(w).brightness *= 0.9; }};
  };
  std::vector<Change> changes = worldAndTextureChanges();
  const std::vector<Change> more = {
      [](World& w) { w.walls.pop_back(); },
      [](World& w) { w.walls[0].a.x() += 0.1; },
      [](World& w) { w.walls[0].a.y() += 0.1; },
      [](World& w) { w.walls[0].b.x() += 0.1; },
      [](World& w) { w.walls[0].b.y() += 0.1; },
      [](World& w) { w.walls[0].height += 0.1; },
      [](World& w) { w.walls[0].thickness += 0.1; },
      [](World& w) { w.floor.min.x() -= 0.1; },
      [](World& w) { w.floor.min.y() -= 0.1; },
      [](World& w) { w.floor.max.x() += 0.1; },
      [](World& w) { w.floor.max.y() += 0.1; },
      [](World& w) { w.floor.z += 0.1; },
      [](World& w) { w.has_ceiling = false; },
      [](World& w) { w.ceiling.z += 0.1; },
      [](World& w) { w.posters.clear(); },
      [](World& w) { w.posters[0].center.x() += 0.1; },
      [](World& w) { w.posters[0].center.y() += 0.1; },
      [](World& w) { w.posters[0].center.z() += 0.1; },
      [](World& w) { w.posters[0].facing += 0.1; },
      [](World& w) { w.posters[0].width += 0.1; },
      [](World& w) { w.posters[0].height += 0.1; },
      [](World& w) { w.boxes.clear(); },
      [](World& w) { w.boxes[0].center.x() += 0.1; },
      [](World& w) { w.boxes[0].center.y() += 0.1; },
      [](World& w) { w.boxes[0].size.x() += 0.1; },
      [](World& w) { w.boxes[0].size.y() += 0.1; },
      [](World& w) { w.boxes[0].size.z() += 0.1; },
      [](World& w) { w.boxes[0].yaw += 0.1; },
      [](World& w) { w.lights.clear(); },
      [](World& w) { w.lights[0].position.x() += 0.1; },
      [](World& w) { w.lights[0].position.y() += 0.1; },
      [](World& w) { w.lights[0].position.z() += 0.1; },
      [](World& w) { w.lights[0].intensity += 0.1; },
      [](World& w) { w.lights[0].range += 0.1; },
      [](World& w) { w.ambient += 0.1; },
      [](World& w) { w.spawn.x += 0.1; },
      [](World& w) { w.spawn.y += 0.1; },
      [](World& w) { w.spawn.yaw += 0.1; },
  };
  changes.insert(changes.end(), more.begin(), more.end());
  for (auto of : std::vector<std::function<Material&(World&)>>{
           [](World& w) -> Material& { return w.walls[0].material; },
           [](World& w) -> Material& { return w.floor.material; },
           [](World& w) -> Material& { return w.ceiling.material; },
           [](World& w) -> Material& { return w.posters[0].material; },
           [](World& w) -> Material& { return w.boxes[0].material; }})
    for (const Change& c : material(of)) changes.push_back(c);
  for (std::size_t i = 0; i < changes.size(); ++i) {
    World w = base;
    changes[i](w);
    EXPECT_FALSE(w == base) << "change " << i;
    EXPECT_TRUE(w != base) << "change " << i;
  }
}

TEST(World, ProceduralTexturesAreDeterministicAndSeeded) {
  TextureSpec t;
  t.name = "t";
  for (const auto& g : textureGenerators()) {
    t.generator = g;
    t.width = 128;
    t.height = 96;
    t.seed = 5;
    const cv::Mat a = textureImage(t);
    ASSERT_EQ(a.type(), CV_8UC3) << g;
    ASSERT_EQ(a.cols, 128);
    ASSERT_EQ(a.rows, 96);
    TextureSpec u = t;
    u.seed = 6;  // a different seed (cache key) gives a different pattern
    const cv::Mat b = textureImage(u);
    if (g != "solid" && g != "checker") {
      EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0) << g;
    }
  }
  // Same spec generated twice without the cache: same pixels.
  t.generator = "shapes";
  t.seed = 77;
  const cv::Mat first = textureImage(t).clone();
  t.width = 129;  // other cache entry...
  (void)textureImage(t);
  t.width = 128;
  EXPECT_EQ(cv::norm(first, textureImage(t), cv::NORM_INF), 0.0);
}

/// Loads `yaml` as a world file and returns the error message (fails if none).
std::string loadError(const std::string& name, const std::string& yaml) {
  const std::string path = test::writeFile(name, yaml);
  try {
    loadWorld(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << name;
  return "";
}

const char* kHeader = R"(name: t
spawn: {x: 1, y: 1, yaw_deg: 0}
textures:
  w: {generator: solid, size: [8, 8]}
floor: {texture: w}
ceiling: none
)";

TEST(World, MinimalFileLoads) {
  const std::string path = test::writeFile("ok.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], to: [1, 0], texture: w}\n");
  const World w = loadWorld(path);
  EXPECT_EQ(w.walls.size(), 1u);
  EXPECT_FALSE(w.has_ceiling);
  EXPECT_DOUBLE_EQ(w.walls[0].height, 2.5);
}

TEST(World, MissingFieldNamesFileLineAndField) {
  const std::string msg = loadError("missing.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], texture: w}\n");
  EXPECT_NE(msg.find("missing.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("walls[0].to"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(World, WrongTypeNamesFileLineAndField) {
  const std::string msg =
      loadError("type.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], to: [1, 0], height: tall, texture: w}\n");
  EXPECT_NE(msg.find("walls[0].height"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tall"), std::string::npos) << msg;
  const std::string msg2 = loadError("type2.yaml", std::string(kHeader) + "walls:\n  - {from: 3, to: [1, 0], texture: w}\n");
  EXPECT_NE(msg2.find("walls[0].from"), std::string::npos) << msg2;
}

TEST(World, UnknownTextureNamesFileLineAndField) {
  const std::string msg =
      loadError("tex.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], to: [1, 0],\n     texture: marble}\n");
  EXPECT_NE(msg.find("walls[0].texture"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("marble"), std::string::npos) << msg;
  const std::string msg2 = loadError("texfile.yaml", "textures:\n  p: {file: no_such_picture.png}\n");
  EXPECT_NE(msg2.find("no_such_picture.png"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("line 2"), std::string::npos) << msg2;
  const std::string msg3 = loadError("texgen.yaml", "textures:\n  p: {generator: plasma}\n");
  EXPECT_NE(msg3.find("plasma"), std::string::npos) << msg3;
}

TEST(World, NanAndBadValuesAreRejected) {
  const std::string msg =
      loadError("nan.yaml", std::string(kHeader) + "walls:\n  - {from: [0, .nan], to: [1, 0], texture: w}\n");
  EXPECT_NE(msg.find("walls[0].from[1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nan"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 8"), std::string::npos) << msg;
  const std::string msg2 =
      loadError("neg.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], to: [1, 0], height: -2, texture: w}\n");
  EXPECT_NE(msg2.find("walls[0].height"), std::string::npos) << msg2;
  const std::string msg3 =
      loadError("typo.yaml", std::string(kHeader) + "walls:\n  - {from: [0, 0], to: [1, 0], hieght: 2, texture: w}\n");
  EXPECT_NE(msg3.find("hieght"), std::string::npos) << msg3;
  const std::string msg4 = loadError("syntax.yaml", "textures: {a: [1, 2\n");
  EXPECT_NE(msg4.find("syntax"), std::string::npos) << msg4;
}

TEST(World, MissingFileIsAnInputError) {
  EXPECT_THROW(loadWorld("/nonexistent/world.yaml"), InputError);
  EXPECT_THROW(loadWorld("no_such_world_name"), InputError);
}

TEST(World, ValidateCatchesProgrammaticMistakes) {
  World w = test::plainRoom();
  EXPECT_NO_THROW(w.validate());
  w.walls[0].material.texture = "nope";
  EXPECT_THROW(w.validate(), InputError);
  w = test::plainRoom();
  w.lights.push_back(Light{});
  w.lights[0].range = std::nan("");
  EXPECT_THROW(w.validate(), InputError);
}

}  // namespace
}  // namespace vmnav
