#include "vmnav/sim/sim_image_source.h"

namespace vmnav {

SimImageSource::SimImageSource(Simulator& sim, double duration) : sim_(sim), duration_(duration) {}

std::optional<Frame> SimImageSource::next() {
  const double period = 1.0 / sim_.options().camera_rate;
  if (duration_ > 0 && sim_.time() + period > duration_ + 1e-9) return std::nullopt;
  sim_.advance(period);
  Frame f;
  f.index = index_++;
  f.timestamp = sim_.time();
  f.image = sim_.renderGray();
  return f;
}

void SimDrive::send(const VelocityCommand& command) { sim_.setCommand(command); }

Odometry SimDrive::odometry() const { return sim_.odometry(); }

}  // namespace vmnav
