// Tracking benchmarks: the condensation step at the paper's sizes, the feature
// source's steady state and key-image switch at 640×480, and side by side on the
// same rendered sequence (with ground truth): our condensation tracker vs ViSP's
// vpTemplateTrackerSSDESM, our feature tracking vs vpKltOpencv. Counters report
// the errors (px) against the true projection. Single-threaded (cv::setNumThreads(1)).
#include <benchmark/benchmark.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/klt/vpKltOpencv.h>
#include <visp3/tt/vpTemplateTrackerSSDESM.h>
#include <visp3/tt/vpTemplateTrackerWarpHomographySL3.h>

#include "tracking/tracking_scenes.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/pattern_tracker.h"

namespace {

using namespace vmnav;

const test::PosterSequence& poster() {
  static const test::PosterSequence s = [] {
    cv::setNumThreads(1);
    return test::PosterSequence();
  }();
  return s;
}

// Frame index of a ping-pong walk over the sequence (continuous motion forever).
int pingPong(long i, int n) {
  const long period = 2 * (n - 1);
  const long k = i % period;
  return static_cast<int>(k < n ? k : period - k);
}

// --- Condensation step, 256 particles × 64 points × 20 samples ----------------
void BM_CondensationStep(benchmark::State& state) {
  const auto& s = poster();
  const PatternModel m = buildPatternModel(s.images[0], s.window);
  PatternTracker tr(m);
  long i = 1;
  for (auto _ : state) {
    PatternTrackResult r = tr.update(s.images[static_cast<std::size_t>(pingPong(i++, 100))]);
    benchmark::DoNotOptimize(r);
  }
  state.counters["particles"] = 256;
  state.counters["points"] = static_cast<double>(m.points.size());
  state.counters["samples"] = m.num_samples;
}
BENCHMARK(BM_CondensationStep)->Unit(benchmark::kMillisecond);

// --- Side by side: condensation vs vpTemplateTrackerSSDESM (centre error) -----
void BM_SideBySide_Condensation(benchmark::State& state) {
  const auto& s = poster();
  double se = 0.0;
  long n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const PatternModel m = buildPatternModel(s.images[0], s.window);
    PatternTracker tr(m);
    state.ResumeTiming();
    for (int k = 1; k < 100; ++k) {
      const PatternTrackResult r = tr.update(s.images[static_cast<std::size_t>(k)]);
      state.PauseTiming();
      const Eigen::Vector2d t = s.truth(k, m.centre);
      se += std::pow(r.state.x - t.x(), 2) + std::pow(r.state.y - t.y(), 2);
      ++n;
      state.ResumeTiming();
    }
  }
  state.counters["time_per_frame"] = benchmark::Counter(static_cast<double>(n),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["centre_rms_px"] = std::sqrt(se / std::max(1L, n));
}
BENCHMARK(BM_SideBySide_Condensation)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SideBySide_ViSP_SSDESM(benchmark::State& state) {
  const auto& s = poster();
  std::vector<vpImage<unsigned char>> vi(s.images.size());
  for (std::size_t k = 0; k < s.images.size(); ++k) vpImageConvert::convert(s.images[k], vi[k]);
  const cv::Rect2f w = s.window;
  const cv::Point2f c(w.x + w.width / 2, w.y + w.height / 2);
  double se = 0.0;
  long n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    vpTemplateTrackerWarpHomographySL3 warp;
    vpTemplateTrackerSSDESM tt(&warp);
    tt.setSampling(2, 2);
    tt.setLambda(0.001);
    tt.setIterationMax(50);
    tt.setPyramidal(2, 1);
    std::vector<vpImagePoint> tri{vpImagePoint(w.y, w.x), vpImagePoint(w.y, w.x + w.width),
                                  vpImagePoint(w.y + w.height, w.x + w.width), vpImagePoint(w.y, w.x),
                                  vpImagePoint(w.y + w.height, w.x + w.width),
                                  vpImagePoint(w.y + w.height, w.x)};
    tt.initFromPoints(vi[0], tri);
    state.ResumeTiming();
    for (int k = 1; k < 100; ++k) {
      tt.track(vi[static_cast<std::size_t>(k)]);
      state.PauseTiming();
      double v2, u2;
      warp.warpX(static_cast<int>(c.y), static_cast<int>(c.x), v2, u2, tt.getp());
      const Eigen::Vector2d t = s.truth(k, c);
      se += std::pow(u2 - t.x(), 2) + std::pow(v2 - t.y(), 2);
      ++n;
      state.ResumeTiming();
    }
  }
  state.counters["time_per_frame"] = benchmark::Counter(static_cast<double>(n),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["centre_rms_px"] = std::sqrt(se / std::max(1L, n));
}
BENCHMARK(BM_SideBySide_ViSP_SSDESM)->Unit(benchmark::kMillisecond)->Iterations(3);

// --- Feature source ---------------------------------------------------------
void BM_FeatureSteadyState(benchmark::State& state) {
  const auto& s = poster();
  FeatureCorrespondenceSource src(s.cam);
  src.setTarget(TrackingTarget{0, s.images[0], {}});
  src.update(s.images[1]);
  long i = 2, rematches = 0, frames = 0;
  for (auto _ : state) {
    CorrespondenceResult r = src.update(s.images[static_cast<std::size_t>(pingPong(i++, 100))]);
    rematches += r.reinitialized;
    ++frames;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rematch_fraction"] = static_cast<double>(rematches) / std::max(1L, frames);
  state.counters["pairs"] = static_cast<double>(src.stats().verified);
}
BENCHMARK(BM_FeatureSteadyState)->Unit(benchmark::kMillisecond);

void BM_FeatureKeyImageSwitch(benchmark::State& state) {
  const auto& s = poster();
  FeatureCorrespondenceSource src(s.cam);
  const KeyFeatures kf = detectFeatures(s.images[20], cv::Mat());
  for (auto _ : state) {
    src.setTarget(TrackingTarget{1, s.images[20], kf});  // stored features: no detection in the key image
    CorrespondenceResult r = src.update(s.images[30]);  // detect + match + verify + anchor
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_FeatureKeyImageSwitch)->Unit(benchmark::kMillisecond);

void BM_FeatureDetect640x480(benchmark::State& state) {
  const auto& s = poster();
  for (auto _ : state) benchmark::DoNotOptimize(detectFeatures(s.images[0], cv::Mat()));
}
BENCHMARK(BM_FeatureDetect640x480)->Unit(benchmark::kMillisecond);

// --- Side by side: our feature tracking vs vpKltOpencv (point error) ---------
void BM_SideBySide_FeatureSource(benchmark::State& state) {
  const auto& s = poster();
  double se = 0.0;
  long n = 0, frames = 0;
  for (auto _ : state) {
    FeatureCorrespondenceSource src(s.cam);
    src.setTarget(TrackingTarget{0, s.images[0], {}});
    for (int k = 1; k < 100; ++k) {
      const CorrespondenceResult r = src.update(s.images[static_cast<std::size_t>(k)]);
      ++frames;
      state.PauseTiming();
      for (std::size_t i = 0; i < r.pairs.size(); ++i) {
        const Eigen::Vector2d t = s.truth(k, r.pairs.key_px[i]);
        se += std::pow(r.pairs.cur_px[i].x - t.x(), 2) + std::pow(r.pairs.cur_px[i].y - t.y(), 2);
        ++n;
      }
      state.ResumeTiming();
    }
  }
  state.counters["time_per_frame"] = benchmark::Counter(static_cast<double>(frames),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["point_rms_px"] = std::sqrt(se / std::max(1L, n));
  state.counters["points_per_frame"] = static_cast<double>(n) / std::max(1L, frames);
}
BENCHMARK(BM_SideBySide_FeatureSource)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SideBySide_ViSP_KLT(benchmark::State& state) {
  const auto& s = poster();
  double se = 0.0;
  long n = 0, frames = 0;
  for (auto _ : state) {
    vpKltOpencv klt;
    klt.setMaxFeatures(300);
    klt.setWindowSize(21);
    klt.setQuality(0.01);
    klt.setMinDistance(15);
    klt.setHarrisFreeParameter(0.04);
    klt.setBlockSize(9);
    klt.setUseHarris(1);
    klt.setPyramidLevels(3);
    klt.initTracking(s.images[0]);  // detection included, as ours includes the first match
    std::vector<cv::Point2f> start = klt.getFeatures();
    std::vector<long> ids = klt.getFeaturesId();
    for (int k = 1; k < 100; ++k) {
      klt.track(s.images[static_cast<std::size_t>(k)]);
      ++frames;
      state.PauseTiming();
      const std::vector<cv::Point2f> cur = klt.getFeatures();
      const std::vector<long> cid = klt.getFeaturesId();
      for (std::size_t i = 0; i < cur.size(); ++i) {
        const std::size_t j = static_cast<std::size_t>(cid[i]);  // ids are the initial indices
        if (j >= start.size()) continue;
        const Eigen::Vector2d t = s.truth(k, start[j]);
        const double e2 = std::pow(cur[i].x - t.x(), 2) + std::pow(cur[i].y - t.y(), 2);
        if (e2 > 9.0) continue;  // lost tracks are not errors of the survivors
        se += e2;
        ++n;
      }
      state.ResumeTiming();
    }
  }
  state.counters["time_per_frame"] = benchmark::Counter(static_cast<double>(frames),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["point_rms_px"] = std::sqrt(se / std::max(1L, n));
  state.counters["points_per_frame"] = static_cast<double>(n) / std::max(1L, frames);
}
BENCHMARK(BM_SideBySide_ViSP_KLT)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
