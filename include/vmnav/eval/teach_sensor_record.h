#pragma once
/// @file
/// The camera sensor model a simulated teach rendered with (docs/design.md
/// §7.1), kept in the teach's ground-truth directory as `sensor.yaml`. It is
/// simulator-side data: the lens is a property of the camera, the same when the
/// robot teaches and when it repeats, so a simulated repeat (vmnav-trials) takes
/// its vignetting from here. Navigation never reads it.

#include <string>

#include "vmnav/sim/image_effects.h"

namespace vmnav {

/// What the teach's camera sensor was: the three parts of ImageEffects' sensor
/// model (each with its `enabled` flag) and the constant noise.
struct TeachSensorRecord {
  VignettingOptions vignetting;       ///< the lens (enabled: the teach's images were vignetted)
  SensorNoiseOptions sensor_noise;    ///< the shot and read noise of the teach
  AutoExposureOptions auto_exposure;  ///< the auto-exposure of the teach
  double noise_sigma = 0.0;           ///< the constant Gaussian noise std (gray levels), >= 0

  /// The record of a teach rendered with `effects`.
  static TeachSensorRecord of(const ImageEffects& effects);
  /// Throws InputError naming every bad field and value (the nested options'
  /// own validate() messages under their field names).
  void validate() const;
};

/// The record's file name inside a ground-truth directory: "sensor.yaml".
extern const char* const kTeachSensorFile;

/// Writes `record` to `path` (YAML, every field, each number with the digits
/// that read back exactly). Throws InputError when the record is
/// invalid or the file cannot be written.
void saveTeachSensorRecord(const TeachSensorRecord& record, const std::string& path);

/// Reads what saveTeachSensorRecord() wrote. Every field is required; an
/// unknown field, a wrong type, a non-finite number or a value the options do
/// not accept throws InputError naming the file, the field
/// (`vignetting.strength`, ...) and the value.
TeachSensorRecord loadTeachSensorRecord(const std::string& path);

}  // namespace vmnav
