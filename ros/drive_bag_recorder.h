#pragma once
/// @file
/// Recording a teach drive to bags, one per path, as a robot would record its
/// run: each frame's image, the wheel odometry fed with it, the camera_info, and
/// the true pose on a separate topic for evaluation. Fed frame by frame (e.g.
/// by SimTeachConfig::on_frame). The header holds nothing of ROS.

#include <memory>
#include <string>
#include <vector>

#include "bag_run_writer.h"
#include "vmnav/camera/central_camera.h"
#include "vmnav/robot/drive.h"
#include "vmnav/robot/image_source.h"

namespace vmnav {

/// Writes path `names[i]` to `<dir>/<names[i]>.bag` (BagRunWriter, topics
/// `topics`). Every message of a frame is stamped with the frame's time plus
/// kTimeOffset: the odometry sample carries the image's stamp, so that a teach
/// from the bag gives each image exactly the odometry this drive fed with it.
/// The camera_info (perspective cameras only) is written once per bag, with the
/// first image. A bag is complete on disk once the next path starts or
/// finish() returns; one left unfinished is removed.
class DriveBagRecorder {
 public:
  /// Added to each frame's time for its stamps (s): a zero stamp reads as unset in ROS.
  static constexpr double kTimeOffset = 1.0;

  /// Records into directory `dir` (created), the paths `names` in order, seen by `camera`.
  DriveBagRecorder(const std::string& dir, std::vector<std::string> names, const CentralCamera& camera,
                   const BagRunTopics& topics = {});
  ~DriveBagRecorder();
  DriveBagRecorder(const DriveBagRecorder&) = delete;
  DriveBagRecorder& operator=(const DriveBagRecorder&) = delete;

  /// One frame of path `path` (an index into `names`, not decreasing), the
  /// odometry fed with it and the true pose `wPr` then (m, m, rad).
  void add(std::size_t path, const Frame& frame, const Odometry& odometry, const PlanarPose& wPr);
  /// Closes the last bag.
  void finish();
  /// The bag file of every path, in order.
  std::vector<std::string> files() const;

 private:
  std::string dir_;
  std::vector<std::string> names_;
  CentralCamera camera_;
  BagRunTopics topics_;
  std::size_t current_ = 0;
  std::unique_ptr<BagRunWriter> writer_;
};

}  // namespace vmnav
