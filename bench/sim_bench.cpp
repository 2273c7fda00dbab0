// Simulator benchmarks: rendering (perspective, catadioptric from a cube map),
// physics, and the whole simulated loop at a 30 Hz camera.
//   build/bench/vmnav_bench_sim [--benchmark_filter=...]
// The software rasterizer uses LP_NUM_THREADS threads (default: all cores);
// LP_NUM_THREADS=0 renders in the calling thread, so that "CPU" is the whole cost.
// Rates are per wall-clock second.
#include <benchmark/benchmark.h>

#include <memory>

#include "vmnav/camera/camera_rig.h"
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

void renderBench(benchmark::State& state, const char* camera) {
  const CameraRig rig = loadCameraRig(camera);
  Renderer renderer(defaultWorld(), rig.camera);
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

}  // namespace
}  // namespace vmnav

BENCHMARK_MAIN();
