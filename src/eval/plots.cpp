#include "vmnav/eval/plots.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "vmnav/eval/mission_log.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
std::string gpEscape(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~')
      out += std::string("\\\\") + c;  // literal in gnuplot's enhanced text mode
    else out += c;
  }
  return out;
}
}  // namespace

bool runGnuplot(const std::string& script_path, std::string* error) {
  const fs::path p = fs::absolute(script_path);
  const std::string cmd = "cd " + shellQuote(p.parent_path().string()) + " && gnuplot " +
                          shellQuote(p.filename().string()) + " > /dev/null 2> " +
                          shellQuote(p.filename().string() + ".log");
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    if (error) *error = "gnuplot failed on " + p.string() + " (see " + p.string() + ".log; is gnuplot installed?)";
    return false;
  }
  std::error_code ec;
  fs::remove(p.string() + ".log", ec);
  return true;
}

bool writeErrorsPlot(const std::string& dir, const std::vector<double>& switch_times, bool has_truth,
                     const std::string& title, std::string* error) {
  namespace c = log_columns;
  const fs::path gp = fs::path(dir) / "errors.gp";
  std::ofstream out(gp);
  if (!out) {
    if (error) *error = "cannot write " + gp.string();
    return false;
  }
  auto col = [](int k) { return "column(" + std::to_string(k) + ")"; };
  auto est = [&](int k, const std::string& scale) {
    return "(" + col(c::kEstimateOk) + " == 1 ? " + col(k) + scale + " : 1/0)";
  };
  out << "# Lateral and angular errors and omega against time (vmnav-navigate).\n"
      << "# Data: log.csv (one row per frame). Restyle and run: gnuplot errors.gp\n"
      << "set datafile separator ','\n"
      << "set terminal pngcairo size 1200,900 font ',10'\n"
      << "set output 'errors.png'\n"
      << "set multiplot layout 3,1 title \"" << gpEscape(title) << "\"\n"
      << "set grid\nset key top right\n";
  out << "# key image switches\n";
  for (double t : switch_times)
    out << "set arrow from " << t << ", graph 0 to " << t << ", graph 1 nohead lc rgb '#bbbbbb' dt 2\n";
  out << "set ylabel 'lateral error y (m)'\n"
      << "plot 'log.csv' every ::1 using 1:" << est(c::kYEst, "") << " with lines lw 1.5 title 'estimated'";
  if (has_truth) out << ", '' every ::1 using 1:(" << col(c::kYTrue) << ") with lines lw 1.5 title 'true'";
  out << "\nset ylabel 'angular error theta (deg)'\n"
      << "plot 'log.csv' every ::1 using 1:" << est(c::kThetaEst, "*180/pi") << " with lines lw 1.5 title 'estimated'";
  if (has_truth)
    out << ", '' every ::1 using 1:(" << col(c::kThetaTrue) << "*180/pi) with lines lw 1.5 title 'true'";
  out << "\nset ylabel 'omega (deg/s)'\nset xlabel 'time (s)'\n"
      << "plot 'log.csv' every ::1 using 1:(" << col(c::kOmega) << "*180/pi) with lines lw 1.5 title 'omega'\n"
      << "unset multiplot\n";
  out.close();
  return runGnuplot(gp.string(), error);
}

bool writeTopView(const std::string& dir, const std::string& name, const World* world,
                  const std::vector<PlotPolyline>& taught, const std::vector<PlotPolyline>& repeated,
                  const std::vector<PlotKeyPose>& keys, const std::string& title, std::string* error) {
  const fs::path base = fs::path(dir);
  auto writeLines = [&](const std::string& file, const std::vector<PlotPolyline>& lines) {
    std::ofstream f(base / file);
    f << "# x_m y_m (one block per path)\n" << std::setprecision(6);
    for (const auto& l : lines) {
      f << "# " << l.label << "\n";
      for (const Pose2D& p : l.points) f << p.x << ' ' << p.y << '\n';
      f << "\n\n";
    }
  };
  writeLines(name + "_taught.dat", taught);
  writeLines(name + "_repeated.dat", repeated);
  {
    std::ofstream f(base / (name + "_keyimages.dat"));
    f << "# x_m y_m dx dy id\n" << std::setprecision(6);
    for (const auto& k : keys)
      f << k.wPr.x << ' ' << k.wPr.y << ' ' << 0.25 * std::cos(k.wPr.yaw) << ' ' << 0.25 * std::sin(k.wPr.yaw)
        << ' ' << k.id << '\n';
  }
  {
    std::ofstream f(base / (name + "_walls.dat"));
    f << "# wall segments and box outlines: x_m y_m\n";
    if (world) {
      for (const Wall& w : world->walls) f << w.a.x() << ' ' << w.a.y() << '\n' << w.b.x() << ' ' << w.b.y() << "\n\n";
      for (const Box& b : world->boxes) {
        const double c = std::cos(b.yaw), s = std::sin(b.yaw);
        const double hx = b.size.x() / 2, hy = b.size.y() / 2;
        const double corners[5][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
        for (const auto& q : corners)
          f << b.center.x() + c * q[0] - s * q[1] << ' ' << b.center.y() + s * q[0] + c * q[1] << '\n';
        f << "\n";
      }
    }
  }
  const fs::path gp = base / (name + ".gp");
  std::ofstream out(gp);
  out << "# Top view (world frame, m). Restyle and run: gnuplot " << name << ".gp\n"
      << "set terminal pngcairo size 1400,1000 font ',10'\n"
      << "set output '" << name << ".png'\n"
      << "set title \"" << gpEscape(title) << "\"\n"
      << "set size ratio -1\nset grid\nset key outside right top\n"
      << "set xlabel 'x (m)'\nset ylabel 'y (m)'\n"
      << "plot '" << name << "_walls.dat' using 1:2 with lines lw 3 lc rgb '#444444' title 'walls'";
  for (std::size_t i = 0; i < taught.size(); ++i)
    out << ", '" << name << "_taught.dat' index " << i << " using 1:2 with lines lw 2 title \""
        << gpEscape(taught[i].label) << "\"";
  for (std::size_t i = 0; i < repeated.size(); ++i)
    out << ", '" << name << "_repeated.dat' index " << i << " using 1:2 with lines lw 2 lc rgb '#d62728' title \""
        << gpEscape(repeated[i].label) << "\"";
  if (!keys.empty())
    out << ", '" << name << "_keyimages.dat' using 1:2:3:4 with vectors head filled size 0.08,20 lc rgb '#000000'"
        << " title 'key images'";
  out << "\n";
  out.close();
  return runGnuplot(gp.string(), error);
}

}  // namespace vmnav
