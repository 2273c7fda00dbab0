#pragma once
/// @file
/// Plots drawn with gnuplot. Each plot keeps its `.gp` script and data files
/// beside the PNG so users can restyle it (`gnuplot errors.gp`).

#include <string>
#include <vector>

#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/world.h"

namespace vmnav {

/// Runs `gnuplot script` in the script's directory. Returns false (with the
/// reason in `error`) when gnuplot is missing or fails; never throws.
bool runGnuplot(const std::string& script_path, std::string* error = nullptr);

/// Writes `dir/errors.gp` (reading `dir/log.csv`) and renders `dir/errors.png`:
/// lateral and angular errors (estimated; true when `has_truth`) and omega
/// against time, key image switches marked (like the paper's Fig. 14/17).
bool writeErrorsPlot(const std::string& dir, const std::vector<double>& switch_times, bool has_truth,
                     const std::string& title, std::string* error = nullptr);

/// A polyline to draw, with its legend.
struct PlotPolyline {
  std::string label;           ///< legend text
  std::vector<Pose2D> points;  ///< vertices, in world coordinates (m, rad)
};

/// A key image pose to mark (arrow along its heading).
struct PlotKeyPose {
  int id = -1;  ///< key image id (drawn beside the arrow)
  Pose2D wPr;   ///< its pose in the world (m, rad)
};

/// Writes `dir/<name>.gp` and its data files, renders `dir/<name>.png`: a top
/// view with the world's walls and boxes, the given polylines (taught and
/// repeated runs) and key image poses.
bool writeTopView(const std::string& dir, const std::string& name, const World* world,
                  const std::vector<PlotPolyline>& taught, const std::vector<PlotPolyline>& repeated,
                  const std::vector<PlotKeyPose>& keys, const std::string& title, std::string* error = nullptr);

}  // namespace vmnav
