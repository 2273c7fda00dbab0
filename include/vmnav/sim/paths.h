#pragma once
/// @file
/// Taught paths: the routes a human drives during teaching (YAML path files,
/// several paths per file, documented in `share/paths/README.md`).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vmnav/sim/pose2d.h"

namespace vmnav {

/// A path to teach: a polyline of waypoints whose corners are rounded by circular
/// arcs of `turn_radius`, driven forward from the first waypoint to the last.
struct TaughtPath {
  std::string name;                        ///< e.g. "P0"
  std::vector<Eigen::Vector2d> waypoints;  ///< world frame (m), at least 2
  double speed = 0.0;        ///< driving speed (m/s); 0: the driver's default
  double turn_radius = 0.8;  ///< radius of the arcs rounding the corners (m)
};

/// One sample of a path's smooth reference curve.
struct PathSample {
  double s = 0.0;          ///< arc length from the start (m)
  Eigen::Vector2d p{0, 0}; ///< position (m)
  double heading = 0.0;    ///< tangent direction (rad)
  double curvature = 0.0;  ///< signed, positive to the left (1/m)
};

/// The smooth reference curve of a path (lines and arcs), sampled every
/// `spacing` metres (plus the exact end). Throws InputError when the corners'
/// arcs do not fit between the waypoints.
std::vector<PathSample> samplePath(const TaughtPath& path, double spacing = 0.01);
/// Length of the reference curve (m).
double pathLength(const TaughtPath& path);
/// Start pose: the first waypoint, heading to the second.
Pose2D pathStartPose(const TaughtPath& path);
/// End pose: the last waypoint, heading from the one before.
Pose2D pathEndPose(const TaughtPath& path);

/// Loads the paths of a YAML path file. `file` is resolved by
/// resolveDataFile(file, "paths", ".yaml"): a bare name ("default") is the file
/// of `share/paths/`, a name with a `/` or an extension a file path. Throws
/// InputError with file, line and field for missing fields, wrong types, NaN,
/// fewer than 2 waypoints, corners too tight for the turn radius.
std::vector<TaughtPath> loadPaths(const std::string& file);

/// Checks one path (names `source` in messages): finite waypoints, positive
/// speed and radius, arcs that fit. Throws InputError.
void validatePath(const TaughtPath& path, const std::string& source = "");

}  // namespace vmnav
