#include "vmnav/sim/keyboard_driver.h"

#include "core/option_errors_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/highgui.hpp>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {
// Key codes of cv::waitKeyEx for the arrow keys (GTK and Qt back-ends).
bool isUp(int k) { return k == 65362 || k == 0x260000 || k == 82; }
bool isDown(int k) { return k == 65364 || k == 0x280000 || k == 84; }
bool isLeft(int k) { return k == 65361 || k == 0x250000 || k == 81; }
bool isRight(int k) { return k == 65363 || k == 0x270000 || k == 83; }
}  // namespace

void KeyboardDriver::Options::validate() const {
  internal::OptionErrors e("KeyboardDriver::Options");
  auto check = [&](const char* n, double v, const char* unit) { e.require(v > 0 && std::isfinite(v), n, v, unit); };
  check("speed_step", speed_step, "> 0 m/s");
  check("max_speed", max_speed, "> 0 m/s");
  check("curvature_step", curvature_step, "> 0 1/m");
  check("max_curvature", max_curvature, "> 0 1/m");
  e.throwIfAny();
}

KeyboardDriver::KeyboardDriver() : KeyboardDriver(Options()) {}

KeyboardDriver::KeyboardDriver(const Options& options) : options_(options) { options_.validate(); }

KeyboardDriver::~KeyboardDriver() {
  if (window_open_) cv::destroyWindow(options_.window);
}

bool KeyboardDriver::available() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

void KeyboardDriver::applyKey(int key) {
  if (key < 0) return;
  if (isUp(key)) speed_ = std::min(options_.max_speed, speed_ + options_.speed_step);
  else if (isDown(key)) speed_ = std::max(0.0, speed_ - options_.speed_step);
  else if (isLeft(key)) curvature_ = std::min(options_.max_curvature, curvature_ + options_.curvature_step);
  else if (isRight(key)) curvature_ = std::max(-options_.max_curvature, curvature_ - options_.curvature_step);
  else if ((key & 0xFF) == ' ') speed_ = curvature_ = 0.0;
  else if ((key & 0xFF) == 'q' || (key & 0xFF) == 27) {
    quit_ = true;
    speed_ = curvature_ = 0.0;
  }
}

VelocityCommand KeyboardDriver::command() const { return {speed_, speed_ * curvature_}; }

VelocityCommand KeyboardDriver::update(const cv::Mat& image, int wait_ms) {
  if (!image.empty()) {
    cv::imshow(options_.window, image);
    window_open_ = true;
  }
  applyKey(cv::waitKeyEx(std::max(1, wait_ms)));
  return command();
}

}  // namespace vmnav
