// Camera benchmarks: lifting and projection, per point; the virtual view of a
// frame between the shipped cameras (mixed cameras, per frame).

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/camera/central_camera.h"
#include "vmnav/camera/virtual_view.h"

namespace {

using namespace vmnav;

/// Args: 0 perspective 640x480, 1 catadioptric xi = 1 640x640; distortion on/off.
CentralCamera benchCamera(int kind, bool distorted) {
  CentralCameraParameters p;
  if (kind == 0) {
    p.width = 640;
    p.height = 480;
    p.gx = p.gy = 421.5;
    p.u0 = 319.5;
    p.v0 = 239.5;
  } else {
    p.width = 640;
    p.height = 640;
    p.xi = 1.0;
    p.gx = p.gy = 173.2;
    p.u0 = p.v0 = 319.5;
    p.has_elevation_limits = true;
    p.min_elevation = -55.0 * M_PI / 180;
    p.max_elevation = 30.0 * M_PI / 180;
  }
  if (distorted) p.distortion = Distortion{-0.1, 0.01, 2e-4, -1e-4};
  return CentralCamera(p);
}

constexpr int kPoints = 4096;

std::vector<Eigen::Vector2d> visiblePixels(const CentralCamera& cam) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, cam.width() - 1.0), v(0.0, cam.height() - 1.0);
  std::vector<Eigen::Vector2d> px;
  while (px.size() < static_cast<std::size_t>(kPoints)) {
    const Eigen::Vector2d p(u(rng), v(rng));
    if (cam.isVisible(p)) px.push_back(p);
  }
  return px;
}

void label(benchmark::State& state) {
  state.SetLabel(std::string(state.range(0) ? "catadioptric" : "perspective") +
                 (state.range(1) ? ", distorted" : ""));
}

void BM_Lift(benchmark::State& state) {
  const CentralCamera cam = benchCamera(static_cast<int>(state.range(0)), state.range(1) != 0);
  const auto px = visiblePixels(cam);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = cam.lift(px[i++ & (kPoints - 1)]);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  label(state);
}
BENCHMARK(BM_Lift)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1});

void BM_Project(benchmark::State& state) {
  const CentralCamera cam = benchCamera(static_cast<int>(state.range(0)), state.range(1) != 0);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : visiblePixels(cam)) pts.push_back(3.0 * *cam.lift(p));
  std::size_t i = 0;
  for (auto _ : state) {
    auto p = cam.project(pts[i++ & (kPoints - 1)]);
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations());
  label(state);
}
BENCHMARK(BM_Project)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1});

}  // namespace

/// One frame warped between the shipped rigs (docs/design.md §2.11). Arg 0: a
/// panorama seen as the perspective camera (640x480 out, a key view or a
/// current view), 1: a perspective frame seen as the panorama (640x640 out).
void BM_VirtualViewWarp(benchmark::State& state) {
  const CameraRig cata = loadCameraRig("catadioptric"), persp = loadCameraRig("perspective");
  const bool to_perspective = state.range(0) == 0;
  const VirtualView view =
      to_perspective ? VirtualView::betweenRigs(cata, persp) : VirtualView::betweenRigs(persp, cata);
  cv::Mat image(view.source().height(), view.source().width(), CV_8UC1);
  cv::RNG(5).fill(image, cv::RNG::UNIFORM, 0, 255);
  for (auto _ : state) benchmark::DoNotOptimize(view.warp(image));
}
BENCHMARK(BM_VirtualViewWarp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
