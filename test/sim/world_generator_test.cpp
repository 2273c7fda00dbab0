// The world generator (include/vmnav/sim/world_generator.h): every style and
// seeds 1-5 load and validate, are deterministic, and their paths meet what
// share/worlds/README.md ("Generated worlds") promises: >= 40 m, a closed
// chain, two lanes on the corridor, clearance from walls and boxes (checked
// here on the sampled curves, arcs included, with this file's own geometry),
// doorways crossed straight on their centre line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "vmnav/core/error.h"
#include "vmnav/sim/scene_writer.h"
#include "vmnav/sim/world_generator.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

const WorldStyle kStyles[] = {WorldStyle::kOffice, WorldStyle::kCorridor, WorldStyle::kLab, WorldStyle::kFlat};

GeneratedWorld gen(WorldStyle s, std::uint64_t seed) {
  WorldGeneratorOptions o;
  o.style = s;
  o.seed = seed;
  return generateWorld(o);
}

std::string writeDir(const GeneratedWorld& g, const std::string& name) {
  const fs::path dir = fs::path(VMNAV_TEST_BINARY_DIR) / "worldgen" / name;
  fs::create_directories(dir);
  std::ofstream(dir / "world.yaml", std::ios::binary) << g.world_yaml;
  std::ofstream(dir / "paths.yaml", std::ios::binary) << g.paths_yaml;
  return dir.string();
}

/// Distance from p to an oriented rectangle (centre, unit axis, half sizes).
double rectDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, const Eigen::Vector2d& u, double hu,
                    double hv) {
  const Eigen::Vector2d d = p - c, v(-u.y(), u.x());
  return std::hypot(std::max(0.0, std::abs(d.dot(u)) - hu), std::max(0.0, std::abs(d.dot(v)) - hv));
}

double obstacleDistance(const World& w, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& wall : w.walls) {
    const Eigen::Vector2d d = wall.b - wall.a;
    best = std::min(best, rectDistance(p, (wall.a + wall.b) / 2, d.normalized(), d.norm() / 2, wall.thickness / 2));
  }
  for (const Box& b : w.boxes)
    best = std::min(best, rectDistance(p, b.center, {std::cos(b.yaw), std::sin(b.yaw)}, b.size.x() / 2,
                                       b.size.y() / 2));
  return best;
}

}  // namespace

TEST(WorldGenerator, EveryStyleAndSeedLoadsValidatesAndKeepsItsPromises) {
  for (WorldStyle s : kStyles) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE(worldStyleName(s) + " seed " + std::to_string(seed));
      const GeneratedWorld g = gen(s, seed);
      const std::string dir = writeDir(g, worldStyleName(s) + "_" + std::to_string(seed));
      const World w = loadWorld(dir + "/world.yaml");
      EXPECT_NO_THROW(w.validate());
      // The written file loads back equal to the structure, its texture files
      // the data directory's (the file names them bare: none lies beside it).
      World back = w;
      back.source = g.world.source;
      EXPECT_TRUE(back.textures == g.world.textures);
      EXPECT_TRUE(back.walls == g.world.walls);
      EXPECT_TRUE(back.posters == g.world.posters);
      EXPECT_TRUE(back.boxes == g.world.boxes);
      EXPECT_TRUE(back.lights == g.world.lights);
      EXPECT_TRUE(back.floor == g.world.floor && back.ceiling == g.world.ceiling);
      EXPECT_TRUE(back == g.world);
      const std::vector<TaughtPath> paths = loadPaths(dir + "/paths.yaml");
      ASSERT_EQ(paths.size(), g.paths.size());
      ASSERT_GE(paths.size(), 4u);  // a route from P0 to P2 takes three paths
      double total = 0.0;
      for (std::size_t i = 0; i < paths.size(); ++i) {
        total += pathLength(paths[i]);
        // The chain closes: each path ends on the next one's start pose.
        const Pose2D e = pathEndPose(paths[i]), b = pathStartPose(paths[(i + 1) % paths.size()]);
        EXPECT_NEAR(e.x, b.x, 1e-9);
        EXPECT_NEAR(e.y, b.y, 1e-9);
        EXPECT_NEAR(std::remainder(e.yaw - b.yaw, 2 * M_PI), 0.0, 1e-9);
      }
      EXPECT_GE(total, 40.0);
      std::printf("%-8s seed %llu: %.1f m x %.1f m, %zu paths, %.1f m taught, %zu doorways, %d draw(s)\n",
                  worldStyleName(s).c_str(), static_cast<unsigned long long>(seed), g.size.x(), g.size.y(),
                  paths.size(), total, g.doorways.size(), g.attempts);
      // Clearance on the sampled curves (arcs included), and doorways straight on their centre line.
      int eastbound = 0, westbound = 0;
      for (const TaughtPath& p : paths) {
        for (const PathSample& q : samplePath(p, 0.01)) {
          const double d = obstacleDistance(w, q.p);
          const GeneratedDoorway* door = nullptr;
          for (const GeneratedDoorway& dw : g.doorways)
            if ((q.p - dw.center).norm() < g.doorway_zone) door = &dw;
          ASSERT_GE(d, (door ? g.doorway_clearance : g.clearance) - 1e-6)
              << p.name << " at s = " << q.s << " (" << q.p.transpose() << ")";
          if (door && std::abs((q.p - door->center).dot(door->normal)) <= door->half_depth) {
            const Eigen::Vector2d t(std::cos(q.heading), std::sin(q.heading));
            const Eigen::Vector2d along(-door->normal.y(), door->normal.x());
            EXPECT_LT(std::abs((q.p - door->center).dot(along)), 1e-3) << p.name << " off the doorway's centre";
            EXPECT_GT(std::abs(t.dot(door->normal)), std::cos(0.5 * M_PI / 180)) << p.name << " not square";
          }
          if (std::abs(q.curvature) < 1e-9 && std::abs(std::sin(q.heading)) < 1e-6)
            (std::cos(q.heading) > 0 ? eastbound : westbound)++;
        }
      }
      // The corridor is taught both ways (at least 3 m each way; 1 cm samples).
      EXPECT_GT(eastbound, 300);
      EXPECT_GT(westbound, 300);
      EXPECT_NEAR(w.spawn.x, pathStartPose(paths.front()).x, 1e-9);
    }
  }
}

