#include "vmnav/eval/mission_log.h"

#include <iomanip>

#include "vmnav/core/error.h"

namespace vmnav {

MissionLogWriter::MissionLogWriter(const std::string& path) : path_(path), out_(path, std::ios::trunc) {
  if (!out_) throw InputError(path, "", "cannot write log file");
  out_ << "time_s,frame,phase,target_key,route_pos,correspondences,inliers,estimate_ok,s_est_m,y_est_m,"
          "theta_est_rad,v_mps,omega_radps,switched,dropped,event,frame_ms,s_true_m,y_true_m,theta_true_rad,"
          "x_true_m,y_world_true_m,yaw_true_rad,lateral_error_true_m,decided_by,plane\n";
  out_ << std::setprecision(9);
}

void MissionLogWriter::write(const NavigationStepReport& r, const LogTruth& truth) {
  auto cell = [](std::string text) {
    for (char& c : text)
      if (c == ',' || c == '\n' || c == '"') c = ';';
    return text;
  };
  const std::string event = cell(r.event);
  out_ << r.timestamp << ',' << r.frame_index << ',' << toString(r.phase) << ',' << r.target_key << ','
       << r.route_position << ',' << r.correspondences << ',' << r.inliers << ',' << (r.estimate_ok ? 1 : 0) << ',';
  if (r.estimate_ok)
    out_ << r.state.s << ',' << r.state.y << ',' << r.state.theta << ',';
  else
    out_ << ",,,";
  out_ << r.command.v << ',' << r.command.omega << ',' << (r.switched ? 1 : 0) << ',' << (r.dropped_frame ? 1 : 0)
       << ',' << event << ',' << std::setprecision(4) << r.frame_ms << std::setprecision(9) << ',';
  if (truth.state)
    out_ << truth.state->s << ',' << truth.state->y << ',' << truth.state->theta << ',';
  else
    out_ << ",,,";
  if (truth.wPr)
    out_ << truth.wPr->x << ',' << truth.wPr->y << ',' << truth.wPr->yaw << ',';
  else
    out_ << ",,,";
  if (truth.lateral) out_ << *truth.lateral;
  out_ << ',' << cell(r.decided_by) << ',' << r.plane << '\n';
}

void MissionLogWriter::close() {
  out_.flush();
  if (!out_) throw InputError(path_, "", "write error");
  out_.close();
}

}  // namespace vmnav
