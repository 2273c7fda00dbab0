// Geometry benchmarks: ray-homography RANSAC side by side with OpenCV and ViSP on
// the same data, decomposition and planar-state extraction.
//
// Accuracy is reported as counters: `truth_px` is the RMS angle between
// `H key_true` and `cur_true` over the true inliers, in pixels.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "support/synthetic_scene.h"
#include "vmnav/geometry/homography_decomposition.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/geometry/ray_homography.h"
#include "vmnav/geometry/visp_homography.h"

namespace {

using namespace vmnav;
using test::PlanarScene;
using test::RefCamera;
using test::SceneSpec;

constexpr double kDeg = M_PI / 180.0;
constexpr double kNoisePx = 0.5;
constexpr double kThresholdPx = 5.0 * kNoisePx;  // the same inlier threshold for every estimator
constexpr double kConfidence = 0.999;
constexpr int kMaxIterations = 2000;

SceneSpec perspectiveSpec(std::uint64_t seed) {
  SceneSpec s;
  s.camera = RefCamera::perspective();
  s.cMk.R = Eigen::AngleAxisd(12 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() *
            Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(-0.6, 0.02, -0.4);
  s.nk = Eigen::Vector3d(0.1, -0.05, 1.0).normalized();
  s.dk = 3.0;
  s.num_points = 200;
  s.noise_px = kNoisePx;
  s.outlier_ratio = 0.3;
  s.seed = seed;
  return s;
}

SceneSpec catadioptricSpec(std::uint64_t seed) {
  SceneSpec s = perspectiveSpec(seed);
  s.camera = RefCamera::catadioptric();
  s.cMk.R = Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.cMk.t = Eigen::Vector3d(-0.6, -0.2, 0.0);
  s.nk = Eigen::Vector3d(0.0, -1.0, 0.0);
  s.dk = 2.0;
  return s;
}

/// Several scenes so that the timing does not depend on one lucky sample set.
constexpr int kScenes = 16;

const std::vector<PlanarScene>& scenes(bool catadioptric) {
  static const std::vector<PlanarScene> persp = [] {
    std::vector<PlanarScene> v;
    for (int i = 0; i < kScenes; ++i) v.push_back(test::makePlanarScene(perspectiveSpec(100 + i)));
    return v;
  }();
  static const std::vector<PlanarScene> cata = [] {
    std::vector<PlanarScene> v;
    for (int i = 0; i < kScenes; ++i) v.push_back(test::makePlanarScene(catadioptricSpec(100 + i)));
    return v;
  }();
  return catadioptric ? cata : persp;
}

RayHomographyOptions rayOptions(const RefCamera& cam) {
  RayHomographyOptions o;
  o.inlier_angle = kThresholdPx * cam.maxAnglePerPixel();
  o.confidence = kConfidence;
  o.max_iterations = kMaxIterations;
  return o;
}

void BM_RayHomographyRansac(benchmark::State& state) {
  const bool cata = state.range(0) != 0;
  const auto& sc = scenes(cata);
  const RefCamera cam = cata ? RefCamera::catadioptric() : RefCamera::perspective();
  const RayHomographyOptions o = rayOptions(cam);
  std::size_t i = 0;
  for (auto _ : state) {
    const PlanarScene& s = sc[i++ % sc.size()];
    RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, o);
    benchmark::DoNotOptimize(r);
  }
  double err2 = 0.0, iters = 0.0;
  for (const auto& s : sc) {
    const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, o);
    const double e = test::homographyTruthError(r.cHk, s) / cam.maxAnglePerPixel();
    err2 += e * e;
    iters += r.iterations;
  }
  state.counters["truth_px"] = std::sqrt(err2 / sc.size());
  state.counters["samples"] = iters / sc.size();
  state.SetLabel(cata ? "catadioptric rays" : "perspective rays");
}
BENCHMARK(BM_RayHomographyRansac)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void toPoints(const PlanarScene& s, std::vector<cv::Point2f>& kp, std::vector<cv::Point2f>& cp) {
  kp.clear();
  cp.clear();
  for (std::size_t i = 0; i < s.key_px.size(); ++i) {
    kp.emplace_back(static_cast<float>(s.key_px[i].x()), static_cast<float>(s.key_px[i].y()));
    cp.emplace_back(static_cast<float>(s.cur_px[i].x()), static_cast<float>(s.cur_px[i].y()));
  }
}

