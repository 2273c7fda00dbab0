// The camera's sensor model (docs/design.md §7.1): vignetting from the camera
// model, shot and read noise with the stated variance, auto-exposure with its
// time constant and gain range, determinism, and bad options rejected by name.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "vmnav/core/error.h"
#include "vmnav/sim/image_effects.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

/// Sample mean and (unbiased) variance of the pixels of `img` in `roi`.
void meanVariance(const cv::Mat& img, const cv::Rect& roi, double& mean, double& var) {
  double s = 0, s2 = 0;
  const cv::Mat r = img(roi);
  for (int y = 0; y < r.rows; ++y)
    for (int x = 0; x < r.cols; ++x) {
      const double v = r.at<std::uint8_t>(y, x);
      s += v;
      s2 += v * v;
    }
  const double n = static_cast<double>(roi.area());
  mean = s / n;
  var = (s2 - s * s / n) / (n - 1);
}

/// Expects the InputError of `f` to name `text` (a field and its value).
template <class F>
void expectRejected(F f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

/// A catadioptric camera with its principal point on a pixel centre (320, 320)
/// and the preset's mirror: rim (30 deg above the horizon) 300 px from the centre.
CentralCamera centredCatadioptric() {
  CentralCameraParameters p;
  p.width = p.height = 641;
  p.xi = 1.0;
  p.gx = p.gy = 173.20508075688772;
  p.u0 = p.v0 = 320.0;
  p.has_elevation_limits = true;
  p.min_elevation = -55.0 * M_PI / 180;
  p.max_elevation = 30.0 * M_PI / 180;
  return CentralCamera(p);
}

TEST(Vignetting, OneAtThePrincipalPointAndDecreasingRadially) {
  VignettingOptions o;  // strength 0.6
  // Perspective: principal point on a pixel centre.
  const CentralCamera pin = CentralCamera::pinhole(641, 481, 421.5);
  const cv::Mat g = vignettingGain(pin, o);
  ASSERT_EQ(g.type(), CV_32FC1);
  ASSERT_EQ(g.size(), cv::Size(641, 481));
  EXPECT_EQ(g.at<float>(240, 320), 1.0f);
  double lo = 1.0, hi = 0.0;
  cv::minMaxLoc(g, &lo, &hi);
  EXPECT_LE(hi, 1.0);
  // Along eight directions from the centre, never increasing, and lower at the end.
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (!dx && !dy) continue;
      float prev = 1.0f;
      for (int k = 1; k <= 240; ++k) {
        const float v = g.at<float>(240 + dy * k, 320 + dx * k);
        EXPECT_LE(v, prev) << dx << "," << dy << " step " << k;
        prev = v;
      }
      EXPECT_LT(prev, 0.95f) << dx << "," << dy;
    }
  // The corner: 1 - 0.6 (1 - cos^4 theta), tan theta = |m|.
  const double r2 = (320.0 * 320.0 + 240.0 * 240.0) / (421.5 * 421.5);
  EXPECT_NEAR(g.at<float>(0, 0), 1.0 - 0.6 * (1.0 - 1.0 / ((1 + r2) * (1 + r2))), 1e-6);
  // The perspective preset's corner, as documented (0.57).
  const cv::Mat gp = vignettingGain(CentralCamera::pinhole(640, 480, 421.5), o);
  EXPECT_NEAR(gp.at<float>(0, 0), 0.566, 0.002);
  // Full strength is the natural cos^4; zero strength is no vignetting.
  o.strength = 1.0;
  EXPECT_NEAR(vignettingGain(pin, o).at<float>(0, 0), 1.0 / ((1 + r2) * (1 + r2)), 1e-6);
  o.strength = 0.0;
  cv::minMaxLoc(vignettingGain(pin, o), &lo, &hi);
  EXPECT_EQ(lo, 1.0);
  EXPECT_EQ(hi, 1.0);

  // Catadioptric: 1 at the centre, cos^4(rim_field_angle) at full strength on the rim.
  o = VignettingOptions();
  const cv::Mat gc = vignettingGain(centredCatadioptric(), o);
  EXPECT_EQ(gc.at<float>(320, 320), 1.0f);
  const double rim = 1.0 - 0.6 * (1.0 - std::pow(std::cos(M_PI / 6), 4));  // 0.74
  EXPECT_NEAR(gc.at<float>(320, 620), rim, 2e-3);
  EXPECT_NEAR(gc.at<float>(20, 320), rim, 2e-3);
  float prev = 1.0f;
  for (int k = 1; k <= 320; ++k) {
    const float v = gc.at<float>(320, 320 + k);
    EXPECT_LE(v, prev) << k;
    prev = v;
  }
}

