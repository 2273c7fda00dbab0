// vmnav-sim-view: renders one camera view of a simulated world to an image file.
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/world_option.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/sim/keyboard_driver.h"
#include "vmnav/sim/sim_image_source.h"
#include "vmnav/sim/simulator.h"
#include "vmnav/sim/world.h"

namespace {

/// Parses "x,y,yaw_deg".
vmnav::Pose2D parsePose(const std::string& text) {
  std::stringstream ss(text);
  double v[3];
  char c1 = 0, c2 = 0;
  if (!(ss >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !ss.eof() ||
      !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw vmnav::InputError("--pose", "", "expected x,y,yaw_deg (m, m, deg), got '" + text + "'");
  return {v[0], v[1], v[2] * M_PI / 180.0};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Renders one camera view of a vmnav simulated world."};
  vmnav::app::WorldArgs world_arg;
  std::string camera_file = "perspective", pose_text, out = "view.png", sensor = "ideal";
  std::uint64_t seed = 1;
  bool color = false, effects = false, interactive = false;
  world_arg.add(app);
  world_arg.addChange(app);
  app.add_option("--camera", camera_file, "camera file or preset (perspective, catadioptric)")->capture_default_str();
  app.add_option("--pose", pose_text, "robot pose x,y,yaw_deg (m, m, deg); default: the world's spawn pose");
  app.add_option("--out", out, "output image (PNG)")->capture_default_str();
  app.add_option("--seed", seed, "seed of the image effects")->capture_default_str();
  app.add_flag("--color", color, "write the colour image instead of the 8-bit gray one");
  app.add_flag("--noise", effects, "add the default sensor noise (2 gray levels)");
  app.add_option("--sensor", sensor,
                 "camera sensor: ideal or realistic (vignetting, shot and read noise, auto-exposure converged on "
                 "the view; docs/design.md §7.1)")
      ->capture_default_str();
  app.add_flag("--interactive", interactive,
               "drive with the arrow keys in a window (needs a display); q quits and writes the last view");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the message
    return code == 0 ? 0 : 2;
  }
  try {
    const vmnav::World world = world_arg.load();
    const vmnav::CameraRig rig = vmnav::loadCameraRig(camera_file);
    vmnav::Simulator::Options options;
    options.seed = seed;
    if (effects) options.effects.noise_sigma = 2.0;
    options.effects.setSensorModel(vmnav::parseSensorModel(sensor, "--sensor"));
    vmnav::Simulator sim(world, rig, options);
    sim.reset(pose_text.empty() ? world.spawn : parsePose(pose_text));
    if (interactive) {
      if (!vmnav::KeyboardDriver::available())
        throw vmnav::InputError("--interactive", "", "no display (DISPLAY is not set)");
      vmnav::SimImageSource source(sim);
      vmnav::SimDrive drive(sim);
      vmnav::KeyboardDriver keyboard;
      while (!keyboard.quit()) {
        const auto frame = source.next();
        if (!frame) break;
        drive.send(keyboard.update(frame->image, 15));
      }
      const vmnav::Pose2D p = sim.groundTruthPose();
      std::cout << "final pose " << p.x << "," << p.y << "," << p.yaw * 180 / M_PI << "\n";
    }
    const cv::Mat image = color ? sim.renderRgb() : sim.renderGray();
    if (!cv::imwrite(out, image)) throw vmnav::InputError(out, "--out", "cannot write the image");
    std::cout << out << "\n";
    if (options.effects.auto_exposure.enabled) std::cerr << "exposure gain " << sim.exposureGain() << "\n";
    return 0;
  } catch (const vmnav::InputError& e) {
    std::cerr << "vmnav-sim-view: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vmnav-sim-view: " << e.what() << "\n";
    return 1;
  }
}