Eigen::Matrix3d pixelToRayHomography(const cv::Mat& h, const RefCamera& cam) {
  Eigen::Matrix3d hp, k;
  cv::cv2eigen(h, hp);
  k << cam.g, 0, cam.u0, 0, cam.g, cam.v0, 0, 0, 1;
  return k.inverse() * hp * k;
}

void BM_OpenCvFindHomographyRansac(benchmark::State& state) {
  const auto& sc = scenes(false);
  const RefCamera cam = RefCamera::perspective();
  std::vector<std::vector<cv::Point2f>> kps(sc.size()), cps(sc.size());
  for (std::size_t j = 0; j < sc.size(); ++j) toPoints(sc[j], kps[j], cps[j]);
  std::size_t i = 0;
  cv::Mat mask;
  for (auto _ : state) {
    const std::size_t j = i++ % sc.size();
    cv::Mat h = cv::findHomography(kps[j], cps[j], cv::RANSAC, kThresholdPx, mask, kMaxIterations, kConfidence);
    benchmark::DoNotOptimize(h);
  }
  double err2 = 0.0;
  for (std::size_t j = 0; j < sc.size(); ++j) {
    const cv::Mat h = cv::findHomography(kps[j], cps[j], cv::RANSAC, kThresholdPx, mask, kMaxIterations, kConfidence);
    const double e = test::homographyTruthError(pixelToRayHomography(h, cam), sc[j]) / cam.maxAnglePerPixel();
    err2 += e * e;
  }
  state.counters["truth_px"] = std::sqrt(err2 / sc.size());
  state.SetLabel("perspective pixels, same data");
}
BENCHMARK(BM_OpenCvFindHomographyRansac)->Unit(benchmark::kMicrosecond);

void BM_VispHomographyRansac(benchmark::State& state) {
  const auto& sc = scenes(false);
  const RefCamera cam = RefCamera::perspective();
  VispHomographyOptions o;
  o.threshold = kThresholdPx / cam.g;
  std::size_t i = 0;
  for (auto _ : state) {
    const PlanarScene& s = sc[i++ % sc.size()];
    VispHomographyResult r = estimateHomographyVispFromRays(s.cur_rays, s.key_rays, o);
    benchmark::DoNotOptimize(r);
  }
  double err2 = 0.0;
  for (const auto& s : sc) {
    const VispHomographyResult r = estimateHomographyVispFromRays(s.cur_rays, s.key_rays, o);
    const double e = test::homographyTruthError(r.cHk, s) / cam.maxAnglePerPixel();
    err2 += e * e;
  }
  state.counters["truth_px"] = std::sqrt(err2 / sc.size());
  state.SetLabel("perspective, same data");
}
BENCHMARK(BM_VispHomographyRansac)->Unit(benchmark::kMicrosecond);

/// Inlier pairs and estimated H of the first perspective / catadioptric scene.
struct StateInput {
  Eigen::Matrix3d cHk;
  std::vector<Eigen::Vector3d> key, cur;
  PlanarStateOptions options;
};

vpHomogeneousMatrix toVisp(const test::Pose& p) {
  vpHomogeneousMatrix m;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) m[i][j] = p.R(i, j);
    m[i][3] = p.t(i);
  }
  return m;
}