TEST(SensorNoise, ShotNoiseVarianceGrowsWithTheSignalAsStated) {
  // A flat image of two levels: 40 on the left half, 160 on the right.
  cv::Mat img(400, 400, CV_8UC1, cv::Scalar(40));
  img(cv::Rect(200, 0, 200, 400)).setTo(160);
  FrameExposure e;
  e.noise.enabled = true;
  e.noise.read_sigma = 1.0;
  e.noise.conversion_gain = 8.0;
  exposeFrame(img, e, 11, 0);
  const double n = 200.0 * 400.0;
  for (int level : {40, 160}) {
    SCOPED_TRACE("level " + std::to_string(level));
    double mean = 0, var = 0;
    meanVariance(img, cv::Rect(level == 40 ? 0 : 200, 0, 200, 400), mean, var);
    // read_sigma^2 + S / conversion_gain, plus 1/12 for the rounding to integers.
    const double expected = 1.0 + level / 8.0;
    const double sd_var = expected * std::sqrt(2.0 / (n - 1));  // std of a sample variance
    EXPECT_NEAR(var, expected + 1.0 / 12, 5 * sd_var + 0.02);
    EXPECT_NEAR(mean, level, 5 * std::sqrt(expected / n) + 0.01);
  }
  // Twice the exposure gain on level 40 gives level 80 with the variance
  // 1 + 2 * 80 / 8 = 21: noisier than level 80 at unit gain (1 + 80 / 8 = 11).
  cv::Mat dim(400, 200, CV_8UC1, cv::Scalar(40)), lit(400, 200, CV_8UC1, cv::Scalar(80));
  FrameExposure amplified = e;
  amplified.exposure_gain = 2.0;
  exposeFrame(dim, amplified, 12, 0);
  exposeFrame(lit, e, 12, 0);
  double m_dim = 0, v_dim = 0, m_lit = 0, v_lit = 0;
  meanVariance(dim, cv::Rect(0, 0, 200, 400), m_dim, v_dim);
  meanVariance(lit, cv::Rect(0, 0, 200, 400), m_lit, v_lit);
  EXPECT_NEAR(m_dim, 80.0, 0.1);
  EXPECT_NEAR(m_lit, 80.0, 0.1);
  EXPECT_NEAR(v_dim, 21.0 + 1.0 / 12, 5 * 21.0 * std::sqrt(2.0 / (n - 1)) + 0.02);
  EXPECT_NEAR(v_lit, 11.0 + 1.0 / 12, 5 * 11.0 * std::sqrt(2.0 / (n - 1)) + 0.02);
}

