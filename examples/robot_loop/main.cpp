// A minimal real-robot loop: frames from cv::VideoCapture (a camera index or a
// video file), commands to a callback that would drive the motors.
//   robot_loop SOURCE MEMORY [GOAL_KEY_ID]
// SOURCE is a camera index ("0") or a video file; MEMORY a directory written by
// vmnav-teach. The goal defaults to the last key image.
//
// Safe stop: whatever ends the loop (end of stream, an exception, the navigator
// finishing), the last command sent is V = 0, omega = 0.
// Exit codes: 0 goal reached, 1 mission failed, 2 bad input or error.
#include <chrono>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vmnav/robot/drive.h"
#include "vmnav/core/error.h"
#include "vmnav/robot/image_source.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/navigate/navigator.h"

namespace {

/// Frames from cv::VideoCapture, converted to 8-bit gray. A live camera is
/// timestamped with a steady clock, a video file with its frame times (s since
/// the first frame), so a file replays at its recorded rate however fast it runs.
class VideoCaptureSource : public vmnav::ImageSource {
 public:
  VideoCaptureSource(const std::string& source, int width, int height) : width_(width), height_(height) {
    const bool is_index = !source.empty() && source.find_first_not_of("0123456789") == std::string::npos;
    live_ = is_index;
    if (is_index ? !capture_.open(std::stoi(source)) : !capture_.open(source))
      throw vmnav::InputError(source, "", "cannot open camera or video");
  }

  std::optional<vmnav::Frame> next() override {
    cv::Mat bgr;
    if (!capture_.read(bgr) || bgr.empty()) return std::nullopt;
    vmnav::Frame frame;
    frame.index = index_++;
    if (live_) {
      const auto now = std::chrono::steady_clock::now();
      if (frame.index == 0) t0_ = now;
      frame.timestamp = std::chrono::duration<double>(now - t0_).count();
    } else {
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      frame.timestamp = frame.index / (fps > 0 ? fps : 30.0);
    }
    if (bgr.channels() == 1) frame.image = bgr; else cv::cvtColor(bgr, frame.image, cv::COLOR_BGR2GRAY);
    if (frame.image.cols != width_ || frame.image.rows != height_)
      throw vmnav::InputError("", "", "frame is " + std::to_string(frame.image.cols) + "x" +
                                          std::to_string(frame.image.rows) + ", the memory's camera " +
                                          std::to_string(width_) + "x" + std::to_string(height_));
    return frame;
  }

 private:
  cv::VideoCapture capture_;
  int width_;
  int height_;
  bool live_ = false;
  int index_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

/// A Drive that hands every command to a user callback. Replace odometry() with
/// the robot's wheel odometry when it has one (the navigator uses it only for
/// timing and the bearing baseline).
class CallbackDrive : public vmnav::Drive {
 public:
  using Callback = std::function<void(double v, double omega)>;
  explicit CallbackDrive(Callback callback) : callback_(std::move(callback)) {}
  void send(const vmnav::VelocityCommand& command) override { callback_(command.v, command.omega); }
  vmnav::Odometry odometry() const override { return {}; }

 private:
  Callback callback_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: " << argv[0] << " SOURCE MEMORY [GOAL_KEY_ID]\n";
    return 2;
  }
  // The robot's motor interface: here, print the command.
  CallbackDrive drive([](double v, double omega) { std::cout << "cmd " << v << ' ' << omega << '\n'; });
  int rc = 2;
  try {
    const vmnav::VisualMemory memory = vmnav::loadMemory(argv[2]);
    if (memory.empty()) throw vmnav::InputError(argv[2], "", "the memory has no key image");
    VideoCaptureSource source(argv[1], memory.rig.camera.width(), memory.rig.camera.height());
    vmnav::Navigator navigator(memory, memory.rig);
    navigator.setGoal(argc == 4 ? std::atoi(argv[3]) : memory.keyImages().back().id);

    vmnav::StopReason reason = vmnav::StopReason::kEndOfStream;
    while (true) {
      std::optional<vmnav::Frame> frame = source.next();
      if (!frame) break;  // end of stream
      const vmnav::NavigationStepReport report = navigator.step(*frame, drive.odometry());
      drive.send(report.command);
      if (navigator.finished()) {
        reason = navigator.stopReason();
        break;
      }
    }
    std::cerr << "robot_loop: stop: " << vmnav::toString(reason) << '\n';
    rc = reason == vmnav::StopReason::kGoalReached ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "robot_loop: " << e.what() << '\n';
    rc = 2;
  }
  drive.send({});  // safe stop: V = 0, omega = 0
  return rc;
}
