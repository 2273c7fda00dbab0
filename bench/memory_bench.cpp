// Benchmarks of the visual memory: localization among 1 000 and 10 000 key
// images (descriptor stage alone, and with geometric re-ranking), route planning
// on 100 000 key images, loading a 1 000-key-image memory.
//
//   build/bench/vmnav_bench_memory --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include <opencv2/imgproc.hpp>

#include "memory/memory_fixtures.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/memory/memory_storage.h"
#ifdef VMNAV_HAVE_SIM
#include "vmnav/sim/paths.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#endif

namespace fs = std::filesystem;
using namespace vmnav;

namespace {

// 24 distinct views: rendered along the default world's paths when the simulator
// is built (the query 0.1 m and 3 deg off view 5), else textured images (the
// query: view 5 shifted, or rotated about the centre for a catadioptric camera).
std::vector<cv::Mat> baseViews(const CameraRig& rig, cv::Mat& query) {
  std::vector<cv::Mat> views;
  const cv::Mat mask = rig.camera.fieldOfViewMask();
#ifdef VMNAV_HAVE_SIM
  const World world = loadWorld("default");
  std::vector<Pose2D> poses;
  for (const TaughtPath& p : loadPaths("default"))
    for (const PathSample& s : samplePath(p, 1.4)) poses.push_back(Pose2D{s.p.x(), s.p.y(), s.heading});
  for (int i = 0; i < 24; ++i) {
    const Pose2D& p = poses[(i * poses.size()) / 24];
    views.push_back(renderView(world, rig, toHomogeneous(p) * rig.rMc));
  }
  Pose2D q = poses[(5 * poses.size()) / 24];
  q.x += 0.1 * std::cos(q.yaw + M_PI / 2);
  q.y += 0.1 * std::sin(q.yaw + M_PI / 2);
  q.yaw += 3.0 * M_PI / 180.0;
  query = renderView(world, rig, toHomogeneous(q) * rig.rMc);
#else
  for (unsigned b = 0; b < 24; ++b) {
    cv::Mat img = test::texturedImage(100 + b, rig.camera.width(), rig.camera.height());
    img.setTo(0, mask == 0);
    views.push_back(img);
  }
  const auto& p = rig.camera.parameters();
  cv::Mat warp = (cv::Mat_<double>(2, 3) << 1, 0, 4, 0, 1, 2);
  if (!rig.camera.isPerspective()) warp = cv::getRotationMatrix2D(cv::Point2f(p.u0, p.v0), 30.0, 1.0);
  cv::warpAffine(views[5], query, warp, views[5].size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  query.setTo(0, mask == 0);
#endif
  cv::Mat nz(query.size(), CV_8UC1);
  cv::randu(nz, 0, 6);
  query = query + nz;
  return views;
}

// N key images of `rig` built from the 24 base views (images and features shared
// between copies), each with its own perturbed global descriptor.
struct BenchMemory {
  VisualMemory memory;
  cv::Mat query;
};

std::unique_ptr<BenchMemory> makeMemory(const CameraRig& rig, int n) {
  auto bm = std::make_unique<BenchMemory>();
  bm->memory = VisualMemory(rig);
  const FeatureDetectorOptions orb = FeatureDetectorOptions::memoryDefaults();
  const cv::Mat detect_mask = featureDetectionMask(rig.camera.fieldOfViewMask(), orb);
  std::vector<KeyImage> bases;
  for (const cv::Mat& view : baseViews(rig, bm->query)) {
    KeyImage k;
    k.image = view;
    k.features = detectFeatures(k.image, detect_mask, orb);
    k.global_descriptor = computeGlobalDescriptor(k.image, rig.camera, bm->memory.descriptor_options);
    bases.push_back(k);
  }
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  std::vector<KeyImage> path;
  for (int i = 0; i < n; ++i) {
    KeyImage k = bases[i % bases.size()];  // shallow copies of image and features
    cv::Mat d = k.global_descriptor.clone();
    for (int j = 0; j < d.cols; ++j) d.at<float>(j) += noise(rng);
    d /= cv::norm(d);
    k.global_descriptor = d;
    path.push_back(std::move(k));
    if (path.size() == 50 || i == n - 1) bm->memory.addPath("p" + std::to_string(i / 50), std::move(path)), path.clear();
  }
  return bm;
}

CameraRig rigNamed(const std::string& name) { return loadCameraRig(name); }

BenchMemory& cached(const std::string& camera, int n) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<BenchMemory>> cache;
  auto& slot = cache[{camera, n}];
  if (!slot) slot = makeMemory(rigNamed(camera), n);
  return *slot;
}

void BM_LocalizeDescriptorStage(benchmark::State& state, const std::string& camera) {
  BenchMemory& bm = cached(camera, static_cast<int>(state.range(0)));
  const Localizer loc(bm.memory);
  for (auto _ : state) {
    auto c = loc.rankByDescriptor(bm.query);
    benchmark::DoNotOptimize(c.data());
  }
  state.SetLabel(camera + ", query descriptor + fast stage + exact shortlist");
}

// Args: key images, threads (1: the sequential localizer of before, side by side).
void BM_Localize(benchmark::State& state, const std::string& camera) {
  BenchMemory& bm = cached(camera, static_cast<int>(state.range(0)));
  LocalizerOptions options;
  options.threads = static_cast<int>(state.range(1));
  const Localizer loc(bm.memory, options);
  int found = 0;
  std::string reason;
  for (auto _ : state) {
    const LocalizationResult r = loc.localize(bm.query);
    found += r.found;
    reason = r.reason;
    benchmark::DoNotOptimize(r.key_id);
  }
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
  state.SetLabel(camera + ", full: descriptor stages + ORB on the query + 6 verifications, " +
                 std::to_string(options.threads) + " thread(s)" +
                 (reason.empty() ? "" : " (" + reason + ")"));
}

// ORB detection in the query alone (part of BM_Localize).
void BM_QueryFeatures(benchmark::State& state, const std::string& camera) {
  BenchMemory& bm = cached(camera, 1000);
  const LocalizerOptions o;
  const cv::Mat mask = featureDetectionMask(bm.memory.rig.camera.fieldOfViewMask(), o.orb);
  for (auto _ : state) {
    const KeyFeatures f = detectFeatures(bm.query, mask, o.orb);
    benchmark::DoNotOptimize(f.keypoints.data());
  }
}
BENCHMARK_CAPTURE(BM_QueryFeatures, perspective, std::string("perspective"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QueryFeatures, catadioptric, std::string("catadioptric"))->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_LocalizeDescriptorStage, perspective, std::string("perspective"))
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Localize, perspective, std::string("perspective"))
    ->Args({1000, 1})->Args({1000, 2})->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LocalizeDescriptorStage, catadioptric, std::string("catadioptric"))
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Localize, catadioptric, std::string("catadioptric"))
    ->Args({1000, 1})->Args({1000, 2})->Args({10000, 1})->Args({10000, 2})->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// 100 000 key images in 1 000 paths of 100, a ring of end-to-start junctions and
