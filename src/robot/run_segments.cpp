#include "vmnav/robot/run_segments.h"

#include <cmath>
#include <set>

#include "core/yaml_reader_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void validateRunSegments(const std::vector<RunSegment>& segments, const std::string& source) {
  if (segments.empty()) throw InputError(source, "paths", "must list at least one path");
  std::set<std::string> names;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const RunSegment& s = segments[i];
    const std::string field = "paths[" + std::to_string(i) + "]";
    if (s.name.empty()) throw InputError(source, field + ".name", "must not be empty");
    if (!names.insert(s.name).second)
      throw InputError(source, field + ".name", "'" + s.name + "' names two paths");
    if (!std::isfinite(s.start) || s.start < 0)
      throw InputError(source, field + ".start", "must be finite and >= 0 s, got " + formatValue(s.start));
    if (!std::isfinite(s.end) || s.end <= s.start)
      throw InputError(source, field + ".end",
                       "must be finite and after start (" + formatValue(s.start) + " s), got " + formatValue(s.end));
    if (i > 0 && s.start < segments[i - 1].end)
      throw InputError(source, field + ".start",
                       formatValue(s.start) + " s is before the end of paths[" + std::to_string(i - 1) + "] (" +
                           formatValue(segments[i - 1].end) + " s): the paths must follow each other in time");
  }
}

std::vector<RunSegment> loadRunSegments(const std::string& path) {
  const yamlio::YamlFile file(path);
  const YAML::Node& top = file.topLevelMap();
  file.checkKeys(top, {"paths"}, "");
  const YAML::Node list = file.require(top, "paths", "");
  file.expectSequence(list, "paths");
  std::vector<RunSegment> segments;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "paths[" + std::to_string(i) + "]";
    const YAML::Node item = list[i];
    file.expectMap(item, field);
    file.checkKeys(item, {"name", "start", "end"}, field);
    RunSegment s;
    s.name = file.string(file.require(item, "name", field), field + ".name");
    s.start = file.number(file.require(item, "start", field), field + ".start");
    s.end = file.number(file.require(item, "end", field), field + ".end");
    segments.push_back(s);
  }
  validateRunSegments(segments, path);
  return segments;
}

}  // namespace vmnav
