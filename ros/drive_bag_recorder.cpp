#include "drive_bag_recorder.h"

#include <filesystem>

#include "vmnav/core/error.h"

namespace vmnav {

DriveBagRecorder::DriveBagRecorder(const std::string& dir, std::vector<std::string> names,
                                   const CentralCamera& camera, const BagRunTopics& topics)
    : dir_(dir), names_(std::move(names)), camera_(camera), topics_(topics) {
  topics_.validate();
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, "", "cannot create the bag directory: " + ec.message());
}

DriveBagRecorder::~DriveBagRecorder() = default;

std::vector<std::string> DriveBagRecorder::files() const {
  std::vector<std::string> f;
  for (const std::string& n : names_) f.push_back((std::filesystem::path(dir_) / (n + ".bag")).string());
  return f;
}

void DriveBagRecorder::add(std::size_t path, const Frame& frame, const Odometry& odometry, const PlanarPose& wPr) {
  if (path >= names_.size() || (writer_ && path < current_))
    throw InputError(dir_, "", "frame of path " + std::to_string(path) + " out of order");
  if (!writer_ || path != current_) {
    if (writer_) writer_->close();
    current_ = path;
    writer_ = std::make_unique<BagRunWriter>(files()[path], topics_);
    writer_->writeCameraInfo(frame.timestamp + kTimeOffset, camera_);
  }
  const double t = frame.timestamp + kTimeOffset;
  if (!frame.image.empty()) writer_->writeImage(t, frame.image);
  writer_->writeOdometry({t, odometry.oPr});
  writer_->writeTruth(t, wPr);
}

void DriveBagRecorder::finish() {
  if (writer_) writer_->close();
  writer_.reset();
}

}  // namespace vmnav