// random end-to-middle ones: a route across the whole memory.
void BM_PlanRoute(benchmark::State& state) {
  static const VisualMemory m = [] {
    VisualMemory mem;
    const int paths = 1000, len = 100;
    for (int p = 0; p < paths; ++p) mem.addPath("p" + std::to_string(p), std::vector<KeyImage>(len));
    std::mt19937 rng(1);
    for (int p = 0; p < paths; ++p) {
      mem.addJunction(p * len + len - 1, ((p + 1) % paths) * len);
      mem.addJunction(p * len + len - 1, static_cast<int>(rng() % paths) * len + static_cast<int>(rng() % len));
    }
    return mem;
  }();
  std::mt19937 rng(2);
  int steps = 0;
  for (auto _ : state) {
    const int a = static_cast<int>(rng() % m.size()), b = static_cast<int>(rng() % m.size());
    const Route r = m.planRoute(a, b);
    steps += r.size();
    benchmark::DoNotOptimize(r.found);
  }
  state.counters["route_key_images"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
  state.SetLabel("100000 key images, random start and goal");
}
BENCHMARK(BM_PlanRoute)->Unit(benchmark::kMillisecond);

void BM_Connectivity(benchmark::State& state) {
  VisualMemory mem;
  for (int p = 0; p < 1000; ++p) mem.addPath("p", std::vector<KeyImage>(100));
  for (int p = 0; p < 1000; ++p) mem.addJunction(p * 100 + 99, ((p + 1) % 1000) * 100);
  for (auto _ : state) {
    const ConnectivityReport r = mem.connectivity();
    benchmark::DoNotOptimize(r.strongly_connected);
  }
  state.SetLabel("100000 key images, strongly connected");
}
BENCHMARK(BM_Connectivity)->Unit(benchmark::kMillisecond);

// Loading (and validating) a 1 000-key-image perspective memory from disk.
void BM_LoadMemory(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const fs::path dir = fs::temp_directory_path() / ("vmnav_bench_memory_" + std::to_string(n));
  {
    BenchMemory& bm = cached("perspective", n);
    saveMemory(bm.memory, dir.string());
  }
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) bytes += e.file_size();
  for (auto _ : state) {
    const VisualMemory m = loadMemory(dir.string());
    benchmark::DoNotOptimize(m.size());
  }
  state.counters["MB_on_disk"] = static_cast<double>(bytes) / 1e6;
  state.SetLabel("perspective 640x480, 600 ORB features per key image");
  fs::remove_all(dir);
}
BENCHMARK(BM_LoadMemory)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