TEST(WorldGenerator, SameSeedSameBytesOtherSeedOtherWorld) {
  for (WorldStyle s : kStyles) {
    SCOPED_TRACE(worldStyleName(s));
    const GeneratedWorld a = gen(s, 3), b = gen(s, 3), c = gen(s, 4);
    EXPECT_EQ(a.world_yaml, b.world_yaml);
    EXPECT_EQ(a.paths_yaml, b.paths_yaml);
    EXPECT_NE(a.world_yaml, c.world_yaml);
    EXPECT_NE(a.paths_yaml, c.paths_yaml);
  }
}

TEST(WorldGenerator, RealisticTextureStatistics) {
  for (WorldStyle s : kStyles) {
    SCOPED_TRACE(worldStyleName(s));
    const GeneratedWorld g = gen(s, 2);
    const TextureSpec* paint = g.world.findTexture("paint");
    ASSERT_NE(paint, nullptr);
    // Plain paint: at most 6 grey levels between the two colours.
    EXPECT_LE(std::abs(paint->color_a[0] - paint->color_b[0]), 6.0);
    const TextureSpec* floor = g.world.findTexture(g.world.floor.material.texture);
    ASSERT_NE(floor, nullptr);
    EXPECT_LE(std::abs(floor->color_a[1] - floor->color_b[1]), 12.0);  // low-contrast floor
    // Few pictures, one of them hung twice.
    std::map<std::string, int> hung;
    int pictures = 0;
    for (const Poster& p : g.world.posters) {
      const TextureSpec* t = g.world.findTexture(p.material.texture);
      if (t && (t->generator == "shapes" || !t->file.empty())) {
        ++pictures;
        ++hung[p.material.texture];
      }
    }
    EXPECT_GE(pictures, 2);
    EXPECT_LE(pictures, 6);
    int repeated = 0;
    for (const auto& kv : hung) repeated += kv.second >= 2 ? 1 : 0;
    EXPECT_GE(repeated, 1);  // identical pictures in several places
  }
}

TEST(WorldGenerator, BadOptionsAreRejectedWithTheirNames) {
  WorldGeneratorOptions o;
  o.min_total_length = -1;
  o.max_attempts = 0;
  try {
    o.validate();
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min_total_length = -1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_attempts = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseWorldStyle("castle", "--style"), InputError);
  try {
    parseWorldStyle("castle", "--style");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("castle"), std::string::npos);
  }
  EXPECT_EQ(parseWorldStyle("lab"), WorldStyle::kLab);
  EXPECT_EQ(formatYamlNumber(2.0), "2");
  EXPECT_EQ(formatYamlNumber(-0.125), "-0.125");
  EXPECT_EQ(formatYamlNumber(-0.00001), "0");
}
