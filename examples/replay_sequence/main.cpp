// Navigates on a recorded image sequence with vmnav::vmnav only and prints the
// commands it would send to the robot.
//   replay_sequence MEMORY IMAGE_DIR [GOAL_KEY_ID]
// MEMORY is a directory written by vmnav-teach; IMAGE_DIR holds the images in
// name order (and optionally times.txt). The goal defaults to the last key image.
// Prints "frame time_s V_mps omega_radps phase target_key" per frame.
// Exit codes: 0 goal reached, 1 mission failed (lost, end of stream...), 2 bad input.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "vmnav/core/error.h"
#include "vmnav/robot/image_sequence.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/navigate/navigator.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: " << argv[0] << " MEMORY IMAGE_DIR [GOAL_KEY_ID]\n";
    return 2;
  }
  try {
    const vmnav::VisualMemory memory = vmnav::loadMemory(argv[1]);
    if (memory.empty()) throw vmnav::InputError(argv[1], "", "the memory has no key image");

    // Images must have the size of the memory's camera.
    vmnav::ImageSequenceOptions sequence_options;
    sequence_options.expected_width = memory.rig.camera.width();
    sequence_options.expected_height = memory.rig.camera.height();
    vmnav::ImageSequenceSource source(argv[2], sequence_options);

    vmnav::Navigator navigator(memory, memory.rig);
    const int goal = argc == 4 ? std::atoi(argv[3]) : memory.keyImages().back().id;
    navigator.setGoal(goal);

    // Offline: the drive records commands; odometry stays at zero.
    vmnav::RecordingDrive drive;
    while (!navigator.finished()) {
      std::optional<vmnav::Frame> frame = source.next();
      if (!frame) break;
      const vmnav::NavigationStepReport report = navigator.step(*frame, drive.odometry());
      drive.send(report.command);
      std::cout << report.frame_index << ' ' << report.timestamp << ' ' << report.command.v << ' '
                << report.command.omega << ' ' << vmnav::toString(report.phase) << ' ' << report.target_key << '\n';
    }
    drive.send({});  // safe stop, whatever happened
    const vmnav::StopReason reason = navigator.finished() ? navigator.stopReason() : vmnav::StopReason::kEndOfStream;
    std::cout << "stop: " << vmnav::toString(reason) << ", " << drive.commands().size() << " commands\n";
    return reason == vmnav::StopReason::kGoalReached ? 0 : 1;
  } catch (const vmnav::InputError& e) {
    std::cerr << "replay_sequence: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "replay_sequence: error: " << e.what() << '\n';
    return 2;
  }
}
