// Simulator benchmarks: rendering (perspective, catadioptric from a cube map),
// physics, the simulated loop at a 30 Hz camera, and a short mission drive
// (simulator + navigator's cycle per frame).
//   build/bench/vmnav_bench_sim [--benchmark_filter=...]
// The software rasterizer uses LP_NUM_THREADS threads (default: all cores);
// LP_NUM_THREADS=0 renders in the calling thread, so that "CPU" is the whole cost.
// Rates are per wall-clock second. BM_RenderSideBySide renders every pose with
// the reference path, the default and the faster mip filter in turn, so that
// the three are compared under the same load (docs/design.md §7.2); its counters
// are per-render wall-clock medians and CPU means (ms). process_cpu_ms_per_frame counts every
// thread of the process (the rasterizer's included).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/control/chained_form_controller.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/tracker_kind.h"
#include "vmnav/sim/paths.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/simulator.h"

namespace vmnav {
namespace {

const World& defaultWorld() {
  static const World w = loadWorld("default");
  return w;
}

/// Camera poses along the default path P0 (every 0.25 m).
std::vector<vpHomogeneousMatrix> posesAlongP0(const CameraRig& rig) {
  std::vector<vpHomogeneousMatrix> out;
  for (const auto& s : samplePath(loadPaths("default")[0], 0.25))
    out.push_back(toHomogeneous({s.p.x(), s.p.y(), s.heading}) * rig.rMc);
  return out;
}

/// CPU time of the whole process, every thread (ms).
double processCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// The renderer options of a variant: "reference" (RendererOptions::reference_path:
/// today's renderer, every scissored face pixel shaded and the original
/// resampling loop), "default", "nearest_level" (the faster mip filter, other images).
RendererOptions variantOptions(const std::string& variant) {
  RendererOptions o;
  if (variant == "reference") o.reference_path = true;
  if (variant == "nearest_level") o.mip_filter = RendererOptions::MipFilter::nearest_level;
  return o;
}

void renderBench(benchmark::State& state, const char* camera, const char* variant = "default") {
  const CameraRig rig = loadCameraRig(camera);
  Renderer renderer(defaultWorld(), rig.camera, variantOptions(variant));
  const auto poses = posesAlongP0(rig);
  std::size_t i = 0;
  for (auto _ : state) {
    cv::Mat img = renderer.renderGray(poses[i++ % poses.size()]);
    benchmark::DoNotOptimize(img.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cube_face_px"] = renderer.cubeFaceSize();
  state.counters["cube_faces"] = renderer.cubeFacesUsed();
}

void BM_RenderPerspective640x480(benchmark::State& state) { renderBench(state, "perspective"); }
BENCHMARK(BM_RenderPerspective640x480)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_RenderCatadioptric640x640(benchmark::State& state) { renderBench(state, "catadioptric"); }
BENCHMARK(BM_RenderCatadioptric640x640)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_RenderCatadioptric640x640Reference(benchmark::State& state) {
  renderBench(state, "catadioptric", "reference");
}
BENCHMARK(BM_RenderCatadioptric640x640Reference)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

/// The same poses rendered in turn by the reference, default and nearest_level
/// renderers of one camera; counters: each one's median wall time per render
/// (`<name>_ms`) and its mean CPU time per render, every thread of the process
/// (`<name>_cpu_ms`; less sensitive to the machine's load).
void sideBySideBench(benchmark::State& state, const char* camera) {
  const CameraRig rig = loadCameraRig(camera);
  const std::vector<std::string> names = {"reference", "default", "nearest_level"};
  std::vector<std::unique_ptr<Renderer>> renderers;
  for (const auto& n : names) renderers.push_back(std::make_unique<Renderer>(defaultWorld(), rig.camera, variantOptions(n)));
  const auto poses = posesAlongP0(rig);
  std::vector<std::vector<double>> ms(names.size());
  std::vector<double> cpu(names.size(), 0.0);
  std::size_t i = 0;
  for (auto _ : state) {
    const vpHomogeneousMatrix& wMc = poses[i++ % poses.size()];
    for (std::size_t r = 0; r < renderers.size(); ++r) {
      const double c0 = processCpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      cv::Mat img = renderers[r]->renderGray(wMc);
      benchmark::DoNotOptimize(img.data);
      ms[r].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      cpu[r] += processCpuMs() - c0;
    }
  }
  const double n = static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  for (std::size_t r = 0; r < names.size(); ++r) {
    state.counters[names[r] + "_ms"] = median(ms[r]);
    state.counters[names[r] + "_cpu_ms"] = cpu[r] / n;
  }
}

void BM_RenderSideBySidePerspective640x480(benchmark::State& state) { sideBySideBench(state, "perspective"); }
BENCHMARK(BM_RenderSideBySidePerspective640x480)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_RenderSideBySideCatadioptric640x640(benchmark::State& state) { sideBySideBench(state, "catadioptric"); }
BENCHMARK(BM_RenderSideBySideCatadioptric640x640)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_PhysicsOneSecond(benchmark::State& state) {
  const CameraRig rig = loadCameraRig("perspective");
  Simulator sim(defaultWorld(), rig);
  int k = 0;
  for (auto _ : state) {
    if (sim.time() > 20) {
      state.PauseTiming();
      sim.reset(defaultWorld().spawn);
      state.ResumeTiming();
    }
    sim.setCommand({0.2, (k++ % 2) ? 0.1 : -0.1});
    sim.advance(1.0);  // 1000 steps of 1 ms
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsOneSecond)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

/// One camera period of the closed loop: physics for 1/30 s, then the gray
/// image with effects (noise on). `real_time_factor` = simulated / wall time.
void loopBench(benchmark::State& state, const char* camera) {
  const CameraRig rig = loadCameraRig(camera);
  Simulator::Options o;
  o.effects.noise_sigma = 2.0;
  Simulator sim(defaultWorld(), rig, o);
  const TaughtPath path = loadPaths("default")[0];
  sim.reset(pathStartPose(path));
  int k = 0;
  for (auto _ : state) {
    sim.setCommand({0.2, 0.15 * ((k++ / 30) % 2 ? 1 : -1)});
    sim.advance(1.0 / 30);
    cv::Mat img = sim.renderGray();
    benchmark::DoNotOptimize(img.data);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 30.0, benchmark::Counter::kIsRate);
}

void BM_LoopPerspective30Hz(benchmark::State& state) { loopBench(state, "perspective"); }
BENCHMARK(BM_LoopPerspective30Hz)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_LoopCatadioptric30Hz(benchmark::State& state) { loopBench(state, "catadioptric"); }
BENCHMARK(BM_LoopCatadioptric30Hz)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

/// A short mission drive: the robot drives 0.9 m at 0.2 m/s towards a key image
/// in the default world's corridor (from 1 m before it, 5 cm to the side, 5 deg
/// off), and every 1/30 s the simulator steps the physics, renders the gray frame
/// with noise, and the navigator's cycle (correspondences, homography and state,
/// control law) runs on it. One iteration is the whole drive (135 frames);
/// counters: the process's CPU time per frame, all threads (ms), and the real-time
/// factor (simulated / wall time). The key-image switch is done once, untimed.
void missionBench(benchmark::State& state, const char* camera, const char* variant) {
  const CameraRig rig = loadCameraRig(camera);
  Simulator::Options o;
  o.effects.noise_sigma = 2.0;
  o.renderer = variantOptions(variant);
  Simulator sim(defaultWorld(), rig, o);
  const Pose2D wPk{6.0, 3.8, 0.0};
  const Pose2D start{wPk.x - 1.0, wPk.y + 0.05, 0.087};
  Renderer key_renderer(defaultWorld(), rig.camera, o.renderer);
  const cv::Mat key = key_renderer.renderGray(toHomogeneous(wPk) * rig.rMc);
  const KeyFeatures key_features = detectFeatures(key, rig.camera.fieldOfViewMask());
  NavigatorOptions nav;
  ChainedFormController controller(nav.control);
  KeyStateEstimator estimator(rig, nav.estimatorOptions());
  auto source = makeCorrespondenceSource(nav.tracker, rig.camera, nav.seed, nav.estimator.prefer_floor_plane);
  const int frames = 135;
  double cpu = 0, wall = 0;
  long estimates = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim.reset(start);
    source->setTarget(TrackingTarget{0, key, key_features});
    estimator.reset();
    state.ResumeTiming();
    const double c0 = processCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) {
      sim.setCommand({0.2, 0.0});
      sim.advance(1.0 / 30);
      const cv::Mat img = sim.renderGray();
      const CorrespondenceResult corr = source->update(img);
      if (corr.lost || static_cast<int>(corr.pairs.size()) < nav.min_correspondences) continue;
      const KeyStateEstimate est = estimator.estimate(corr.pairs, 2.0, false, static_cast<std::uint64_t>(k));
      if (!est.ok) continue;
      ++estimates;
      benchmark::DoNotOptimize(controller.compute(est.state, false, 1.0 / 30));
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += processCpuMs() - c0;
  }
  const double n = static_cast<double>(std::max<std::int64_t>(1, state.iterations())) * frames;
  state.counters["process_cpu_ms_per_frame"] = cpu / n;
  state.counters["real_time_factor"] = wall > 0 ? (n / 30.0) / wall : 0.0;
  state.counters["estimate_ok"] = static_cast<double>(estimates) / n;
}

void BM_MissionDrivePerspective(benchmark::State& state) { missionBench(state, "perspective", "default"); }
BENCHMARK(BM_MissionDrivePerspective)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_MissionDrivePerspectiveNearestLevel(benchmark::State& state) {
  missionBench(state, "perspective", "nearest_level");
}
BENCHMARK(BM_MissionDrivePerspectiveNearestLevel)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_MissionDriveCatadioptric(benchmark::State& state) { missionBench(state, "catadioptric", "default"); }
BENCHMARK(BM_MissionDriveCatadioptric)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_MissionDriveCatadioptricReference(benchmark::State& state) {
  missionBench(state, "catadioptric", "reference");
}
BENCHMARK(BM_MissionDriveCatadioptricReference)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_MissionDriveCatadioptricNearestLevel(benchmark::State& state) {
  missionBench(state, "catadioptric", "nearest_level");
}
BENCHMARK(BM_MissionDriveCatadioptricNearestLevel)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace
}  // namespace vmnav

BENCHMARK_MAIN();
