#include "vmnav/navigate/navigation_session.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <utility>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/robot/odometry_track.h"

namespace vmnav {

void NavigationSessionOptions::validate() const {
  internal::OptionErrors errors("NavigationSessionOptions");
  errors.require(std::isfinite(image_timeout) && image_timeout > 0.0, "image_timeout", image_timeout, "> 0 s");
  errors.require(std::isfinite(odometry_timeout) && odometry_timeout > 0.0, "odometry_timeout", odometry_timeout,
                 "> 0 s");
  errors.require(std::isfinite(odometry_history) && odometry_history >= 0.0, "odometry_history",
                 odometry_history, ">= 0 s");
  errors.require(std::isfinite(max_odometry_lag) && max_odometry_lag >= 0.0, "max_odometry_lag",
                 max_odometry_lag, ">= 0 s");
  errors.require(std::isfinite(stop_repeat) && stop_repeat >= 0.0, "stop_repeat", stop_repeat, ">= 0 s");
  errors.require(std::isfinite(odometry_wait) && odometry_wait >= 0.0, "odometry_wait", odometry_wait, ">= 0 s");
  errors.throwIfAny();
}

std::string toString(SessionState state) {
  switch (state) {
    case SessionState::kIdle: return "idle";
    case SessionState::kRunning: return "running";
    case SessionState::kWaiting: return "waiting";
    case SessionState::kStopped: return "stopped";
    case SessionState::kFinished: return "finished";
    case SessionState::kError: return "error";
  }
  return "unknown";
}

namespace {

bool finite(const Odometry& o) {
  return std::isfinite(o.timestamp) && std::isfinite(o.oPr.x) && std::isfinite(o.oPr.y) &&
         std::isfinite(o.oPr.yaw);
}

/// `text` as a JSON string literal.
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

/// A number for JSON: null when not finite.
std::string jsonNumber(double value, int digits = 9) {
  if (!std::isfinite(value)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

}  // namespace

struct NavigationSession::Impl {
  const VisualMemory& memory;
  CameraRig rig;
  NavigatorOptions navigator_options;
  NavigationSessionOptions options;
  CorrespondenceSourceFactory factory;

  std::unique_ptr<Navigator> navigator;
  SessionState state = SessionState::kIdle;
  std::string reason = "no_goal";
  int goal = -1;
  int frames = 0;
  int rejected_odometry = 0;
  double mission_start = 0.0;        // (s, receive clock)
  double last_image_rx = -1.0;       // (s, receive clock), < 0: none in this mission
  double last_image_stamp = 0.0;     // (s, stamp clock)
  bool have_image_stamp = false;
  double last_odometry_rx = -1.0;    // (s, receive clock), < 0: none ever
  std::vector<Odometry> odometry;    // stamp order, the last odometry_history s
  double last_stop_sent = 0.0;       // (s, receive clock) of the last zero sent while waiting
  std::optional<NavigationStepReport> last_report;
  std::optional<Frame> held;         // an image waiting for odometry at its stamp (odometry_wait)
  double held_rx = 0.0;              // (s, receive clock) when it came

  Impl(const VisualMemory& m, const CameraRig& r, const NavigatorOptions& n, const NavigationSessionOptions& o,
       CorrespondenceSourceFactory f)
      : memory(m), rig(r), navigator_options(n), options(o), factory(std::move(f)) {}

  SessionOutput output(bool send) const {
    SessionOutput out;
    out.send = send;
    out.state = state;
    out.reason = state == SessionState::kRunning ? std::string() : reason;
    return out;
  }

  /// Leaves driving for `to` with `why`: a zero command to send.
  SessionOutput halt(SessionState to, std::string why, double now) {
    state = to;
    reason = std::move(why);
    last_stop_sent = now;
    return output(true);
  }

  bool missionRuns() const { return state == SessionState::kRunning || state == SessionState::kWaiting; }

  /// The input that timed out at `now`, empty when none.
  std::string timedOut(double now) const {
    const double image_since = last_image_rx >= 0.0 ? last_image_rx : mission_start;
    if (now - image_since > options.image_timeout) return "image_timeout";
    if (options.require_odometry) {
      const double odometry_since = std::max(last_odometry_rx, mission_start);
      if (now - odometry_since > options.odometry_timeout) return "odometry_timeout";
    }
    return {};
  }

  /// The odometry at stamp `t`: interpolated within the history, the nearest
  /// sample within max_odometry_lag of it, else none.
  std::optional<Odometry> odometryAt(double t) const {
    if (!options.require_odometry) return Odometry{t, PlanarPose{}};
    if (odometry.empty()) return std::nullopt;
    const Odometry& first = odometry.front();
    const Odometry& last = odometry.back();
    if (t >= last.timestamp) {
      if (t - last.timestamp > options.max_odometry_lag) return std::nullopt;
      return Odometry{t, last.oPr};
    }
    if (t <= first.timestamp) {
      if (first.timestamp - t > options.max_odometry_lag) return std::nullopt;
      return Odometry{t, first.oPr};
    }
    return OdometryTrack(odometry).at(t);
  }

  void startMission(int goal_key_id, double now) {
    std::unique_ptr<Navigator> nav =
        factory ? std::make_unique<Navigator>(memory, rig, navigator_options, factory())
                : std::make_unique<Navigator>(memory, rig, navigator_options);
    nav->setGoal(goal_key_id);
    navigator = std::move(nav);
    goal = goal_key_id;
    state = SessionState::kRunning;
    reason.clear();
    frames = 0;
    mission_start = now;
    last_image_rx = -1.0;
    have_image_stamp = false;
    last_report.reset();
    held.reset();
  }

  /// Steps the navigator on `frame` with the odometry at its stamp.
  SessionOutput step(const Frame& frame, double now) {
    const std::optional<Odometry> odo = odometryAt(frame.timestamp);
    if (!odo) return halt(SessionState::kWaiting, "odometry_stale", now);
    Frame f = frame;
    f.index = frames;
    try {
      NavigationStepReport report = navigator->step(f, *odo);
      ++frames;
      report.cur_points.clear();
      report.key_points.clear();
      last_report = std::move(report);
    } catch (const std::exception& e) {
      return halt(SessionState::kError, std::string("error: ") + e.what(), now);
    }
    const VelocityCommand& c = last_report->command;
    if (navigator->finished()) {
      SessionOutput out = halt(SessionState::kFinished, toString(navigator->stopReason()), now);
      out.report = &*last_report;
      return out;
    }
    if (!std::isfinite(c.v) || !std::isfinite(c.omega)) {
      SessionOutput out = halt(SessionState::kError, "error: non-finite command", now);
      out.report = &*last_report;
      return out;
    }
    state = SessionState::kRunning;
    reason.clear();
    SessionOutput out = output(true);
    out.command = c;
    out.report = &*last_report;
    return out;
  }

  /// Steps the held image, if any, while a mission runs.
  SessionOutput stepHeld(double now) {
    Frame f = std::move(*held);
    held.reset();
    if (!missionRuns()) return output(false);
    return step(f, now);
  }
};

NavigationSession::NavigationSession(const VisualMemory& memory, const CameraRig& rig,
                                     const NavigatorOptions& navigator, const NavigationSessionOptions& options,
                                     CorrespondenceSourceFactory factory) {
  options.validate();
  navigator.validate();
  if (memory.empty()) throw InputError("NavigationSession: the memory has no key image");
  impl_ = std::make_unique<Impl>(memory, rig, navigator, options, std::move(factory));
}

NavigationSession::~NavigationSession() = default;

SessionOutput NavigationSession::setGoal(int goal_key_id, double now) {
  if (!impl_->memory.hasKeyImage(goal_key_id))
    throw InputError("goal", std::to_string(goal_key_id), "no key image with this id in the memory");
  try {
    impl_->startMission(goal_key_id, now);
  } catch (const std::exception& e) {
    impl_->navigator.reset();
    return impl_->halt(SessionState::kError, std::string("error: ") + e.what(), now);
  }
  // Nothing moves before the first image: a zero now, so that an earlier
  // mission's last command does not hold.
  return impl_->output(true);
}

SessionOutput NavigationSession::stop(double now) {
  if (!impl_->missionRuns()) return impl_->output(false);
  return impl_->halt(SessionState::kStopped, "stopped", now);
}

SessionOutput NavigationSession::restart(double now) {
  if (impl_->goal < 0) return impl_->output(false);
  return setGoal(impl_->goal, now);
}

SessionOutput NavigationSession::fail(double now, const std::string& what) {
  if (!impl_->missionRuns()) return impl_->output(false);
  return impl_->halt(SessionState::kError, "error: " + what, now);
}

SessionOutput NavigationSession::onImage(double now, const Frame& frame) {
  Impl& im = *impl_;
  if (!im.missionRuns()) return im.output(false);
  if (!std::isfinite(frame.timestamp) || (im.have_image_stamp && !(frame.timestamp > im.last_image_stamp)))
    return im.output(false);  // out of order: ignored, the image timeout still counts
  im.last_image_rx = now;
  im.last_image_stamp = frame.timestamp;
  im.have_image_stamp = true;

  if (!frame.image.empty() && (frame.image.type() != CV_8UC1 || frame.image.cols != im.rig.camera.width() ||
                               frame.image.rows != im.rig.camera.height()))
    return im.halt(SessionState::kError,
                   "error: image " + std::to_string(frame.image.cols) + "x" + std::to_string(frame.image.rows) +
                       " of " + std::to_string(frame.image.channels()) + " channel(s), expected 8-bit gray " +
                       std::to_string(im.rig.camera.width()) + "x" + std::to_string(im.rig.camera.height()),
                   now);
  const std::string late = im.timedOut(now);
  if (!late.empty()) {
    im.held.reset();
    return im.halt(SessionState::kWaiting, late, now);  // a zero for each image while waiting
  }
  if (im.options.odometry_wait > 0.0 && im.options.require_odometry &&
      (im.odometry.empty() || frame.timestamp > im.odometry.back().timestamp)) {
    // Held until odometry reaches its stamp (a newer image replaces it); the
    // caller's buffer may not outlive this call.
    im.held = frame;
    im.held->image = frame.image.clone();
    im.held_rx = now;
    return im.output(false);
  }
  im.held.reset();
  return im.step(frame, now);
}

SessionOutput NavigationSession::onOdometry(double now, const Odometry& odometry) {
  Impl& im = *impl_;
  if (!finite(odometry) || (!im.odometry.empty() && !(odometry.timestamp > im.odometry.back().timestamp))) {
    ++im.rejected_odometry;
    return im.output(false);
  }
  im.last_odometry_rx = now;
  im.odometry.push_back(odometry);
  // Keep the last odometry_history seconds (and at least the newest sample).
  std::size_t drop = 0;
  while (drop + 1 < im.odometry.size() &&
         odometry.timestamp - im.odometry[drop + 1].timestamp >= im.options.odometry_history)
    ++drop;
  if (drop > 0) im.odometry.erase(im.odometry.begin(), im.odometry.begin() + static_cast<long>(drop));
  if (im.held && odometry.timestamp >= im.held->timestamp) return im.stepHeld(now);
  return im.output(false);
}

SessionOutput NavigationSession::tick(double now) {
  Impl& im = *impl_;
  if (!im.missionRuns()) return im.output(false);
  if (im.held && now - im.held_rx >= im.options.odometry_wait) return im.stepHeld(now);
  const std::string late = im.timedOut(now);
  if (late.empty()) {
    // Fresh inputs: a wait ends with the next image's step, not here.
    return im.output(false);
  }
  if (im.state != SessionState::kWaiting || im.reason != late) return im.halt(SessionState::kWaiting, late, now);
  if (im.options.stop_repeat > 0.0 && now - im.last_stop_sent >= im.options.stop_repeat)
    return im.halt(SessionState::kWaiting, late, now);
  return im.output(false);
}

SessionState NavigationSession::state() const { return impl_->state; }
const std::string& NavigationSession::reason() const { return impl_->reason; }
int NavigationSession::goal() const { return impl_->goal; }
const Navigator* NavigationSession::navigator() const { return impl_->navigator.get(); }
const NavigationStepReport* NavigationSession::lastReport() const {
  return impl_->last_report ? &*impl_->last_report : nullptr;
}
int NavigationSession::frames() const { return impl_->frames; }
int NavigationSession::rejectedOdometry() const { return impl_->rejected_odometry; }
const NavigationSessionOptions& NavigationSession::options() const { return impl_->options; }

std::string NavigationSession::statusJson() const {
  const Impl& im = *impl_;
  std::ostringstream j;
  j << "{\"state\":" << jsonString(toString(im.state))
    << ",\"reason\":" << jsonString(im.state == SessionState::kRunning ? std::string() : im.reason)
    << ",\"goal\":" << im.goal << ",\"frames\":" << im.frames;
  if (im.navigator) {
    const Navigator& nav = *im.navigator;
    j << ",\"phase\":" << jsonString(toString(nav.phase()))
      << ",\"stop_reason\":" << jsonString(toString(nav.stopReason()))
      << ",\"relocalizations\":" << nav.relocalizations()
      << ",\"tracker\":" << jsonString(toString(nav.options().tracker))
      << ",\"controller\":" << jsonString(toString(nav.options().controller))
      << ",\"method\":" << jsonString(nav.options().method) << ",\"route\":[";
    const Route& route = nav.route();
    for (std::size_t i = 0; i < route.steps.size(); ++i) j << (i ? "," : "") << route.steps[i].key_id;
    j << "]";
  }
  if (im.last_report) {
    const NavigationStepReport& r = *im.last_report;
    const bool driving = im.state == SessionState::kRunning;
    j << ",\"target_key\":" << r.target_key << ",\"route_position\":" << r.route_position
      << ",\"estimate_ok\":" << (r.estimate_ok ? "true" : "false") << ",\"s\":" << jsonNumber(r.state.s)
      << ",\"y\":" << jsonNumber(r.state.y) << ",\"theta\":" << jsonNumber(r.state.theta)
      << ",\"v\":" << jsonNumber(driving ? r.command.v : 0.0, 17)
      << ",\"omega\":" << jsonNumber(driving ? r.command.omega : 0.0, 17) << ",\"inliers\":" << r.inliers
      << ",\"event\":" << jsonString(r.event) << ",\"stamp\":" << jsonNumber(r.timestamp, 17);
  }
  j << "}";
  return j.str();
}

}  // namespace vmnav
