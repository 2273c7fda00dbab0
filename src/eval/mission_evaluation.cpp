#include "vmnav/eval/mission_evaluation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include <nlohmann/json.hpp>

namespace vmnav {

MissionEvaluator::MissionEvaluator(const VisualMemory& memory, const TeachGroundTruth* truth)
    : memory_(memory), truth_(truth) {}

std::optional<PlanarState> MissionEvaluator::trueState(int key_id, const Pose2D& wPr) const {
  if (!truth_) return std::nullopt;
  auto it = truth_->key_images.find(key_id);
  if (it == truth_->key_images.end()) return std::nullopt;
  const Pose2D& k = it->second.wPr;
  const double dx = wPr.x - k.x, dy = wPr.y - k.y;
  PlanarState s;
  s.s = std::cos(k.yaw) * dx + std::sin(k.yaw) * dy;
  s.y = -std::sin(k.yaw) * dx + std::cos(k.yaw) * dy;
  s.theta = simWrapAngle(wPr.yaw - k.yaw);
  return s;
}

void MissionEvaluator::setRoute(const Route& route) {
  if (!truth_) return;
  for (const RouteSegment& seg : route.segments) {
    const VisualPath& path = memory_.path(seg.path_id);
    auto traj = truth_->trajectories.find(seg.path_id);
    const int first_id = path.key_ids.at(seg.first_index), last_id = path.key_ids.at(seg.last_index);
    auto a = truth_->key_images.find(first_id), b = truth_->key_images.find(last_id);
    std::vector<Eigen::Vector2d> line;
    if (traj != truth_->trajectories.end() && a != truth_->key_images.end() && b != truth_->key_images.end()) {
      for (const StampedPose& p : traj->second)
        if (p.timestamp >= a->second.timestamp - 1e-6 && p.timestamp <= b->second.timestamp + 1e-6)
          line.emplace_back(p.wMr[0][3], p.wMr[1][3]);
    }
    if (line.empty()) {
      for (int i = seg.first_index; i <= seg.last_index; ++i) {
        auto k = truth_->key_images.find(path.key_ids[i]);
        if (k != truth_->key_images.end()) line.emplace_back(k->second.wPr.x, k->second.wPr.y);
      }
    }
    if (!line.empty()) polylines_.push_back(std::move(line));
  }
}

std::optional<double> MissionEvaluator::lateralError(const Pose2D& wPr) const {
  if (!truth_ || polylines_.empty()) return std::nullopt;
  const Eigen::Vector2d p(wPr.x, wPr.y);
  double best = 1e300;
  for (const auto& line : polylines_) {
    if (line.size() == 1) best = std::min(best, (p - line[0]).norm());
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d a = line[i], ab = line[i + 1] - line[i];
      const double L2 = ab.squaredNorm();
      const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
      best = std::min(best, (p - (a + t * ab)).norm());
    }
  }
  return best;
}

void MissionEvaluator::add(const NavigationStepReport& report, const std::optional<Pose2D>& wPr,
                           const Odometry& odometry) {
  ++frames_;
  if (t0_ < 0) t0_ = report.timestamp;
  t1_ = report.timestamp;
  frame_ms_.push_back(report.frame_ms);
  if (report.target_key >= 0 && (targeted_.empty() || targeted_.back() != report.target_key))
    targeted_.push_back(report.target_key);
  if (!std::isfinite(report.command.v) || !std::isfinite(report.command.omega)) finite_ = false;
  max_v_ = std::max(max_v_, std::abs(report.command.v));
  max_omega_ = std::max(max_omega_, std::abs(report.command.omega));
  if (last_odo_) distance_odo_ += std::hypot(odometry.oPr.x - last_odo_->oPr.x, odometry.oPr.y - last_odo_->oPr.y);
  last_odo_ = odometry;
  if (wPr) {
    if (last_pose_) distance_gt_ += std::hypot(wPr->x - last_pose_->x, wPr->y - last_pose_->y);
    if (!first_pose_) first_pose_ = wPr;
    last_pose_ = wPr;
    if (auto lat = lateralError(*wPr)) {
      lateral_.push_back(*lat);
      lateral_distance_.push_back(distance_gt_);
      // The start transient (converging from the start offset) ends when the
      // robot first comes close to the taught path.
      if (converged_from_ < 0 && *lat < kConvergedLateral) converged_from_ = static_cast<long>(lateral_.size()) - 1;
    }
  }
}

LateralErrorFigures MissionEvaluator::lateralFigures() const {
  LateralErrorFigures f;
  f.known = !lateral_.empty();
  for (double e : lateral_) f.max_lateral_error_including_start_m = std::max(f.max_lateral_error_including_start_m, e);
  // After the start transient (every frame when the robot never converged).
  const std::size_t from = converged_from_ < 0 ? 0 : static_cast<std::size_t>(converged_from_);
  if (from < lateral_.size()) {
    double sum2 = 0;
    for (std::size_t i = from; i < lateral_.size(); ++i) {
      f.max_lateral_error_m = std::max(f.max_lateral_error_m, lateral_[i]);
      sum2 += lateral_[i] * lateral_[i];
    }
    f.rms_lateral_error_m = std::sqrt(sum2 / static_cast<double>(lateral_.size() - from));
  }
  // Held offset, every frame: for each frame i, the stretch [i, j] with j the
  // first frame at least kHeldDistance of travel further; the smallest error in
  // it (sliding-window minimum, a deque of indices of increasing errors); the
  // largest of those minima.
  const std::size_t n = lateral_.size();
  const double window = kHeldDistance - 1e-9;  // distances are sums of steps
  std::deque<std::size_t> q;
  std::size_t j = 0, pushed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    j = std::max(j, i);
    while (j < n && lateral_distance_[j] - lateral_distance_[i] < window) ++j;
    if (j == n) break;  // no stretch that long from here on
    for (; pushed <= j; ++pushed) {
      while (!q.empty() && lateral_[q.back()] >= lateral_[pushed]) q.pop_back();
      q.push_back(pushed);
    }
    while (q.front() < i) q.pop_front();
    f.max_held_lateral_offset_m = std::max(f.max_held_lateral_offset_m, lateral_[q.front()]);
  }
  return f;
}

