#pragma once
/// @file
/// The per-frame navigation log `log.csv` (docs/design.md §6).

#include <fstream>
#include <optional>
#include <string>

#include "vmnav/geometry/planar_state.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/sim/pose2d.h"

namespace vmnav {

/// Ground-truth columns of one log row (empty when unknown).
struct LogTruth {
  std::optional<PlanarState> state;  ///< true (s, y, theta) wrt the target key image
  std::optional<Pose2D> wPr;         ///< true robot pose
  std::optional<double> lateral;     ///< distance to the taught path (m)
};

/// Writes `log.csv`. Columns 1–16 and 25 are computed by the navigator alone
/// (identical with or without ground truth); 17 is the step time; 18–24 the
/// ground truth.
/// time_s, frame, phase, target_key, route_pos, correspondences, inliers,
/// estimate_ok, s_est_m, y_est_m, theta_est_rad, v_mps, omega_radps, switched,
/// dropped, event, frame_ms, s_true_m, y_true_m, theta_true_rad, x_true_m,
/// y_world_true_m, yaw_true_rad, lateral_error_true_m, decided_by
/// (NavigationStepReport::decided_by: which check decided, docs/design.md §6).
class MissionLogWriter {
 public:
  /// Opens `path` for writing (throws InputError when it cannot).
  explicit MissionLogWriter(const std::string& path);
  /// Appends one row.
  void write(const NavigationStepReport& report, const LogTruth& truth);
  /// Flushes and closes; throws InputError on write errors.
  void close();

 private:
  std::string path_;
  std::ofstream out_;
};

/// Column numbers (1-based) of log.csv used by the plot scripts.
namespace log_columns {
constexpr int kTime = 1;        ///< time (s)
constexpr int kEstimateOk = 8;   ///< 1 when the state was measured this frame
constexpr int kSEst = 9;         ///< estimated s (m)
constexpr int kYEst = 10;        ///< estimated y (m)
constexpr int kThetaEst = 11;    ///< estimated theta (rad)
constexpr int kV = 12;           ///< V sent (m/s)
constexpr int kOmega = 13;       ///< omega sent (rad/s)
constexpr int kSwitched = 14;    ///< 1 when the target key image advanced
constexpr int kFrameMs = 17;     ///< frame time (ms)
constexpr int kSTrue = 18;       ///< true s (m)
constexpr int kYTrue = 19;       ///< true y (m)
constexpr int kThetaTrue = 20;   ///< true theta (rad)
constexpr int kDecidedBy = 25;   ///< which check decided (text)
}

}  // namespace vmnav
