// World changes (share/worlds/README.md, "World changes"): a change file read
// against its world and applied. Each kind of change does what it says and
// nothing else; the shipped change of the default world loads and applies;
// every bad file is refused with the file, the field and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim_test_util.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/world.h"
#include "vmnav/sim/world_change.h"

namespace vmnav {
namespace {

std::string changeError(const std::string& name, const std::string& text, const World& w) {
  try {
    loadWorldChange(test::writeFile(name, text), w);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldChange, EachChangeDoesWhatItSaysAndNothingElse) {
  const World w = loadWorld("default");
  ASSERT_GE(w.posters.size(), 4u);
  ASSERT_GE(w.boxes.size(), 2u);
  ASSERT_GE(w.lights.size(), 2u);
  const std::string path = test::writeFile("change.yaml",
                                           "posters:\n"
                                           "  remove: [1]\n"
                                           "  swap: [[0, 2]]\n"
                                           "  add: [{center: [1, 1, 1], facing_deg: 90, size: [0.5, 0.4], texture: klimt}]\n"
                                           "boxes:\n"
                                           "  remove: [1]\n"
                                           "  move: [{index: 0, by: [0.3, -0.2], turn_deg: 30}]\n"
                                           "  add: [{center: [2, 3], size: [0.4, 0.4, 0.9], texture: crate}]\n"
                                           "lights:\n"
                                           "  off: [1]\n"
                                           "  dim: [{index: 0, factor: 0.5}]\n"
                                           "  add: [{position: [3, 3, 2.4], intensity: 0.4}]\n"
                                           "ambient: 0.2\n"
                                           "walls:\n"
                                           "  remove: [0]\n"
                                           "  add: [{from: [0, 0], to: [0.5, 0], texture: "
                                           + w.walls[0].material.texture + "}]\n");
  const WorldChange c = loadWorldChange(path, w);
  EXPECT_FALSE(c.empty());
  const World v = applyWorldChange(w, c);
  // Posters: one removed, one added, 0 and 2 exchanged their pictures.
  ASSERT_EQ(v.posters.size(), w.posters.size());
  EXPECT_EQ(v.posters[0].center, w.posters[0].center);
  EXPECT_EQ(v.posters[0].material, w.posters[2].material);
  EXPECT_EQ(v.posters[1].material, w.posters[0].material);  // old index 2, shifted by the removal
  EXPECT_EQ(v.posters[1].center, w.posters[2].center);
  EXPECT_EQ(v.posters.back().material.texture, "klimt");
  EXPECT_NEAR(v.posters.back().facing, M_PI / 2, 1e-12);
  // Boxes: box 0 moved and turned, box 1 gone, one added.
  ASSERT_EQ(v.boxes.size(), w.boxes.size());
  EXPECT_NEAR((v.boxes[0].center - w.boxes[0].center - Eigen::Vector2d(0.3, -0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(v.boxes[0].yaw - w.boxes[0].yaw - M_PI / 6, 2 * M_PI), 0.0, 1e-12);
  EXPECT_EQ(v.boxes[0].size, w.boxes[0].size);
  EXPECT_EQ(v.boxes[1].center, w.boxes[2].center);
  EXPECT_EQ(v.boxes.back().center, Eigen::Vector2d(2, 3));
  // Lights: 1 off, 0 at half, one added; the others as they were.
  ASSERT_EQ(v.lights.size(), w.lights.size() + 1);
  EXPECT_EQ(v.lights[1].intensity, 0.0);
  EXPECT_DOUBLE_EQ(v.lights[0].intensity, 0.5 * w.lights[0].intensity);
  for (std::size_t i = 2; i < w.lights.size(); ++i) EXPECT_EQ(v.lights[i], w.lights[i]);
  EXPECT_EQ(v.ambient, 0.2);
  // Walls: wall 0 replaced by a shorter one at the end of the list.
  ASSERT_EQ(v.walls.size(), w.walls.size());
  EXPECT_EQ(v.walls[0], w.walls[1]);
  EXPECT_EQ(v.walls.back().b, Eigen::Vector2d(0.5, 0));
  EXPECT_EQ(v.textures, w.textures);
  EXPECT_EQ(v.floor, w.floor);
  EXPECT_NO_THROW(v.validate());
  // An empty change is the world itself (its name aside).
  const WorldChange none = loadWorldChange(test::writeFile("none.yaml", "{}\n"), w);
  EXPECT_TRUE(none.empty());
  World same = applyWorldChange(w, none);
  same.name = w.name;
  EXPECT_EQ(same, w);
}

TEST(WorldChange, TheShippedChangeOfTheDefaultWorldApplies) {
  const World w = loadWorld("default");
  const std::string file = std::string(VMNAV_SOURCE_SHARE_DIR) + "/worlds/changes/default_moderate.yaml";
  const World v = applyWorldChange(w, loadWorldChange(file, w));
  EXPECT_EQ(v.posters.size(), w.posters.size() - 8);
  EXPECT_EQ(v.boxes.size(), w.boxes.size() + 1);
  EXPECT_EQ(v.ambient, 0.3);
  EXPECT_NE(v, w);
}

TEST(WorldChange, BadFilesNameTheFileTheFieldAndTheLine) {
  const World w = loadWorld("default");
  const std::size_t n = w.posters.size();
  struct Case {
    const char* text;
    std::string field, what;
  };
  const Case cases[] = {
      {"posters:\n  remove: [99]\n", "posters.remove[0]", "not in the world's posters"},
      {"posters:\n  remove: [2, 2]\n", "posters.remove[1]", "given twice"},
      {"posters:\n  remove: [2]\n  swap: [[2, 3]]\n", "posters.swap[0]", "also removed"},
      {"posters:\n  swap: [[1]]\n", "posters.swap[0]", "two poster indices"},
      {"posters:\n  hide: [1]\n", "posters", "unknown field 'hide'"},
      {"boxes:\n  move: [{index: 0, by: [.nan, 0]}]\n", "boxes.move[0].by", "finite"},
      {"boxes:\n  add: [{center: [1, 1], size: [0.4, 0.4, 0.4], texture: marble}]\n", "boxes.add[0].texture",
       "unknown texture 'marble'"},
      {"lights:\n  dim: [{index: 0, factor: 1.5}]\n", "lights.dim[0].factor", "[0, 1]"},
      {"lights:\n  off: [-1]\n", "lights.off[0]", "not in the world's lights"},
      {"ambient: -0.1\n", "ambient", ">= 0"},
      {"ambient: dark\n", "ambient", "dark"},
      {"people: 3\n", "", "unknown field 'people'"},
      {"walls:\n  remove: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n", "walls.remove", "every wall"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string msg = changeError("bad_change.yaml", c.text, w);
    EXPECT_NE(msg.find("bad_change.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    EXPECT_NE(msg.find("line"), std::string::npos) << msg;
  }
  EXPECT_THROW(loadWorldChange("/nonexistent/change.yaml", w), InputError);
  // A change made for another world: applied with indices out of its range.
  WorldChange c;
  c.source = "other.yaml";
  c.remove_posters = {static_cast<int>(n) + 3};
  EXPECT_THROW(applyWorldChange(w, c), InputError);
}

}  // namespace
}  // namespace vmnav
