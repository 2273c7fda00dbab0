#include "vmnav/sim/simulator.h"

#include "core/option_errors_internal.h"

#include <cmath>
#include <deque>
#include <string>

#include <opencv2/imgproc.hpp>

#include "sim/physics_internal.h"
#include "sim/random_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

using sim_internal::kAppearance;
using sim_internal::kDrop;
using sim_internal::kJitter;
using sim_internal::kNoise;
using sim_internal::streamKey;
using sim_internal::uniform01;

double finiteOr0(double v) { return std::isfinite(v) ? v : 0.0; }

/// Standard normal draw from a key (Box-Muller on two uniforms).
double gaussian(std::uint64_t key) {
  const double u1 = std::max(1e-300, uniform01(key)), u2 = uniform01(key ^ 0xA5A5A5A5A5A5A5A5ULL);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

void Simulator::Options::validate() const {
  internal::OptionErrors e("Simulator::Options");
  e.require(physics_step > 0 && physics_step <= 0.01, "physics_step", physics_step, "in (0, 0.01] s");
  e.require(camera_rate > 0 && camera_rate <= 1000 && std::isfinite(camera_rate), "camera_rate", camera_rate,
            "in (0, 1000] Hz");
  // The nested options are checked too, so that every bad field is named at once.
  e.nested("effects", effects);
  e.nested("robot", robot);
  e.nested("renderer", renderer);
  e.throwIfAny();
}

struct Simulator::Impl {
  World world;
  CameraRig rig;
  Options opt;
  std::unique_ptr<sim_internal::RobotPhysics> physics;
  std::unique_ptr<Renderer> renderer;
  long long steps = 0;        // physics steps since reset
  double target_time = 0.0;   // requested time (s)
  VelocityCommand cmd;
  Odometry odo;
  double last_l = 0.0, last_r = 0.0;
  bool collided = false;
  int frames = 0;
  struct Stamped {
    double t;
    vpHomogeneousMatrix wMr;
  };
  std::deque<Stamped> history;  // for motion blur

  double time() const { return steps * opt.physics_step; }

  void updateOdometry() {
    const RobotOptions& r = opt.robot;
    const double l = physics->leftWheelAngle(), rr = physics->rightWheelAngle();
    const double dl = (l - last_l) * r.wheel_radius * (1.0 + r.odometry_radius_error_left);
    const double dr = (rr - last_r) * r.wheel_radius * (1.0 + r.odometry_radius_error_right);
    last_l = l;
    last_r = rr;
    const double ds = 0.5 * (dl + dr);
    const double dyaw = (dr - dl) / (r.axle_track * (1.0 + r.odometry_track_error));
    const double mid = odo.oPr.yaw + 0.5 * dyaw;
    odo.oPr.x += ds * std::cos(mid);
    odo.oPr.y += ds * std::sin(mid);
    odo.oPr.yaw = simWrapAngle(odo.oPr.yaw + dyaw);
    odo.timestamp = time();
  }

  std::vector<RenderBox> occludersAt(double t, const vpHomogeneousMatrix& wMr) const {
    std::vector<RenderBox> boxes;
    const Pose2D p = toPose2D(wMr);
    const vpHomogeneousMatrix wMr_upright = toHomogeneous(p);
    for (const Occluder& o : opt.effects.occluders) {
      if (t < o.t_start || t > o.t_end) continue;
      double a = 1.0;  // 0: out, 1: in
      if (o.slide_time > 0) {
        a = std::min({1.0, (t - o.t_start) / o.slide_time, (o.t_end - t) / o.slide_time});
        a = std::max(0.0, a);
      }
      const Eigen::Vector3d rP = o.rP_out + a * (o.rP_in - o.rP_out);
      RenderBox b;
      b.wMb = wMr_upright * vpHomogeneousMatrix(vpTranslationVector(rP.x(), rP.y(), rP.z()), vpRotationMatrix());
      b.size = o.size;
      b.gray = o.gray;
      boxes.push_back(b);
    }
    return boxes;
  }

  vpHomogeneousMatrix poseAt(double t) const {
    // Latest stored pose not after t (history is at physics-step resolution).
    for (auto it = history.rbegin(); it != history.rend(); ++it)
      if (it->t <= t + 1e-12) return it->wMr;
    return history.empty() ? physics->wMr() : history.front().wMr;
  }

  /// The gray or colour image with blur and occluders, before photometric effects.
  cv::Mat renderScene(bool gray) {
    const double t = time();
    const ImageEffects& e = opt.effects;
    auto one = [&](double ti, const vpHomogeneousMatrix& wMr) {
      const vpHomogeneousMatrix wMc = wMr * rig.rMc;
      const auto boxes = occludersAt(ti, wMr);
      return gray ? renderer->renderGray(wMc, boxes) : renderer->renderBgr(wMc, boxes);
    };
    if (e.exposure_time <= 0 || e.blur_samples <= 1) return one(t, physics->wMr());
    cv::Mat acc;
    for (int i = 0; i < e.blur_samples; ++i) {
      const double ti = t - e.exposure_time * i / (e.blur_samples - 1);
      cv::Mat img = one(ti, poseAt(ti));
      if (acc.empty()) acc = cv::Mat::zeros(img.size(), CV_32FC(img.channels()));
      cv::accumulate(img, acc);
    }
    cv::Mat out;
    acc.convertTo(out, gray ? CV_8UC1 : CV_8UC3, 1.0 / e.blur_samples);
    return out;
  }

  /// Gain, bias and noise for frame `k`, in place, saturating to 8 bits. Without
  /// the sensor model, the Gaussian noise comes from a counter-based generator
  /// (seeded by the seed and the frame number) through an inverse-CDF table: one
  /// pass, ~1 ns per value. With it, exposeFrame() applies vignetting, the
  /// auto-exposure gain (metered on this frame) and shot and read noise.
  void photometric(cv::Mat& img, int k) {
    const ImageEffects& e = opt.effects;
    double g = e.gain;
    if (e.gain_wave_amplitude > 0) g *= 1.0 + e.gain_wave_amplitude * std::sin(2.0 * M_PI * time() / e.gain_wave_period);
    if (e.gain_jitter > 0) g *= std::max(0.0, 1.0 + e.gain_jitter * gaussian(streamKey(opt.seed, k, kJitter)));
    if (e.hasSensorModel()) {
      FrameExposure fx;
      fx.illumination = g;
      fx.bias = e.bias;
      fx.noise_sigma = e.noise_sigma;
      fx.noise = e.sensor_noise;
      fx.vignetting = vignetting;
      if (e.auto_exposure.enabled)
        fx.exposure_gain = auto_exposure.update(time(), meteredLevel(img, vignetting, fov_mask, g));
      exposure_gain = fx.exposure_gain;
      exposeFrame(img, fx, opt.seed, static_cast<std::uint64_t>(k));
      return;
    }
    const bool photometric_change = g != 1.0 || e.bias != 0.0;
    if (e.noise_sigma <= 0) {
      if (photometric_change) img.convertTo(img, img.type(), g, e.bias);
      return;
    }
    const float gain = static_cast<float>(g), bias = static_cast<float>(e.bias) + 0.5f;  // +0.5: rounding
    sim_internal::TableIndexStream stream(streamKey(opt.seed, k, kNoise));
    for (int r = 0; r < img.rows; ++r) {
      std::uint8_t* p = img.ptr<std::uint8_t>(r);
      const int m = img.cols * img.channels();
      for (int i = 0; i < m; ++i) {
        const float v = gain * p[i] + bias + noise_table[stream.next()];
        p[i] = static_cast<std::uint8_t>(v <= 0.f ? 0.f : (v >= 255.f ? 255.f : v));
      }
    }
  }

  std::vector<float> noise_table;  // 4096 quantiles of N(0, noise_sigma^2)
  cv::Mat vignetting;              // CV_32FC1 gain per pixel when vignetting is enabled
  cv::Mat fov_mask;                // the camera's field-of-view mask, for the auto-exposure's metering
  AutoExposure auto_exposure;      // reset with the simulator
  double exposure_gain = 1.0;      // of the last frame rendered

  void buildNoiseTable() {
    noise_table.assign(4096, 0.f);
    double sum2 = 0.0;
    for (int i = 0; i < 4096; ++i) {
      const double z = sim_internal::inverseNormal((i + 0.5) / 4096.0);
      noise_table[i] = static_cast<float>(z);
      sum2 += z * z;
    }
    // Rescale so that the table's standard deviation is exactly sigma.
    const double k = opt.effects.noise_sigma / std::sqrt(sum2 / 4096.0);
    for (auto& v : noise_table) v = static_cast<float>(v * k);
  }
};

Simulator::Simulator(const World& world, const CameraRig& rig) : Simulator(world, rig, Options()) {}

Simulator::Simulator(const World& world, const CameraRig& rig, const Options& options)
    : impl_(std::make_unique<Impl>()) {
  options.validate();
  world.validate();
  Impl& m = *impl_;
  m.world = world;
  m.rig = rig;
  m.opt = options;
  RendererOptions ro = options.renderer;
  ro.surface_gain_sigma = options.effects.surface_gain_sigma;
  ro.appearance_seed = streamKey(options.seed, 0, kAppearance);
  m.renderer = std::make_unique<Renderer>(world, rig.camera, ro);
  m.physics = std::make_unique<sim_internal::RobotPhysics>(world, options.robot, options.physics_step);
  m.buildNoiseTable();
  if (options.effects.vignetting.enabled) m.vignetting = vignettingGain(rig.camera, options.effects.vignetting);
  if (options.effects.auto_exposure.enabled) m.fov_mask = rig.camera.fieldOfViewMask();
  m.auto_exposure = AutoExposure(options.effects.auto_exposure);
  reset(world.spawn);
}

Simulator::~Simulator() = default;

void Simulator::reset(const Pose2D& wPr) {
  Impl& m = *impl_;
  m.physics->reset(wPr);
  m.steps = 0;
  m.target_time = 0.0;
  m.cmd = VelocityCommand{};
  m.odo = Odometry{};
  m.last_l = m.last_r = 0.0;
  m.collided = false;
  m.frames = 0;
  m.auto_exposure.reset();
  m.exposure_gain = 1.0;
  m.history.clear();
  m.physics->setWheelSpeeds(0, 0);
}

void Simulator::setCommand(const VelocityCommand& command) {
  Impl& m = *impl_;
  const RobotOptions& r = m.opt.robot;
  m.cmd.v = std::clamp(finiteOr0(command.v), -r.max_speed, r.max_speed);
  m.cmd.omega = std::clamp(finiteOr0(command.omega), -r.max_omega, r.max_omega);
  const double half = 0.5 * r.axle_track;
  m.physics->setWheelSpeeds((m.cmd.v - m.cmd.omega * half) / r.wheel_radius,
                            (m.cmd.v + m.cmd.omega * half) / r.wheel_radius);
}

VelocityCommand Simulator::command() const { return impl_->cmd; }

void Simulator::advance(double dt) {
  Impl& m = *impl_;
  if (!(dt > 0) || !std::isfinite(dt)) return;
  m.target_time += dt;
  const long long target = static_cast<long long>(std::floor(m.target_time / m.opt.physics_step + 1e-6));
  const bool blur = m.opt.effects.exposure_time > 0 && m.opt.effects.blur_samples > 1;
  while (m.steps < target) {
    m.physics->step();
    ++m.steps;
    m.updateOdometry();
    m.collided = m.collided || m.physics->touchedObstacle();
    if (blur) {
      m.history.push_back({m.time(), m.physics->wMr()});
      while (!m.history.empty() && m.history.front().t < m.time() - m.opt.effects.exposure_time - 0.01)
        m.history.pop_front();
    }
  }
}

double Simulator::time() const { return impl_->time(); }

cv::Mat Simulator::renderGray() {
  Impl& m = *impl_;
  const int k = m.frames++;
  if (m.opt.effects.drop_probability > 0 &&
      uniform01(streamKey(m.opt.seed, k, kDrop)) < m.opt.effects.drop_probability)
    return cv::Mat();
  cv::Mat gray = m.renderScene(true);
  m.photometric(gray, k);
  return gray;
}

cv::Mat Simulator::renderRgb() {
  Impl& m = *impl_;
  const int k = m.frames++;
  cv::Mat bgr = m.renderScene(false);
  m.photometric(bgr, k);
  return bgr;
}

int Simulator::frameCount() const { return impl_->frames; }
double Simulator::exposureGain() const { return impl_->exposure_gain; }
vpHomogeneousMatrix Simulator::wMr() const { return impl_->physics->wMr(); }
vpHomogeneousMatrix Simulator::wMc() const { return impl_->physics->wMr() * impl_->rig.rMc; }
Pose2D Simulator::groundTruthPose() const { return toPose2D(impl_->physics->wMr()); }
Odometry Simulator::odometry() const { return impl_->odo; }
bool Simulator::collided() const { return impl_->collided; }
double Simulator::groundTruthSpeed() const { return impl_->physics->forwardSpeed(); }
const World& Simulator::world() const { return impl_->world; }
const CameraRig& Simulator::rig() const { return impl_->rig; }
const Simulator::Options& Simulator::options() const { return impl_->opt; }
Renderer& Simulator::renderer() { return *impl_->renderer; }

}  // namespace vmnav