TEST(SensorNoise, ReadNoiseOnABlackImage) {
  // No signal: no shot noise, only the read noise; a black level of 20 keeps the
  // noise off the clipping at 0.
  cv::Mat img(400, 400, CV_8UC1, cv::Scalar(0));
  FrameExposure e;
  e.noise.enabled = true;
  e.noise.read_sigma = 3.0;
  e.noise.conversion_gain = 4.0;
  e.bias = 20.0;
  exposeFrame(img, e, 5, 3);
  const double n = 400.0 * 400.0;
  double mean = 0, var = 0;
  meanVariance(img, cv::Rect(0, 0, 400, 400), mean, var);
  EXPECT_NEAR(mean, 20.0, 5 * 3.0 / std::sqrt(n) + 0.01);
  EXPECT_NEAR(var, 9.0 + 1.0 / 12, 5 * 9.0 * std::sqrt(2.0 / (n - 1)) + 0.02);
  // Without the black level, the noise is clipped at 0 (8-bit output).
  cv::Mat clipped(400, 400, CV_8UC1, cv::Scalar(0));
  e.bias = 0.0;
  exposeFrame(clipped, e, 5, 3);
  double lo = 0, hi = 0;
  cv::minMaxLoc(clipped, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_GT(hi, 5.0);
}

TEST(SensorNoise, SameSeedAndFrameSamePixels) {
  cv::Mat base(120, 160, CV_8UC1);
  for (int y = 0; y < base.rows; ++y)
    for (int x = 0; x < base.cols; ++x) base.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x * 7 + y * 3) % 256);
  FrameExposure e;
  e.noise.enabled = true;
  e.exposure_gain = 1.7;
  e.vignetting = vignettingGain(CentralCamera::pinhole(160, 120, 100.0), VignettingOptions());
  auto run = [&](std::uint64_t seed, std::uint64_t frame) {
    cv::Mat img = base.clone();
    exposeFrame(img, e, seed, frame);
    return img;
  };
  EXPECT_EQ(cv::norm(run(3, 9), run(3, 9), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(run(3, 9), run(4, 9), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(run(3, 9), run(3, 10), cv::NORM_L1), 0.0);
  // Colour images too, every channel.
  cv::Mat bgr;
  cv::Mat channels[] = {base, base, base};
  cv::merge(channels, 3, bgr);
  cv::Mat a = bgr.clone(), b = bgr.clone();
  exposeFrame(a, e, 3, 9);
  exposeFrame(b, e, 3, 9);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(AutoExposure, ConvergedStartThenTheTimeConstant) {
  AutoExposureOptions o;
  o.enabled = true;  // target 110, time constant 0.5 s, gain [0.25, 8]
  const double dt = 1.0 / 30;
  for (const double factor : {0.3, 3.0}) {  // a dim scene (0.3x), a bright one (3x)
    SCOPED_TRACE("scene brightness x" + std::to_string(factor));
    AutoExposure ae(o);
    // The first frame is converged: mean exactly at the target, no transient.
    EXPECT_DOUBLE_EQ(ae.update(0.0, 55.0), 2.0);
    EXPECT_DOUBLE_EQ(ae.update(dt, 55.0), 2.0);
    // The scene changes; the log-error decays as exp(-t / time_constant).
    const double level = 55.0 * factor;
    const double wanted = 110.0 / level;
    double t = dt, gain = 2.0;
    for (int i = 0; i < 15; ++i) {  // 15 frames = 0.5 s = one time constant
      t += dt;
      gain = ae.update(t, level);
      EXPECT_GE(gain, o.min_gain);
      EXPECT_LE(gain, o.max_gain);
    }
    const double remaining = std::log(wanted / gain) / std::log(wanted / 2.0);
    EXPECT_NEAR(remaining, std::exp(-1.0), 1e-9);
    for (int i = 0; i < 60; ++i) gain = ae.update(t += dt, level);  // five time constants in all
    EXPECT_NEAR(gain * level / 110.0, 1.0, std::abs(std::log(factor)) * std::exp(-5.0) * 1.1);
    EXPECT_EQ(ae.gain(), gain);
    // reset(): a converged start again.
    ae.reset();
    EXPECT_DOUBLE_EQ(ae.update(100.0, 220.0), 0.5);
  }
}

TEST(AutoExposure, StaysWithinTheGainRange) {
  AutoExposureOptions o;
  o.enabled = true;
  AutoExposure ae(o);
  EXPECT_DOUBLE_EQ(ae.update(0.0, 1.0), 8.0);      // far too dim: max_gain
  EXPECT_DOUBLE_EQ(ae.update(0.1, 0.0), 8.0);      // black: max_gain
  EXPECT_DOUBLE_EQ(ae.update(0.2, std::nan("")), 8.0);
  double g = 0;
  for (int i = 0; i < 300; ++i) {
    g = ae.update(0.3 + i / 30.0, 5000.0);  // far too bright
    EXPECT_GE(g, 0.25);
    EXPECT_LE(g, 8.0);
  }
  EXPECT_NEAR(g, 0.25, 1e-6);
  // Time running backwards: no time elapsed, the gain holds.
  EXPECT_DOUBLE_EQ(ae.update(0.0, 110.0), g);
  // Disabled: gain 1 whatever the scene.
  AutoExposure off{AutoExposureOptions()};
  EXPECT_EQ(off.update(0.0, 10.0), 1.0);
  // Time constant 0: converged on every frame.
  o.time_constant = 0.0;
  AutoExposure instant(o);
  instant.update(0.0, 110.0);
  EXPECT_DOUBLE_EQ(instant.update(1.0 / 30, 55.0), 2.0);
}

TEST(SensorOptions, BadValuesRejectedWithTheFieldNamed) {
  VignettingOptions v;
  v.strength = -0.1;
  expectRejected([&] { v.validate(); }, "strength = -0.1");
  v.strength = std::nan("");
  expectRejected([&] { v.validate(); }, "strength = nan");
  v.strength = 1.5;
  expectRejected([&] { vignettingGain(CentralCamera::pinhole(64, 48, 50), v); }, "strength = 1.5");
  v = VignettingOptions();
  v.rim_field_angle = 0.0;
  expectRejected([&] { v.validate(); }, "rim_field_angle = 0");

  SensorNoiseOptions n;
  n.read_sigma = -1.0;
  expectRejected([&] { n.validate(); }, "read_sigma = -1");
  n = SensorNoiseOptions();
  n.conversion_gain = 0.0;
  expectRejected([&] { n.validate(); }, "conversion_gain = 0");
  n.conversion_gain = std::nan("");
  expectRejected([&] { n.validate(); }, "conversion_gain = nan");

  AutoExposureOptions a;
  a.target = 0.0;
  expectRejected([&] { a.validate(); }, "target = 0");
  a.target = 300.0;
  expectRejected([&] { AutoExposure x(a); }, "target = 300");
  a = AutoExposureOptions();
  a.time_constant = -0.5;
  expectRejected([&] { a.validate(); }, "time_constant = -0.5");
  a = AutoExposureOptions();
  a.min_gain = 0.0;
  expectRejected([&] { a.validate(); }, "min_gain = 0");
  a = AutoExposureOptions();
  a.max_gain = 0.1;  // below min_gain
  expectRejected([&] { a.validate(); }, "max_gain = 0.1");
  a = AutoExposureOptions();
  a.min_gain = std::nan("");
  expectRejected([&] { a.validate(); }, "min_gain = nan");

  // Inside ImageEffects (and so the Simulator's options), with the member named.
  ImageEffects e;
  e.auto_exposure.time_constant = -1.0;
  e.sensor_noise.read_sigma = std::nan("");
  expectRejected([&] { e.validate(); }, "auto_exposure.time_constant = -1");
  expectRejected([&] { e.validate(); }, "sensor_noise.read_sigma = nan");
  Simulator::Options so;
  so.effects.vignetting.strength = 2.0;
  expectRejected([&] { so.validate(); }, "vignetting.strength = 2");

  FrameExposure f;
  f.exposure_gain = -1.0;
  cv::Mat img(4, 4, CV_8UC1, cv::Scalar(0));
  expectRejected([&] { exposeFrame(img, f, 1, 0); }, "exposure_gain = -1");

  EXPECT_EQ(parseSensorModel("ideal"), SensorModel::kIdeal);
  EXPECT_EQ(parseSensorModel("realistic"), SensorModel::kRealistic);
  expectRejected([&] { parseSensorModel("perfect", "--sensor"); }, "--sensor");
  expectRejected([&] { parseSensorModel("perfect", "--sensor"); }, "perfect");
}

// In the simulator: the realistic sensor on the default world, perspective and
// catadioptric.
struct SimFrames {
  std::vector<cv::Mat> images;
  std::vector<double> gains;
};

SimFrames renderRealistic(const std::string& camera, std::uint64_t seed, double scene_gain, int frames) {
  Simulator::Options o;
  o.seed = seed;
  o.effects.gain = scene_gain;
  o.effects.setSensorModel(SensorModel::kRealistic);
  Simulator sim(loadWorld("default"), loadCameraRig(camera), o);
  SimFrames r;
  for (int i = 0; i < frames; ++i) {
    sim.setCommand({0.2, 0.1});
    sim.advance(1.0 / 30);
    r.images.push_back(sim.renderGray());
    r.gains.push_back(sim.exposureGain());
  }
  return r;
}

TEST(SensorInSimulator, SameSeedSameImagesOtherSeedOtherNoise) {
  const SimFrames a = renderRealistic("perspective", 7, 1.0, 4), b = renderRealistic("perspective", 7, 1.0, 4),
                  c = renderRealistic("perspective", 8, 1.0, 4);
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    ASSERT_FALSE(a.images[i].empty());
    EXPECT_EQ(cv::norm(a.images[i], b.images[i], cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_EQ(a.gains[i], b.gains[i]);
    EXPECT_GT(cv::norm(a.images[i], c.images[i], cv::NORM_L1), 0.0) << "frame " << i;
  }
}

TEST(SensorInSimulator, DimAndBrightScenesComeOutAtTheTarget) {
  // The scene 5x darker, then 1.8x brighter, than the world as authored: the
  // first frame is already at the target (converged start), the gain in range,
  // and the dim scene comes out noisier.
  const World world = loadWorld("default");
  const CameraRig rig = loadCameraRig("perspective");
  double noise[2] = {0, 0};
  int i = 0;
  for (const double scene_gain : {0.2, 1.8}) {
    SCOPED_TRACE("scene gain " + std::to_string(scene_gain));
    Simulator::Options o;
    o.seed = 3;
    o.effects.gain = scene_gain;
    o.effects.setSensorModel(SensorModel::kRealistic);
    Simulator sim(world, rig, o);
    const cv::Mat a = sim.renderGray();
    const double gain = sim.exposureGain();
    EXPECT_NEAR(cv::mean(a)[0], 110.0, 4.0);
    EXPECT_GE(gain, 0.25);
    EXPECT_LE(gain, 8.0);
    // A second frame at the same time and pose: the same gain (no time elapsed),
    // other noise; their difference is the noise alone.
    const cv::Mat b = sim.renderGray();
    EXPECT_EQ(sim.exposureGain(), gain);
    cv::Mat fa, fb;
    a.convertTo(fa, CV_32F);
    b.convertTo(fb, CV_32F);
    cv::Scalar m, sd;
    cv::meanStdDev(fa - fb, m, sd);
    noise[i++] = sd[0] / std::sqrt(2.0);
  }
  // Same mean level, but 9x the gain: about 3x the shot noise.
  std::cout << "[figures] noise std at the same mean level: dim scene " << noise[0] << ", bright scene " << noise[1]
            << " gray levels" << std::endl;
  EXPECT_GT(noise[0], 2.0 * noise[1]) << noise[0] << " vs " << noise[1];
  // The catadioptric camera meters its valid area only (the mirror's ring).
  Simulator::Options o;
  o.effects.setSensorModel(SensorModel::kRealistic);
  const CameraRig cata = loadCameraRig("catadioptric");
  Simulator sim(world, cata, o);
  const cv::Mat img = sim.renderGray();
  EXPECT_NEAR(cv::mean(img, cata.camera.fieldOfViewMask())[0], 110.0, 4.0);
}

}  // namespace
}  // namespace vmnav