NavigatorOutcome NavigatorOutcome::of(const Navigator& navigator) {
  NavigatorOutcome o;
  o.stop_reason = toString(navigator.stopReason());
  for (const RouteStep& st : navigator.route().steps) o.route.push_back(st.key_id);
  o.relocalizations = navigator.relocalizations();
  o.tracker = toString(navigator.options().tracker);
  o.controller = toString(navigator.options().controller);
  o.method = navigator.options().method;
  return o;
}

MissionSummary MissionEvaluator::summarize(const Navigator& navigator, int goal_key, double wall_time_s) const {
  return summarize(NavigatorOutcome::of(navigator), goal_key, wall_time_s);
}

MissionSummary MissionEvaluator::summarize(const NavigatorOutcome& navigator, int goal_key,
                                           double wall_time_s) const {
  MissionSummary s;
  s.success = navigator.stop_reason == toString(StopReason::kGoalReached);
  s.stop_reason = navigator.stop_reason;
  s.goal_key = goal_key;
  // The key images actually targeted, in order, over every route followed (a
  // relocalization replans from where the robot is).
  std::set<int> paths;
  for (int id : targeted_) {
    s.route_keyimages.push_back(id);
    if (memory_.hasKeyImage(id)) paths.insert(memory_.keyImage(id).path_id);
  }
  if (targeted_.empty())
    for (int id : navigator.route) {
      s.route_keyimages.push_back(id);
      paths.insert(memory_.keyImage(id).path_id);
    }
  s.route_paths = static_cast<int>(paths.size());
  s.relocalizations = navigator.relocalizations;
  s.frames = frames_;
  s.mission_time_s = t0_ >= 0 ? t1_ - t0_ : 0.0;
  s.wall_time_s = wall_time_s;
  s.tracker = navigator.tracker;
  s.method = navigator.method;
  s.controller = navigator.controller;
  s.max_abs_v = max_v_;
  s.max_abs_omega = max_omega_;
  s.commands_finite = finite_;
  s.distance_m = last_pose_ ? distance_gt_ : distance_odo_;
  if (last_pose_) {
    if (auto st = trueState(goal_key, *last_pose_)) {
      s.has_ground_truth = true;
      s.final_position_error_m = std::hypot(st->s, st->y);
      s.final_heading_error_deg = std::abs(st->theta) * 180.0 / M_PI;
      s.final_longitudinal_error_m = st->s;
      s.final_lateral_error_m = st->y;
    }
  }
  const LateralErrorFigures lat = lateralFigures();
  s.max_lateral_error_m = lat.max_lateral_error_m;
  s.rms_lateral_error_m = lat.rms_lateral_error_m;
  s.max_lateral_error_including_start_m = lat.max_lateral_error_including_start_m;
  s.max_held_lateral_offset_m = lat.max_held_lateral_offset_m;
  if (!frame_ms_.empty()) {
    std::vector<double> v = frame_ms_;
    double sum = 0;
    for (double x : v) sum += x;
    s.mean_frame_ms = sum / v.size();
    std::sort(v.begin(), v.end());
    s.median_frame_ms = v[v.size() / 2];
    s.max_frame_ms = v.back();
  }
  return s;
}

std::string MissionSummary::toJson() const {
  nlohmann::ordered_json j;
  j["success"] = success;
  j["stop_reason"] = stop_reason;
  j["goal_key"] = goal_key;
  j["route_keyimages"] = route_keyimages;
  j["route_paths"] = route_paths;
  j["relocalizations"] = relocalizations;
  j["frames"] = frames;
  j["mission_time_s"] = mission_time_s;
  j["wall_time_s"] = wall_time_s;
  j["real_time_factor"] = wall_time_s > 0 ? mission_time_s / wall_time_s : 0.0;
  j["distance_m"] = distance_m;
  j["has_ground_truth"] = has_ground_truth;
  auto gt = [&](const char* key, double v) {
    if (has_ground_truth) j[key] = v; else j[key] = nullptr;
  };
  gt("final_position_error_m", final_position_error_m);
  gt("final_heading_error_deg", final_heading_error_deg);
  gt("final_longitudinal_error_m", final_longitudinal_error_m);
  gt("final_lateral_error_m", final_lateral_error_m);
  gt("max_lateral_error_m", max_lateral_error_m);
  gt("rms_lateral_error_m", rms_lateral_error_m);
  gt("max_lateral_error_including_start_m", max_lateral_error_including_start_m);
  gt("max_held_lateral_offset_m", max_held_lateral_offset_m);
  j["mean_frame_ms"] = mean_frame_ms;
  j["median_frame_ms"] = median_frame_ms;
  j["max_frame_ms"] = max_frame_ms;
  j["max_abs_v"] = max_abs_v;
  j["max_abs_omega"] = max_abs_omega;
  j["commands_finite"] = commands_finite;
  j["tracker"] = tracker;
  j["controller"] = controller;
  j["camera"] = camera;
  if (!mixed_cameras.empty()) {
    j["memory_camera"] = memory_camera;
    j["robot_camera"] = robot_camera;
    j["mixed_cameras"] = mixed_cameras;
  }
  j["method"] = method;
  j["command_latency_s"] = command_latency_s;
  return j.dump(2);
}

}  // namespace vmnav
