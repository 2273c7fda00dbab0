// Path files and the default taught paths: smooth references, a strongly
// connected set of paths, clearance from the walls; errors with file and line.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/world.h"

namespace vmnav {
namespace {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

TEST(Paths, ReferenceIsSmoothAndStartsAndEndsOnTheWaypoints) {
  TaughtPath p;
  p.name = "L";
  p.turn_radius = 0.5;
  p.waypoints = {{0, 0}, {2, 0}, {2, 2}};
  const auto ref = samplePath(p, 0.01);
  ASSERT_GT(ref.size(), 100u);
  EXPECT_LT((ref.front().p - p.waypoints.front()).norm(), 1e-12);
  EXPECT_LT((ref.back().p - p.waypoints.back()).norm(), 1e-9);
  EXPECT_NEAR(ref.back().s, 4.0 - 2 * 0.5 + M_PI / 2 * 0.5, 1e-6);
  for (std::size_t i = 1; i < ref.size(); ++i) {
    const double ds = ref[i].s - ref[i - 1].s;
    EXPECT_GT(ds, 0.0);
    EXPECT_NEAR((ref[i].p - ref[i - 1].p).norm(), ds, 1e-4);  // arc length consistent
    EXPECT_LT(std::abs(std::remainder(ref[i].heading - ref[i - 1].heading, 2 * M_PI)), ds / 0.5 + 1e-9);
    EXPECT_LE(std::abs(ref[i].curvature), 1 / 0.5 + 1e-12);
  }
  const Pose2D start = pathStartPose(p), end = pathEndPose(p);
  EXPECT_DOUBLE_EQ(start.yaw, 0.0);
  EXPECT_NEAR(end.yaw, M_PI / 2, 1e-12);
}

TEST(Paths, DefaultPathsFormAStronglyConnectedDriveableSet) {
  const auto paths = loadPaths("default");
  ASSERT_GE(paths.size(), 3u);
  const World world = loadWorld("default");
  // P0 is the long route through both rooms and the corridor.
  EXPECT_EQ(paths[0].name, "P0");
  EXPECT_GE(pathLength(paths[0]), 10.0);
  for (const auto& p : paths) {
    EXPECT_GE(p.turn_radius, 0.6) << p.name;
    // Clearance from every wall face and box.
    double clearance = 1e9;
    for (const auto& s : samplePath(p, 0.02)) {
      for (const auto& w : world.walls)
        clearance = std::min(clearance, distanceToSegment(s.p, w.a, w.b) - w.thickness / 2);
      for (const auto& b : world.boxes)
        clearance = std::min(clearance, (s.p - b.center).norm() - 0.5 * b.size.head<2>().norm());
    }
    EXPECT_GE(clearance, 0.69) << p.name;
    // The end of each path is the start (or a middle point) of another one, with
    // the same heading, so a forward-only robot can go on.
    const Pose2D end = pathEndPose(p);
    bool joined = false;
    for (const auto& q : paths) {
      if (&q == &p) continue;
      for (const auto& s : samplePath(q, 0.05)) {
        if (s.s > pathLength(q) - 1.0) break;  // not the other path's end
        if (std::hypot(s.p.x() - end.x, s.p.y() - end.y) <= 0.3 &&
            std::abs(std::remainder(s.heading - end.yaw, 2 * M_PI)) <= 15 * M_PI / 180)
          joined = true;
      }
    }
    EXPECT_TRUE(joined) << p.name << " ends nowhere another path starts";
  }
  // The ring P0 -> P1 -> P2 -> P0 visits both rooms: strongly connected.
  EXPECT_NEAR(pathEndPose(paths[2]).x, pathStartPose(paths[0]).x, 1e-9);
  EXPECT_NEAR(pathEndPose(paths[2]).y, pathStartPose(paths[0]).y, 1e-9);
  // The default world's spawn pose is P0's start.
  EXPECT_NEAR(world.spawn.x, pathStartPose(paths[0]).x, 1e-9);
  EXPECT_NEAR(world.spawn.y, pathStartPose(paths[0]).y, 1e-9);
}

std::string loadError(const std::string& name, const std::string& yaml) {
  const std::string path = test::writeFile(name, yaml);
  try {
    loadPaths(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << name;
  return "";
}

TEST(Paths, BadFilesNameFileLineAndField) {
  std::string m = loadError("p_missing.yaml", "paths:\n  - name: A\n    speed: 0.2\n");
  EXPECT_NE(m.find("paths[0].waypoints"), std::string::npos) << m;
  EXPECT_NE(m.find("line 2"), std::string::npos) << m;
  m = loadError("p_type.yaml", "paths:\n  - name: A\n    speed: fast\n    waypoints: [[0, 0], [1, 0]]\n");
  EXPECT_NE(m.find("paths[0].speed"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  m = loadError("p_nan.yaml", "paths:\n  - name: A\n    waypoints: [[0, 0], [.nan, 0]]\n");
  EXPECT_NE(m.find("paths[0].waypoints[1][0]"), std::string::npos) << m;
  EXPECT_NE(m.find("nan"), std::string::npos) << m;
  m = loadError("p_tight.yaml", "paths:\n  - name: A\n    turn_radius: 2.0\n    waypoints: [[0, 0], [1, 0], [1, 1]]\n");
  EXPECT_NE(m.find("arcs"), std::string::npos) << m;
  EXPECT_NE(m.find("line 4"), std::string::npos) << m;
  m = loadError("p_back.yaml", "paths:\n  - name: A\n    waypoints: [[0, 0], [3, 0], [0, 0.01]]\n");
  EXPECT_NE(m.find("turns back"), std::string::npos) << m;
  m = loadError("p_dup.yaml", "paths:\n  - {name: A, waypoints: [[0, 0], [1, 0]]}\n  - {name: A, waypoints: [[0, 0], [1, 0]]}\n");
  EXPECT_NE(m.find("duplicate"), std::string::npos) << m;
  EXPECT_THROW(loadPaths("/no/such/paths.yaml"), InputError);
}

}  // namespace
}  // namespace vmnav
