#include "vmnav/eval/sim_robot.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/sim_image_source.h"

namespace fs = std::filesystem;

namespace vmnav {

void SimRobotConfig::validate() const {
  if (!world) throw InputError("SimRobotConfig", "world", "no world given");
  internal::OptionErrors errors("SimRobotConfig");
  errors.require(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.yaw), "start",
                 std::to_string(start.x) + "," + std::to_string(start.y) + "," + std::to_string(start.yaw),
                 "finite");
  errors.require(truth == nullptr || memory != nullptr, "truth", "given", "needs the memory as well");
  errors.nested("simulator", simulator);
  errors.throwIfAny();
}

namespace {

/// A frame captured and not yet reported.
struct Pending {
  double time = 0.0;
  SimFrameState state;
};

}  // namespace

struct SimRobot::Impl {
  SimRobotConfig config;
  Simulator sim;
  SimImageSource source;
  SimDrive drive;
  std::optional<MissionEvaluator> evaluator;
  std::deque<Pending> pending;
  std::vector<StampedPose> repeated;
  std::optional<SessionStatus> last_status;
  std::vector<int> last_route;
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  int frames = 0;
  int reported = 0;
  std::vector<VelocityCommand> commands_since_capture;
  std::optional<VelocityCommand> answer;  // lock-step: the last reported frame's command
  bool last_reported = true;
  bool finished = false;

  explicit Impl(const SimRobotConfig& c) : config(c), sim(*c.world, c.rig, c.simulator), source(sim), drive(sim) {
    sim.reset(c.start);
    if (c.memory) evaluator.emplace(*c.memory, c.truth);
  }
};

SimRobot::SimRobot(const SimRobotConfig& config) {
  config.validate();
  impl_ = std::make_unique<Impl>(config);
}

SimRobot::~SimRobot() = default;

SimRobotFrame SimRobot::capture() {
  Impl& im = *impl_;
  if (im.config.lockstep && im.answer) im.drive.send(*im.answer);
  const std::optional<Frame> f = im.source.next();  // never ends (no duration)
  SimRobotFrame out;
  out.time = f->timestamp;
  out.image = f->image;
  const SimFrameState st = frameState(im.sim);
  out.odometry = st.odometry;
  out.wPr = st.wPr;
  im.pending.push_back({out.time, st});
  ++im.frames;
  im.commands_since_capture.clear();
  im.last_reported = false;
  return out;
}

void SimRobot::command(const VelocityCommand& command) {
  if (!impl_->config.lockstep) impl_->drive.send(command);
  impl_->commands_since_capture.push_back(command);
}

bool SimRobot::report(const SessionStatus& status, double frame_time) {
  Impl& im = *impl_;
  const double half = 0.5 / im.sim.options().camera_rate;
  std::size_t best = im.pending.size();
  for (std::size_t i = 0; i < im.pending.size(); ++i)
    if (std::abs(im.pending[i].time - frame_time) <= half &&
        (best == im.pending.size() ||
         std::abs(im.pending[i].time - frame_time) < std::abs(im.pending[best].time - frame_time)))
      best = i;
  if (best == im.pending.size()) return false;
  const Pending p = im.pending[best];
  // Earlier frames will not be reported any more (the navigator skipped them).
  im.pending.erase(im.pending.begin(), im.pending.begin() + static_cast<long>(best) + 1);
  if (im.pending.empty()) im.last_reported = true;
  ++im.reported;
  im.last_status = status;
  im.answer = VelocityCommand{status.v, status.omega};
  if (status.finished()) im.finished = true;
  if (im.evaluator) {
    // The navigator (re)plans exactly when it localizes: the taught segments of
    // every route it follows count for the lateral error (as runSimMission()).
    if (!status.route.empty() && status.route != im.last_route) {
      im.evaluator->setRoute(im.config.memory->routeOf(status.route));
      im.last_route = status.route;
    }
    NavigationStepReport r;
    r.timestamp = p.time;
    r.frame_ms = status.frame_ms >= 0.0 ? status.frame_ms : 0.0;
    r.target_key = status.target_key;
    r.command = {status.v, status.omega};
    im.evaluator->add(r, p.state.wPr, p.state.odometry);
  }
  im.repeated.push_back({p.time, p.state.wMr});
  return true;
}

bool SimRobot::answered() const {
  const Impl& im = *impl_;
  if (im.frames == 0) return true;
  if (!im.last_reported || !im.answer) return false;
  for (const VelocityCommand& c : im.commands_since_capture)
    if (c.v == im.answer->v && c.omega == im.answer->omega) return true;
  return false;
}
bool SimRobot::finished() const { return impl_->finished; }
const std::optional<SessionStatus>& SimRobot::lastStatus() const { return impl_->last_status; }
int SimRobot::frames() const { return impl_->frames; }
int SimRobot::reportedFrames() const { return impl_->reported; }
const Simulator& SimRobot::simulator() const { return impl_->sim; }

MissionSummary SimRobot::finish() {
  Impl& im = *impl_;
  if (!im.evaluator) throw InputError("SimRobot", "memory", "finish() evaluates the mission: it needs the memory");
  im.sim.setCommand({0.0, 0.0});
  // Let the robot come to rest on the stop before measuring (as runSimMission()).
  for (int i = 0; i < 20; ++i) im.sim.advance(0.01);
  NavigationStepReport rest;
  rest.timestamp = im.sim.time();
  im.evaluator->add(rest, im.sim.groundTruthPose(), im.sim.odometry());
  NavigatorOutcome outcome;
  int goal = -1;
  if (im.last_status) {
    const SessionStatus& s = *im.last_status;
    outcome.stop_reason = s.stop_reason.empty() ? "none" : s.stop_reason;
    outcome.route = s.route;
    outcome.relocalizations = s.relocalizations;
    outcome.tracker = s.tracker;
    outcome.controller = s.controller;
    outcome.method = s.method;
    goal = s.goal;
  }
  for (int id : outcome.route)
    if (!im.config.memory->hasKeyImage(id))
      throw InputError("status", "route", "key image " + std::to_string(id) + " is not in the memory");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - im.wall0).count();
  MissionSummary summary = im.evaluator->summarize(outcome, goal, wall);
  summary.camera = im.config.rig.name;
  if (!im.config.out_dir.empty()) {
    const fs::path dir(im.config.out_dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(im.config.out_dir, "", "cannot create output directory: " + ec.message());
    std::ofstream js(dir / "summary.json");
    js << summary.toJson() << "\n";
    if (!js) throw InputError((dir / "summary.json").string(), "", "write error");
    writeTum((dir / "repeated.tum").string(), im.repeated);
  }
  return summary;
}

}  // namespace vmnav
