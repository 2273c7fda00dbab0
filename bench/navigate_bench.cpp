// Navigate-cycle benchmark: the per-frame work of the navigator while it follows a
// key image (correspondences + homography + planar state + control law), on frames
// rendered beforehand ("recorded"), for the perspective (640×480) and catadioptric
// (640×640) cameras. The key-image switch (new target: detection, matching,
// anchoring) is measured apart. Single-threaded (cv::setNumThreads(1)).
//   build/bench/vmnav_bench_navigate
// Counters: median_ms / p90_ms over all cycles (targets: perspective <= 4 ms,
// catadioptric <= 8 ms median), inliers per cycle, estimate_ok fraction. The goal
// check on floor patches (run once per stop on the goal) is measured apart, and
// so is the catadioptric estimate without a plane (BM_EpipolarAloneCatadioptric).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/control/chained_form_controller.h"
#include "vmnav/navigate/goal_acceptance.h"
#include "vmnav/navigate/key_state_estimator.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/sim/pose2d.h"
#include "vmnav/sim/renderer.h"
#include "vmnav/sim/world.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/tracking/feature_correspondence_source.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/tracker_kind.h"

namespace vmnav {
namespace {

/// A key image in the default world's corridor and the frames of an approach to
/// it: from 1 m before, 5 cm to the side and 5 deg off, to 0.1 m before it, at
/// the speed and rate of a mission (0.2 m/s, 30 Hz).
struct RecordedApproach {
  CameraRig rig;
  cv::Mat key;
  KeyFeatures key_features;
  std::vector<cv::Mat> frames;
  double dk = 2.0;                                 ///< taught plane distance (m), as teach finds it
  Eigen::Vector3d nk = Eigen::Vector3d::Zero();   ///< taught plane normal (key camera frame)
};

const RecordedApproach& approach(const std::string& camera) {
  static std::map<std::string, RecordedApproach> cache;
  auto it = cache.find(camera);
  if (it != cache.end()) return it->second;
  cv::setNumThreads(1);
  static const World world = loadWorld("default");
  RecordedApproach a;
  a.rig = loadCameraRig(camera);
  Renderer renderer(world, a.rig.camera);
  const Pose2D wPk{6.0, 3.8, 0.0};
  a.key = renderer.renderGray(toHomogeneous(wPk) * a.rig.rMc);
  a.key_features = detectFeatures(a.key, a.rig.camera.fieldOfViewMask());
  const int n = 135;  // 0.9 m at 0.2 m/s and 30 Hz
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    const Pose2D wPr{wPk.x - 1.0 + 0.9 * u, wPk.y + 0.05 * (1 - u), 0.087 * (1 - u)};
    a.frames.push_back(renderer.renderGray(toHomogeneous(wPr) * a.rig.rMc));
  }
  // The key image's plane as teach finds it: the homography with a view 0.5 m
  // before it and the (here exact) odometry between them.
  {
    const Pose2D wPb{wPk.x - 0.5, wPk.y, 0.0};
    const cv::Mat before = renderer.renderGray(toHomogeneous(wPb) * a.rig.rMc);
    FeatureCorrespondenceSource src(a.rig.camera);
    src.setTarget(TrackingTarget{0, a.key, a.key_features});
    const CorrespondenceResult r = src.update(before);
    const RayHomographyResult& H = src.stats().homography;
    if (!r.lost && H.ok) {
      const PlaneFromMotion p = estimatePlaneFromMotion(H.cHk, toHomogeneous(Pose2D{-0.5, 0.0, 0.0}), a.rig.rMc);
      if (p.ok) {
        a.dk = p.dk;
        a.nk = p.nk;
      }
    }
  }
  return cache.emplace(camera, std::move(a)).first->second;
}

/// The navigator's components, configured as Navigator configures them.
struct Cycle {
  explicit Cycle(const CameraRig& rig) : options(), controller(options.control) {
    estimator = std::make_unique<KeyStateEstimator>(rig, options.estimatorOptions());
    source = makeCorrespondenceSource(options.tracker, rig.camera, options.seed,
                                      /*all_tracked=*/options.estimator.prefer_floor_plane);
  }
  /// One frame: correspondences, homography and state, control; true with an estimate.
  bool step(const cv::Mat& frame, std::uint64_t index, int* inliers, const RecordedApproach& a) {
    const CorrespondenceResult corr = source->update(frame);
    if (corr.lost || static_cast<int>(corr.pairs.size()) < options.min_correspondences) return false;
    const KeyStateEstimate est = estimator->estimate(corr.pairs, a.dk, !a.nk.isZero(), index, nullptr, a.nk);
    if (!est.ok) return false;
    const ControlOutput out = controller.compute(est.state, false, 1.0 / 30);
    benchmark::DoNotOptimize(out);
    *inliers = est.inliers;
    return true;
  }
  NavigatorOptions options;
  ChainedFormController controller;
  std::unique_ptr<KeyStateEstimator> estimator;
  std::unique_ptr<CorrespondenceSource> source;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

/// Steady state: every iteration is one cycle on the next recorded frame. At the
/// end of the approach the target is set again (untimed) and the approach replayed.
void cycleBench(benchmark::State& state, const std::string& camera) {
  const RecordedApproach& a = approach(camera);
  Cycle c(a.rig);
  std::vector<double> ms;
  long ok = 0, inliers = 0;
  std::size_t i = 0;
  auto retarget = [&] {
    c.source->setTarget(TrackingTarget{0, a.key, a.key_features});
    c.estimator->reset();
    int n = 0;
    c.step(a.frames[0], 0, &n, a);  // the switch itself (detection + matching) is measured apart
    i = 1;
  };
  retarget();
  for (auto _ : state) {
    if (i >= a.frames.size()) {
      state.PauseTiming();
      retarget();
      state.ResumeTiming();
    }
    const auto t0 = std::chrono::steady_clock::now();
    int n = 0;
    const bool good = c.step(a.frames[i], i, &n, a);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ok += good;
    inliers += n;
    ++i;
  }
  const double iters = static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p90_ms"] = percentile(ms, 0.9);
  state.counters["estimate_ok"] = static_cast<double>(ok) / iters;
  state.counters["inliers"] = static_cast<double>(inliers) / iters;
  state.counters["key_plane_known"] = a.nk.isZero() ? 0 : 1;
}

/// The catadioptric estimate without a plane (docs/design.md §2.10.17), the
/// per-frame step added for bare rooms: the approach's correspondences, the
/// homography refused (min_inliers above the pairs), the heading searched about
/// a prior 2 deg and 3 cm off. Range argument: N pairs of each frame, evenly
/// drawn (30: a bare room's count; 0: all of them).
void BM_EpipolarAloneCatadioptric(benchmark::State& state) {
  const RecordedApproach& a = approach("catadioptric");
  const std::size_t keep = static_cast<std::size_t>(state.range(0));
  NavigatorOptions options;
  KeyStateEstimatorOptions eo = options.estimatorOptions(a.rig.camera);
  eo.min_inliers = 100000;  // no homography: the epipolar constraint alone
  KeyStateEstimator estimator(a.rig, eo);
  std::vector<Correspondences> pairs;
  std::vector<PlanarState> priors;
  // Every tracked pair, as the navigator's source gives them (not only one
  // plane's: those constrain the direction poorly and are refused).
  const std::unique_ptr<CorrespondenceSource> src =
      makeCorrespondenceSource(options.tracker, a.rig.camera, options.seed, /*all_tracked=*/true);
  src->setTarget(TrackingTarget{0, a.key, a.key_features});
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    CorrespondenceResult r = src->update(a.frames[i]);
    if (r.lost) continue;
    Correspondences c;
    const std::size_t stride = keep > 0 && r.pairs.size() > keep ? r.pairs.size() / keep : 1;
    for (std::size_t j = 0; j < r.pairs.size() && (keep == 0 || c.size() < keep); j += stride) {
      c.key_px.push_back(r.pairs.key_px[j]);
      c.cur_px.push_back(r.pairs.cur_px[j]);
      c.key_rays.push_back(r.pairs.key_rays[j]);
      c.cur_rays.push_back(r.pairs.cur_rays[j]);
    }
    const double u = static_cast<double>(i) / (a.frames.size() - 1);
    pairs.push_back(std::move(c));
    priors.push_back({-1.0 + 0.9 * u, 0.05 * (1 - u) + 0.03, 0.087 * (1 - u) + 0.035});
  }
  std::size_t i = 0;
  long ok = 0;
  for (auto _ : state) {
    const KeyStateEstimate est = estimator.estimate(pairs[i], a.dk, true, i, &priors[i]);
    benchmark::DoNotOptimize(est);
    ok += est.ok;
    i = (i + 1) % pairs.size();
  }
  state.counters["estimate_ok"] =
      static_cast<double>(ok) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  double n = 0;
  for (const Correspondences& c : pairs) n += static_cast<double>(c.size());
  state.counters["pairs"] = n / static_cast<double>(std::max<std::size_t>(1, pairs.size()));
}
BENCHMARK(BM_EpipolarAloneCatadioptric)->Arg(30)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_NavigateCyclePerspective640x480(benchmark::State& state) { cycleBench(state, "perspective"); }
BENCHMARK(BM_NavigateCyclePerspective640x480)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_NavigateCycleCatadioptric640x640(benchmark::State& state) { cycleBench(state, "catadioptric"); }
BENCHMARK(BM_NavigateCycleCatadioptric640x640)->Unit(benchmark::kMillisecond)->MinTime(3.0);

/// The first cycle on a new target key image (what a key image switch costs).
void switchBench(benchmark::State& state, const std::string& camera) {
  const RecordedApproach& a = approach(camera);
  Cycle c(a.rig);
  long ok = 0;
  for (auto _ : state) {
    c.source->setTarget(TrackingTarget{0, a.key, a.key_features});
    c.estimator->reset();
    int n = 0;
    ok += c.step(a.frames[10], 10, &n, a);
  }
  state.counters["estimate_ok"] =
      static_cast<double>(ok) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

void BM_NavigateSwitchPerspective(benchmark::State& state) { switchBench(state, "perspective"); }
BENCHMARK(BM_NavigateSwitchPerspective)->Unit(benchmark::kMillisecond);

void BM_NavigateSwitchCatadioptric(benchmark::State& state) { switchBench(state, "catadioptric"); }
BENCHMARK(BM_NavigateSwitchCatadioptric)->Unit(benchmark::kMillisecond);

/// The goal check on floor patches (goal_acceptance.h): the key image's floor
/// features searched in the last frame of the approach (0.1 m before the key).
void goalCheckBench(benchmark::State& state, const std::string& camera) {
  const RecordedApproach& a = approach(camera);
  KeyImage key;
  key.image = a.key;
  key.features = a.key_features;
  const NavigatorOptions o;
  const std::vector<cv::Point2f> floor_px = floorFeaturePoints(key, a.rig, o.estimator.floor_min_depression);
  FloorShift shift;
  for (auto _ : state) {
    shift = floorShiftFromKey(a.key, floor_px, a.frames.back(), a.rig, o.estimator.floor_min_depression, o.goal.patches);
    benchmark::DoNotOptimize(shift);
  }
  state.counters["patches"] = static_cast<double>(shift.candidates);
  state.counters["found"] = static_cast<double>(shift.found);
  state.counters["shift_m"] = shift.median_m;
}

void BM_GoalFloorCheckPerspective(benchmark::State& state) { goalCheckBench(state, "perspective"); }
BENCHMARK(BM_GoalFloorCheckPerspective)->Unit(benchmark::kMillisecond);

void BM_GoalFloorCheckCatadioptric(benchmark::State& state) { goalCheckBench(state, "catadioptric"); }
BENCHMARK(BM_GoalFloorCheckCatadioptric)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vmnav

BENCHMARK_MAIN();
