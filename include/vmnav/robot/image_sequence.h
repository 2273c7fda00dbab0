#pragma once
/// @file
/// A recorded image sequence read from a directory, as an ImageSource.

#include <string>
#include <vector>

#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"

namespace vmnav {

/// Options of ImageSequenceSource.
struct ImageSequenceOptions {
  double rate = 30.0;     ///< frame rate used for timestamps when the directory has no times.txt (Hz)
  int expected_width = 0;   ///< when > 0, every image must have this width (px)
  int expected_height = 0;  ///< when > 0, every image must have this height (px)
};

/// Reads the images of a directory (png, pgm, ppm, jpg, jpeg, bmp, tif) in name
/// order, converted to 8-bit gray. Timestamps come from `times.txt` in the
/// directory (one number per line, seconds) when present, else index / rate.
/// The file list is validated at construction (throws InputError); an image that
/// cannot be decoded or has the wrong size throws InputError naming it when read.
class ImageSequenceSource : public ImageSource {
 public:
  /// Lists the images of `dir` (throws InputError on a missing or empty directory).
  explicit ImageSequenceSource(const std::string& dir, const ImageSequenceOptions& options = {});
  std::optional<Frame> next() override;
  /// The image files, in order.
  const std::vector<std::string>& files() const { return files_; }
  /// Reads image `i` (8-bit gray), with the same checks as next().
  cv::Mat read(std::size_t i) const;

 private:
  std::string dir_;
  ImageSequenceOptions options_;
  std::vector<std::string> files_;
  std::vector<double> times_;
  std::size_t pos_ = 0;
};

/// A Drive for offline replays: records the commands, odometry stays at zero.
class RecordingDrive : public Drive {
 public:
  void send(const VelocityCommand& command) override { commands_.push_back(command); }
  Odometry odometry() const override { return {}; }
  /// Every command sent, in order.
  const std::vector<VelocityCommand>& commands() const { return commands_; }

 private:
  std::vector<VelocityCommand> commands_;
};

}  // namespace vmnav
