#include "vmnav/navigate/session_status.h"

#include <nlohmann/json.hpp>

#include "vmnav/core/error.h"

namespace vmnav {

namespace {

/// `j[key]` into `out` when present and not null.
template <typename T>
void get(const nlohmann::json& j, const char* key, T& out) {
  const auto it = j.find(key);
  if (it != j.end() && !it->is_null()) out = it->get<T>();
}

}  // namespace

SessionStatus parseSessionStatus(const std::string& json, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const std::exception& e) {
    throw InputError(source, json.substr(0, 80), std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(source, json.substr(0, 80), "not a JSON object");
  SessionStatus s;
  try {
    get(j, "state", s.state);
    get(j, "reason", s.reason);
    get(j, "goal", s.goal);
    get(j, "frames", s.frames);
    s.has_navigator = j.contains("phase");
    get(j, "phase", s.phase);
    get(j, "stop_reason", s.stop_reason);
    get(j, "relocalizations", s.relocalizations);
    get(j, "route", s.route);
    get(j, "tracker", s.tracker);
    get(j, "controller", s.controller);
    get(j, "method", s.method);
    s.has_step = j.contains("stamp");
    get(j, "target_key", s.target_key);
    get(j, "stamp", s.stamp);
    get(j, "v", s.v);
    get(j, "omega", s.omega);
    get(j, "estimate_ok", s.estimate_ok);
    get(j, "frame_ms", s.frame_ms);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, json.substr(0, 80), std::string("bad field: ") + e.what());
  }
  return s;
}

}  // namespace vmnav
