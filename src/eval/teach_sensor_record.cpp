#include "vmnav/eval/teach_sensor_record.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

#include "core/option_errors_internal.h"
#include "core/yaml_reader_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

const char* const kTeachSensorFile = "sensor.yaml";

TeachSensorRecord TeachSensorRecord::of(const ImageEffects& effects) {
  TeachSensorRecord r;
  r.vignetting = effects.vignetting;
  r.sensor_noise = effects.sensor_noise;
  r.auto_exposure = effects.auto_exposure;
  r.noise_sigma = effects.noise_sigma;
  return r;
}

void TeachSensorRecord::validate() const {
  internal::OptionErrors e("TeachSensorRecord");
  e.nested("vignetting", vignetting);
  e.nested("sensor_noise", sensor_noise);
  e.nested("auto_exposure", auto_exposure);
  e.require(std::isfinite(noise_sigma) && noise_sigma >= 0.0, "noise_sigma", noise_sigma, "must be finite, >= 0");
  e.throwIfAny();
}

namespace {

/// The shortest of 15, 16 or 17 significant digits that reads back as `v`.
std::string exact(double v) {
  std::string text;
  for (int digits = 15; digits <= 17; ++digits) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    text = os.str();
    if (std::stod(text) == v) break;
  }
  return text;
}

}  // namespace

void saveTeachSensorRecord(const TeachSensorRecord& record, const std::string& path) {
  record.validate();
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write the sensor record");
  const auto flag = [](bool b) { return b ? "true" : "false"; };
  out << "# The camera sensor model of this simulated teach (docs/design.md 7.1): simulator\n"
         "# side, the lens of its simulated repeats. Navigation never reads it.\n";
  const VignettingOptions& v = record.vignetting;
  out << "vignetting:\n  enabled: " << flag(v.enabled) << "\n  strength: " << exact(v.strength)
      << "\n  rim_field_angle: " << exact(v.rim_field_angle) << "  # rad\n";
  const SensorNoiseOptions& n = record.sensor_noise;
  out << "sensor_noise:\n  enabled: " << flag(n.enabled) << "\n  read_sigma: " << exact(n.read_sigma)
      << "  # gray levels\n  conversion_gain: " << exact(n.conversion_gain) << "  # e-/gray level\n";
  const AutoExposureOptions& a = record.auto_exposure;
  out << "auto_exposure:\n  enabled: " << flag(a.enabled) << "\n  target: " << exact(a.target)
      << "  # gray levels\n  time_constant: " << exact(a.time_constant) << "  # s\n  min_gain: " << exact(a.min_gain)
      << "\n  max_gain: " << exact(a.max_gain) << "\n";
  out << "noise_sigma: " << exact(record.noise_sigma) << "  # gray levels\n";
  if (!out) throw InputError(path, "", "write error");
}

namespace {

/// A number field of an options struct, by its key in the file.
template <class Options>
using NumberField = std::pair<const char*, double Options::*>;

/// Block `block` of the record: a map of `enabled` and the numbers `fields`, all
/// required. A value its options' validate() rejects is blamed on the field that
/// is rejected alone (the others at their defaults); when none is (a relation
/// between fields, e.g. max_gain < min_gain), on the block.
template <class Options>
Options readBlock(const yamlio::YamlFile& f, const YAML::Node& top, const char* block,
                  std::initializer_list<NumberField<Options>> fields) {
  using yamlio::fieldName;
  const YAML::Node map = f.require(top, block, "");
  f.expectMap(map, block);
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool known = key == "enabled";
    std::string list = "enabled";
    for (const NumberField<Options>& fd : fields) {
      known = known || key == fd.first;
      list += std::string(", ") + fd.first;
    }
    if (!known) f.fail(kv.first, fieldName(block, key), "unknown field '" + key + "' (expected one of: " + list + ")");
  }
  Options o;
  o.enabled = f.boolean(f.require(map, "enabled", block), fieldName(block, "enabled"));
  std::vector<YAML::Node> nodes;
  for (const NumberField<Options>& fd : fields) {
    nodes.push_back(f.require(map, fd.first, block));
    o.*(fd.second) = f.number(nodes.back(), fieldName(block, fd.first));
  }
  try {
    o.validate();
  } catch (const InputError& all) {
    std::size_t i = 0;
    for (const NumberField<Options>& fd : fields) {
      Options alone;
      alone.*(fd.second) = o.*(fd.second);
      try {
        alone.validate();
      } catch (const InputError& e) {
        f.fail(nodes[i], fieldName(block, fd.first),
               "out of range, got " + formatValue(o.*(fd.second)) + " (" + e.what() + ")");
      }
      ++i;
    }
    f.fail(map, block, std::string("inconsistent values (") + all.what() + ")");
  }
  return o;
}

}  // namespace

TeachSensorRecord loadTeachSensorRecord(const std::string& path) {
  const yamlio::YamlFile f(path);
  const YAML::Node& top = f.topLevelMap();
  f.checkKeys(top, {"vignetting", "sensor_noise", "auto_exposure", "noise_sigma"}, "");
  TeachSensorRecord r;
  r.vignetting = readBlock<VignettingOptions>(
      f, top, "vignetting",
      {{"strength", &VignettingOptions::strength}, {"rim_field_angle", &VignettingOptions::rim_field_angle}});
  r.sensor_noise = readBlock<SensorNoiseOptions>(
      f, top, "sensor_noise",
      {{"read_sigma", &SensorNoiseOptions::read_sigma}, {"conversion_gain", &SensorNoiseOptions::conversion_gain}});
  r.auto_exposure = readBlock<AutoExposureOptions>(f, top, "auto_exposure",
                                                   {{"target", &AutoExposureOptions::target},
                                                    {"time_constant", &AutoExposureOptions::time_constant},
                                                    {"min_gain", &AutoExposureOptions::min_gain},
                                                    {"max_gain", &AutoExposureOptions::max_gain}});
  const YAML::Node n = f.require(top, "noise_sigma", "");
  r.noise_sigma = f.number(n, "noise_sigma");
  if (!(r.noise_sigma >= 0.0)) f.fail(n, "noise_sigma", "must be >= 0, got " + formatValue(r.noise_sigma));
  return r;
}

}  // namespace vmnav
