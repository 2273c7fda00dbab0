#include "vmnav/navigate/mission_loop.h"

namespace vmnav {

std::string toString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return "none";
    case StopReason::kGoalReached: return "goal_reached";
    case StopReason::kLost: return "lost";
    case StopReason::kTimeout: return "timeout";
    case StopReason::kUnreachableGoal: return "unreachable_goal";
    case StopReason::kNotLocalized: return "not_localized";
    case StopReason::kEndOfStream: return "end_of_stream";
    case StopReason::kGoalMissed: return "goal_missed";
    case StopReason::kBlocked: return "blocked";
  }
  return "none";
}

std::string toString(NavigationPhase phase) {
  switch (phase) {
    case NavigationPhase::kLocalizing: return "localizing";
    case NavigationPhase::kFollowing: return "following";
    case NavigationPhase::kAligning: return "aligning";
    case NavigationPhase::kRetreating: return "retreating";
    case NavigationPhase::kRegaining: return "regaining";
    case NavigationPhase::kTurning: return "turning";
    case NavigationPhase::kRelocalizing: return "relocalizing";
    case NavigationPhase::kGoalReached: return "goal_reached";
    case NavigationPhase::kFailed: return "failed";
  }
  return "failed";
}

StopReason runMission(ImageSource& source, Drive& drive, Navigator& navigator, const MissionCallback& callback,
                      const MissionOptions& options) {
  StopReason reason = StopReason::kEndOfStream;
  for (int i = 0; i < options.max_frames; ++i) {
    std::optional<Frame> frame = source.next();
    if (!frame) break;
    NavigationStepReport report = navigator.step(*frame, drive.odometry());
    drive.send(report.command);
    if (callback) callback(*frame, report);
    if (navigator.finished()) {
      reason = navigator.stopReason();
      break;
    }
  }
  drive.send({0.0, 0.0});
  return reason;
}

}  // namespace vmnav