StateInput stateInput(bool cata) {
  // A robot 1 m behind the key pose, 0.3 m to the left, turned by 10 deg; wall ahead.
  const test::Pose rMc = cata ? test::catadioptricHandEye() : test::perspectiveHandEye();
  SceneSpec spec = cata ? catadioptricSpec(7) : perspectiveSpec(7);
  const test::Pose rkMrc = test::planarPose(-1.0, 0.3, 10 * kDeg);
  spec.cMk = (rMc.inverse() * rkMrc * rMc).inverse();
  const Eigen::Vector3d n_r = Eigen::Vector3d::UnitX();
  const double d_r = 4.0;
  spec.nk = rMc.R.transpose() * n_r;
  spec.dk = d_r - n_r.dot(rMc.t);
  const PlanarScene s = test::makePlanarScene(spec);
  const RayHomographyResult r = estimateRayHomography(s.cur_rays, s.key_rays, rayOptions(spec.camera));
  StateInput in;
  in.cHk = r.cHk;
  for (std::size_t i = 0; i < r.inliers.size(); ++i) {
    if (!r.inliers[i]) continue;
    in.key.push_back(s.key_rays[i]);
    in.cur.push_back(s.cur_rays[i]);
  }
  in.options.rMc = toVisp(rMc);
  in.options.dk = spec.dk;
  in.options.previous_normal_k = spec.nk;
  return in;
}

void BM_DecomposeHomography(benchmark::State& state) {
  const StateInput in = stateInput(false);
  for (auto _ : state) {
    auto sols = decomposeHomography(in.cHk);
    benchmark::DoNotOptimize(sols);
  }
  state.SetLabel("ViSP computeDisplacement, 4 solutions");
}
BENCHMARK(BM_DecomposeHomography)->Unit(benchmark::kMicrosecond);

void BM_DecomposeHomographyClosedForm(benchmark::State& state) {
  const StateInput in = stateInput(false);
  for (auto _ : state) {
    auto sols = decomposeHomographyClosedForm(in.cHk);
    benchmark::DoNotOptimize(sols);
  }
}
BENCHMARK(BM_DecomposeHomographyClosedForm)->Unit(benchmark::kMicrosecond);

void BM_OpenCvDecomposeHomographyMat(benchmark::State& state) {
  const StateInput in = stateInput(false);
  cv::Mat h;
  cv::eigen2cv(in.cHk, h);
  const cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  std::vector<cv::Mat> rs, ts, ns;
  for (auto _ : state) {
    const int n = cv::decomposeHomographyMat(h, k, rs, ts, ns);
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_OpenCvDecomposeHomographyMat)->Unit(benchmark::kMicrosecond);

/// Decomposition + selection (+ planar refinement) + state extraction on the inliers.
/// Args: catadioptric; 0 decomposition only, 1 planar refinement with a free
/// normal, 2 planar refinement with the known (teach-time) normal.
void BM_PlanarState(benchmark::State& state) {
  StateInput in = stateInput(state.range(0) != 0);
  in.options.refine_planar = state.range(1) != 0;
  in.options.fix_normal = state.range(1) == 2;
  for (auto _ : state) {
    PlanarStateEstimate e = estimatePlanarState(in.cHk, in.key, in.cur, in.options);
    benchmark::DoNotOptimize(e);
  }
  const PlanarStateEstimate e = estimatePlanarState(in.cHk, in.key, in.cur, in.options);
  state.counters["inliers"] = static_cast<double>(in.key.size());
  state.counters["err_y_mm"] = 1e3 * std::abs(e.state.y - 0.3);
  state.counters["err_theta_deg"] = std::abs(e.state.theta - 10 * kDeg) / kDeg;
  state.SetLabel(std::string(state.range(0) ? "catadioptric" : "perspective") +
                 (state.range(1) == 0   ? ", decomposition only"
                  : state.range(1) == 1 ? ", planar refinement, free normal"
                                        : ", planar refinement, known normal"));
}
BENCHMARK(BM_PlanarState)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
