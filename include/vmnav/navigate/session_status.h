#pragma once
/// @file
/// A NavigationSession's status line (NavigationSession::statusJson()) read
/// back: what a process that does not run the navigator (a simulator node, a
/// monitor) learns of it (docs/design.md §3.3).

#include <string>
#include <vector>

namespace vmnav {

/// The fields of one status line. Fields a line does not carry keep their
/// defaults; `has_navigator` and `has_step` say which groups it carried.
struct SessionStatus {
  std::string state;   ///< toString(SessionState)
  std::string reason;  ///< why the command is zero, empty while driving
  int goal = -1;       ///< goal key image id (-1: none yet)
  int frames = 0;      ///< images that stepped the navigator in this mission

  bool has_navigator = false;  ///< the navigator fields below are set
  std::string phase;           ///< toString(NavigationPhase)
  std::string stop_reason;     ///< toString(StopReason)
  int relocalizations = 0;     ///< stop / relocalize / replan cycles
  std::vector<int> route;      ///< key image ids of the route followed
  std::string tracker;         ///< toString(TrackerKind)
  std::string controller;      ///< toString(ControllerKind)
  std::string method;          ///< NavigatorOptions::method

  bool has_step = false;  ///< the last step's fields below are set
  int target_key = -1;    ///< key image being reached
  double stamp = 0.0;     ///< (s, stamp clock) the image the last step was on
  double v = 0.0;         ///< (m/s) command sent (0 unless running)
  double omega = 0.0;     ///< (rad/s) command sent
  bool estimate_ok = false;  ///< the step measured the state
  /// (ms) the navigator's step time, when the line carries `frame_ms` (a node
  /// adds it to the lines of its steps), else -1.
  double frame_ms = -1.0;

  /// Whether the mission has ended (state "finished").
  bool finished() const { return state == "finished"; }
};

/// Reads a status line. Throws InputError naming `source` when it is not a
/// JSON object or a field has the wrong type.
SessionStatus parseSessionStatus(const std::string& json, const std::string& source = "status");

}  // namespace vmnav
