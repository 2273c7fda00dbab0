// vmnav-teach on a recorded robot run (--images, --bag): no simulator, what a
// robot-only build (VMNAV_BUILD_SIM=OFF) runs (docs/design.md §5).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "common/app_util.h"
#include "teach/teach_app.h"
#include "vmnav/camera/pinhole_calibration.h"
#include "vmnav/memory/graph_export.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/robot/odometry_track.h"
#include "vmnav/robot/run_segments.h"
#include "vmnav/robot/tum_odometry.h"

namespace fs = std::filesystem;

namespace vmnav::teach_app {

void saveOutputs(const VisualMemory& memory, const std::string& out) {
  saveMemory(memory, out);
  const std::string dot = out + "_graph.dot";
  writeGraphDot(memory, dot);
  std::string err;
  if (graphvizAvailable() && !renderGraphPng(memory, out + "_graph.png", {}, &err))
    std::cerr << "vmnav-teach: warning: " << err << "\n";
}

namespace {

/// Warns about the frames of `name` outside the odometry's span, or throws when all are.
void checkOdometrySpan(const StreamRecordingStats& st, const std::string& name, const std::string& source,
                       const OdometryTrack& track, const std::string& odometry_source) {
  if (st.outside_odometry == 0) return;
  const std::string span = "the odometry's time span [" + formatValue(track.start()) + ", " +
                           formatValue(track.end()) + "] s of " + odometry_source;
  if (st.outside_odometry == st.frames) throw InputError(source, "", "no image time lies in " + span);
  std::cerr << "vmnav-teach: warning: " << name << ": skipped " << st.outside_odometry << " of " << st.frames
            << " images outside " << span << "\n";
}

/// Builds the memory of the recorded paths and writes it (with the ground truth when given).
int finishOffline(const Args& a, const CameraRig& rig, TeachOptions topt, const std::vector<RecordedPath>& recorded,
                  bool with_odometry, const std::vector<std::vector<Odometry>>& truth = {}) {
  // Without odometry, plane distances take the nominal value and Hypothesis 1 cannot be checked.
  if (!with_odometry) topt.max_curvature = 0.0;
  TeachReport report;
  VisualMemory memory = buildMemory(rig, recorded, topt, &report);
  saveOutputs(memory, a.out);
  std::cout << report.text() << "memory written to " << a.out << "\n";
  if (!truth.empty()) {
    const std::string gt = simulatorCommands()->saveBagTruth(memory, recorded, truth, a.out);
    std::cout << "ground truth (evaluation only): " << gt << "\n";
  }
  return 0;
}

}  // namespace

int teachImages(const Args& a, const CameraRig& rig, const TeachOptions& topt) {
  // One path per sub-directory (in name order), or the directory itself as one path.
  std::vector<std::string> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(a.images, ec))
    if (e.is_directory()) dirs.push_back(e.path().string());
  std::sort(dirs.begin(), dirs.end());
  if (ec) throw InputError(a.images, "", "cannot list directory: " + ec.message());
  if (dirs.empty()) dirs.push_back(a.images);
  std::vector<RecordedPath> recorded;
  ImageSequenceOptions sopt;
  sopt.rate = a.rate;
  sopt.expected_width = rig.camera.width();
  sopt.expected_height = rig.camera.height();
  // The odometry of every image, at its time (times.txt, else index / rate) on the odometry's clock.
  std::optional<OdometryTrack> oTrack;
  if (!a.odometry.empty()) oTrack.emplace(loadTumOdometry(a.odometry), a.odometry);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    ImageSequenceSource source(dirs[i], sopt);
    const std::string name = fs::path(dirs[i]).filename().string();
    app::Progress progress(app::stderrIsTerminal());
    StreamRecordingStats st;
    recorded.push_back(recordStream(source, oTrack ? &*oTrack : nullptr, rig, topt, name, &st, [&](int n, int keys) {
      progress.show(name + ": frame " + std::to_string(n) + "/" + std::to_string(source.files().size()) + ", " +
                    std::to_string(keys) + " key images");
    }));
    progress.done();
    if (oTrack) checkOdometrySpan(st, name, dirs[i], *oTrack, a.odometry);
  }
  return finishOffline(a, rig, topt, recorded, oTrack.has_value());
}

/// One path per bag, as --images with --odometry (docs/design.md §5).
int teachBags(const Args& a, CameraRig rig, const TeachOptions& topt) {
  a.bag.requireSupport();
#ifdef VMNAV_WITH_ROSBAG
  if (!a.path_names.empty() && a.path_names.size() != a.bag.bags.size())
    throw InputError("--path-name", "", "given " + std::to_string(a.path_names.size()) + " times for " +
                                            std::to_string(a.bag.bags.size()) + " bags: give one per bag, or none");
  if (!a.bag.camera_info_topic.empty())
    rig.camera = cameraFromPinhole(readBagCameraInfo(a.bag.bags.front(), a.bag.camera_info_topic),
                                   a.bag.bags.front() + " " + a.bag.camera_info_topic);
  BagRunOptions bopt;
  bopt.image_topic = a.bag.image_topic;
  bopt.odometry_topic = a.bag.odom_topic;
  bopt.expected_width = rig.camera.width();
  bopt.expected_height = rig.camera.height();
  // Every bag, topic and segment checked before any image is read.
  std::vector<std::unique_ptr<BagRun>> runs;
  std::vector<std::string> names;
  std::vector<std::vector<Odometry>> truth;
  if (!a.segments.empty()) {
    if (a.bag.bags.size() != 1)
      throw InputError("--segments", "", "cuts one bag into paths: give one --bag, not " +
                                             std::to_string(a.bag.bags.size()));
    const std::string& b = a.bag.bags.front();
    std::vector<Odometry> poses;
    if (!a.truth_topic.empty()) poses = readBagPoses(b, a.truth_topic, "--truth-topic");
    for (const RunSegment& seg : loadRunSegments(a.segments)) {
      BagRunOptions o = bopt;
      o.segment_start = seg.start;
      o.segment_end = seg.end;
      runs.push_back(std::make_unique<BagRun>(b, o));  // refuses a segment without images
      names.push_back(seg.name);
      if (!a.truth_topic.empty()) truth.push_back(poses);
    }
  } else {
    for (std::size_t i = 0; i < a.bag.bags.size(); ++i) {
      const std::string& b = a.bag.bags[i];
      runs.push_back(std::make_unique<BagRun>(b, bopt));
      names.push_back(a.path_names.empty() ? app::BagArgs::pathName(b) : a.path_names[i]);
      if (!a.truth_topic.empty()) truth.push_back(readBagPoses(b, a.truth_topic, "--truth-topic"));
    }
  }
  std::vector<RecordedPath> recorded;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    BagRun& run = *runs[i];
    const std::string& name = names[i];
    app::Progress progress(app::stderrIsTerminal());
    StreamRecordingStats st;
    const OdometryTrack* track = run.odometry() ? &*run.odometry() : nullptr;
    recorded.push_back(recordStream(run, track, rig, topt, name, &st, [&](int n, int keys) {
      progress.show(name + ": image " + std::to_string(n) + "/" + std::to_string(run.imageCount()) + ", " +
                    std::to_string(keys) + " key images");
    }));
    progress.done();
    if (track) checkOdometrySpan(st, name, run.path(), *track, run.path() + " " + a.bag.odom_topic);
  }
  return finishOffline(a, rig, topt, recorded, !a.bag.odom_topic.empty(), truth);
#else
  (void)rig;
  (void)topt;
  return 2;
#endif
}

}  // namespace vmnav::teach_app
