#include "vmnav/sim/paths.h"

#include <cmath>
#include <set>

#include "core/yaml_reader_internal.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

using Vec2 = Eigen::Vector2d;

Vec2 leftNormal(const Vec2& d) { return {-d.y(), d.x()}; }

/// Signed turn from direction a to b (rad, positive to the left).
double turn(const Vec2& a, const Vec2& b) { return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)); }

/// Tangent lengths of the corner arcs; empty string when they fit, else a message.
std::string cornerProblem(const TaughtPath& p, std::vector<double>* tangents) {
  const auto& w = p.waypoints;
  const std::size_t n = w.size();
  std::vector<double> T(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if ((w[i + 1] - w[i]).norm() < 1e-6)
      return "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide";
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 din = (w[i] - w[i - 1]).normalized(), dout = (w[i + 1] - w[i]).normalized();
    const double a = std::abs(turn(din, dout));
    if (a > M_PI * 0.95)
      return "waypoint " + std::to_string(i) + " turns back (" + formatValue(a * 180 / M_PI) + " deg): a forward-only path cannot";
    T[i] = p.turn_radius * std::tan(a / 2);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = (w[i + 1] - w[i]).norm();
    if (T[i] + T[i + 1] > len + 1e-9)
      return "the arcs of radius " + formatValue(p.turn_radius) + " m at waypoints " + std::to_string(i) + " and " +
             std::to_string(i + 1) + " need " + formatValue(T[i] + T[i + 1]) + " m but the segment is " +
             formatValue(len) + " m long";
  }
  if (tangents) *tangents = T;
  return "";
}

}  // namespace

void validatePath(const TaughtPath& path, const std::string& source) {
  const std::string field = "paths." + (path.name.empty() ? std::string("?") : path.name);
  if (path.waypoints.size() < 2) throw InputError(source, field + ".waypoints", "needs at least 2 waypoints");
  for (std::size_t i = 0; i < path.waypoints.size(); ++i)
    if (!path.waypoints[i].allFinite())
      throw InputError(source, field + ".waypoints[" + std::to_string(i) + "]", "non-finite waypoint");
  if (!(path.speed >= 0 && path.speed <= 2.0))
    throw InputError(source, field + ".speed", "must be in [0, 2] m/s, got " + formatValue(path.speed));
  if (!(path.turn_radius > 0.05 && std::isfinite(path.turn_radius)))
    throw InputError(source, field + ".turn_radius", "must be > 0.05 m, got " + formatValue(path.turn_radius));
  const std::string problem = cornerProblem(path, nullptr);
  if (!problem.empty()) throw InputError(source, field + ".waypoints", problem);
}

std::vector<PathSample> samplePath(const TaughtPath& path, double spacing) {
  validatePath(path);
  if (!(spacing > 0)) throw InputError("", "spacing", "must be > 0, got " + formatValue(spacing));
  std::vector<double> T;
  cornerProblem(path, &T);
  const auto& w = path.waypoints;
  std::vector<PathSample> out;
  double s0 = 0.0;  // arc length at the start of the current piece
  auto line = [&](const Vec2& a, const Vec2& b) {
    const double len = (b - a).norm();
    if (len < 1e-12) return;
    const Vec2 d = (b - a) / len;
    const double h = std::atan2(d.y(), d.x());
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = (out.empty() ? 0 : 1); k <= n; ++k) {
      const double u = len * k / n;
      out.push_back({s0 + u, a + d * u, h, 0.0});
    }
    s0 += len;
  };
  auto arc = [&](const Vec2& a, const Vec2& din, double delta) {
    const double R = path.turn_radius;
    const double sign = delta > 0 ? 1.0 : -1.0;
    const Vec2 c = a + leftNormal(din) * (R * sign);
    const double h0 = std::atan2(din.y(), din.x());
    const double len = R * std::abs(delta);
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = (out.empty() ? 0 : 1); k <= n; ++k) {
      const double phi = delta * k / n;  // heading change so far
      const double h = h0 + phi;
      // Point on the circle: centre minus the left normal of the current heading (times sign).
      const Vec2 dir(std::cos(h), std::sin(h));
      const Vec2 p = c - leftNormal(dir) * (R * sign);
      out.push_back({s0 + len * k / n, p, std::atan2(std::sin(h), std::cos(h)), sign / R});
    }
    s0 += len;
  };
  Vec2 cur = w[0];
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Vec2 din = (w[i] - w[i - 1]).normalized(), dout = (w[i + 1] - w[i]).normalized();
    const double delta = turn(din, dout);
    if (T[i] < 1e-9) continue;
    const Vec2 A = w[i] - din * T[i];
    line(cur, A);
    arc(A, din, delta);
    cur = w[i] + dout * T[i];
  }
  line(cur, w.back());
  return out;
}

double pathLength(const TaughtPath& path) {
  const auto s = samplePath(path, 0.05);
  return s.empty() ? 0.0 : s.back().s;
}

Pose2D pathStartPose(const TaughtPath& path) {
  validatePath(path);
  const Vec2 d = path.waypoints[1] - path.waypoints[0];
  return {path.waypoints[0].x(), path.waypoints[0].y(), std::atan2(d.y(), d.x())};
}

Pose2D pathEndPose(const TaughtPath& path) {
  validatePath(path);
  const auto& w = path.waypoints;
  const Vec2 d = w.back() - w[w.size() - 2];
  return {w.back().x(), w.back().y(), std::atan2(d.y(), d.x())};
}

std::vector<TaughtPath> loadPaths(const std::string& file) {
  using yamlio::YamlFile;
  const std::string path = resolveDataFile(file, "paths", ".yaml");
  const YamlFile f(path);
  f.checkKeys(f.topLevelMap(), {"paths", "description"}, "");
  const YAML::Node list = f.require(f.root(), "paths", "");
  f.expectSequence(list, "paths");
  if (list.size() == 0) f.fail(list, "paths", "at least one path is required");
  std::vector<TaughtPath> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string field = "paths[" + std::to_string(i) + "]";
    f.checkKeys(n, {"name", "speed", "turn_radius", "waypoints"}, field);
    TaughtPath p;
    const YAML::Node name = f.require(n, "name", field);
    p.name = f.string(name, field + ".name");
    if (p.name.empty()) f.fail(name, field + ".name", "empty name");
    if (!names.insert(p.name).second) f.fail(name, field + ".name", "duplicate path name '" + p.name + "'");
    if (const YAML::Node s = n["speed"]) {
      p.speed = f.positive(s, field + ".speed");
      if (p.speed > 2.0) f.fail(s, field + ".speed", "must be <= 2 m/s, got " + formatValue(p.speed));
    }
    if (const YAML::Node r = n["turn_radius"]) {
      p.turn_radius = f.positive(r, field + ".turn_radius");
      if (p.turn_radius <= 0.05) f.fail(r, field + ".turn_radius", "must be > 0.05 m");
    }
    const YAML::Node wps = f.require(n, "waypoints", field);
    f.expectSequence(wps, field + ".waypoints");
    if (wps.size() < 2) f.fail(wps, field + ".waypoints", "needs at least 2 waypoints");
    for (std::size_t k = 0; k < wps.size(); ++k)
      p.waypoints.push_back(f.vec2(wps[k], field + ".waypoints[" + std::to_string(k) + "]"));
    const std::string problem = cornerProblem(p, nullptr);
    if (!problem.empty()) f.fail(wps, field + ".waypoints", problem);
    out.push_back(p);
  }
  return out;
}

}  // namespace vmnav
