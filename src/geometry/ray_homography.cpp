#include "vmnav/geometry/ray_homography.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "core/option_errors_internal.h"
#include "geometry/ray_homography_fit_internal.h"
#include "geometry/uniform_index_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {
namespace {

constexpr int kSampleSize = 4;
constexpr double kPi = 3.14159265358979323846;
/// Minimal |det| of three conditioned unit rays of a sample (volume of the
/// parallelepiped): below, the three rays are nearly on one great circle.
constexpr double kMinSampleVolume = 1e-4;
/// Relative rank threshold of the 8x9 minimal system.
/// Samples that may be rejected as degenerate, per allowed iteration.
constexpr int kMaxDegenerateFactor = 10;
/// Inlier re-selection rounds of the refinement.
constexpr int kRefineRounds = 4;
/// Smallest eigenvalue gap (second smallest / largest eigenvalue of the
/// conditioned DLT normal matrix) for a well-conditioned estimate.
constexpr double kMinNullGap = 1e-7;

using geometry_internal::Conditioner;
using geometry_internal::dltOnSet;
using geometry_internal::makeConditioner;
using geometry_internal::orientSign;
using geometry_internal::raySpread;
using geometry_internal::refineLm;

bool finiteRay(const Eigen::Vector3d& v) { return v.allFinite() && v.squaredNorm() > 1e-24; }

/// Minimal solver on 4 conditioned (unit) pairs by the projective-basis
/// construction: `B_k = [k1 k2 k3] diag(lambda)` with `lambda = [k1 k2 k3]^-1 k4`
/// maps the canonical frame onto the key rays, `B_c` likewise, `H = B_c B_k^-1`.
/// Rejects samples with three rays nearly on one great circle (collinear image
/// points: a small triple volume) and samples whose rays cannot all map with the
/// same orientation. `h_cond` maps key to current rays with positive scales.
bool solveMinimal(const std::array<Eigen::Vector3d, 4>& cc, const std::array<Eigen::Vector3d, 4>& kk,
                  Eigen::Matrix3d& h_cond) {
  // Triple volumes: v[i] = det of the three rays other than i (sign included).
  auto volumes = [](const std::array<Eigen::Vector3d, 4>& r, double v[4]) {
    v[3] = r[0].dot(r[1].cross(r[2]));
    v[0] = r[3].dot(r[1].cross(r[2]));  // det(r3, r1, r2) = det(r1, r2, r3 -> r0 replaced by r3)
    v[1] = r[0].dot(r[3].cross(r[2]));
    v[2] = r[0].dot(r[1].cross(r[3]));
  };
  double vk[4], vc[4];
  volumes(kk, vk);
  volumes(cc, vc);
  for (int i = 0; i < 4; ++i)
    if (!(std::abs(vk[i]) > kMinSampleVolume) || !(std::abs(vc[i]) > kMinSampleVolume)) return false;
  // lambda_i = v[i] / v[3] (Cramer); H k_i = (mu_i / lambda_i) c_i, H k4 = c4.
  Eigen::Matrix3d bk, bc;
  for (int i = 0; i < 3; ++i) {
    const double lk = vk[i] / vk[3], lc = vc[i] / vc[3];
    if (!(lc / lk > 0.0)) return false;  // orientations inconsistent: no oriented homography
    bk.col(i) = lk * kk[i];
    bc.col(i) = lc * cc[i];
  }
  // bk^-1 from its adjugate.
  Eigen::Matrix3d adj;
  adj.row(0) = bk.col(1).cross(bk.col(2));
  adj.row(1) = bk.col(2).cross(bk.col(0));
  adj.row(2) = bk.col(0).cross(bk.col(1));
  const double det = bk.col(0).dot(adj.row(0));
  if (!(std::abs(det) > 0.0)) return false;
  h_cond = bc * adj / det;
  const double n = h_cond.norm();
  if (!(n > 0.0) || !h_cond.allFinite()) return false;
  h_cond /= n;
  return true;
}

/// The valid pairs packed as structure-of-arrays for fast scoring.
struct PackedRays {
  std::vector<double> kx, ky, kz, cx, cy, cz;
  explicit PackedRays(const std::vector<Eigen::Vector3d>& cur, const std::vector<Eigen::Vector3d>& key,
                      const std::vector<int>& valid) {
    const std::size_t n = valid.size();
    for (auto* v : {&kx, &ky, &kz, &cx, &cy, &cz}) v->resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Vector3d& k = key[valid[j]];
      const Eigen::Vector3d& c = cur[valid[j]];
      kx[j] = k.x();
      ky[j] = k.y();
      kz[j] = k.z();
      cx[j] = c.x();
      cy[j] = c.y();
      cz[j] = c.z();
    }
  }
};

/// Scores a hypothesis (MSAC, truncated at the threshold) for both signs of H.
/// Returns the cost of the better sign and sets `sign` (+1/-1) and the inlier
/// count. Stops early (returning +inf) once both signs exceed `bail_cost`.
double scoreHypothesis(const Eigen::Matrix3d& h, const PackedRays& p, double sin2_thr, double cos2_thr, int& sign,
                       int& num_inliers, double bail_cost = std::numeric_limits<double>::infinity()) {
  double cost_pos = 0.0, cost_neg = 0.0;
  int n_pos = 0, n_neg = 0;
  const double h00 = h(0, 0), h01 = h(0, 1), h02 = h(0, 2), h10 = h(1, 0), h11 = h(1, 1), h12 = h(1, 2),
               h20 = h(2, 0), h21 = h(2, 1), h22 = h(2, 2);
  const std::size_t n = p.kx.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double kx = p.kx[j], ky = p.ky[j], kz = p.kz[j];
    const double y0 = h00 * kx + h01 * ky + h02 * kz;
    const double y1 = h10 * kx + h11 * ky + h12 * kz;
    const double y2 = h20 * kx + h21 * ky + h22 * kz;
    const double c = p.cx[j] * y0 + p.cy[j] * y1 + p.cz[j] * y2;
    const double n2 = y0 * y0 + y1 * y1 + y2 * y2;
    const double c2 = c * c;
    const bool in = c2 > cos2_thr * n2 && n2 > 0.0;
    const double s2 = in ? std::max(0.0, 1.0 - c2 / n2) : sin2_thr;
    const bool pos = in && c > 0.0, neg = in && c < 0.0;
    cost_pos += pos ? s2 : sin2_thr;
    cost_neg += neg ? s2 : sin2_thr;
    n_pos += pos;
    n_neg += neg;
    if ((j & 15) == 15 && cost_pos > bail_cost && cost_neg > bail_cost) {
      sign = 1;
      num_inliers = 0;
      return std::numeric_limits<double>::infinity();
    }
  }
  if (n_pos >= n_neg) {
    sign = 1;
    num_inliers = n_pos;
    return cost_pos;
  }
  sign = -1;
  num_inliers = n_neg;
  return cost_neg;
}

/// Inliers of a signed H (positive dot and angle below the threshold).
std::vector<int> selectInliers(const Eigen::Matrix3d& h, const std::vector<Eigen::Vector3d>& cur,
                               const std::vector<Eigen::Vector3d>& key, const std::vector<int>& valid,
                               double cos2_thr) {
  std::vector<int> out;
  out.reserve(valid.size());
  for (int i : valid) {
    const Eigen::Vector3d y = h * key[i];
    const double c = cur[i].dot(y);
    const double n2 = y.squaredNorm();
    if (c > 0.0 && c * c > cos2_thr * n2) out.push_back(i);
  }
  return out;
}

int requiredIterations(double inlier_ratio, double confidence, int max_iterations) {
  if (inlier_ratio <= 0.0) return max_iterations;
  const double w4 = std::pow(std::min(inlier_ratio, 1.0), kSampleSize);
  if (w4 >= 1.0 - 1e-12) return 1;
  const double num = std::log(1.0 - confidence);
  const double den = std::log(1.0 - w4);
  if (!(den < 0.0)) return max_iterations;
  const double n = std::ceil(num / den);
  if (!(n < static_cast<double>(max_iterations))) return max_iterations;
  return std::max(1, static_cast<int>(n));
}

/// Unit rays of the valid pairs (finite, non-zero; the others are zero and never
/// take part), and the indices of those pairs.
struct UnitPairs {
  std::vector<Eigen::Vector3d> cur, key;
  std::vector<int> valid;
};

UnitPairs unitPairs(const std::vector<Eigen::Vector3d>& cur_in, const std::vector<Eigen::Vector3d>& key_in) {
  const std::size_t n = cur_in.size();
  UnitPairs p;
  p.cur.resize(n);
  p.key.resize(n);
  p.valid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (finiteRay(cur_in[i]) && finiteRay(key_in[i])) {
      p.cur[i] = cur_in[i].normalized();
      p.key[i] = key_in[i].normalized();
      p.valid.push_back(static_cast<int>(i));
    } else {
      p.cur[i].setZero();
      p.key[i].setZero();
    }
  }
  return p;
}

/// The angular inlier threshold as squared cosine and sine.
struct Thresholds {
  double cos2 = 0.0, sin2 = 0.0;
};

/// The best RANSAC hypothesis, signed, and the samples drawn.
struct Hypothesis {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  int inliers = 0;
  int iterations = 0;
};

/// Seeded RANSAC on 4-pair samples, MSAC scoring, adaptive iteration count.
Hypothesis ransac(const UnitPairs& p, const PackedRays& packed, const Thresholds& thr,
                  const RayHomographyOptions& options) {
  const std::size_t n = p.cur.size();
  // Conditioning of the whole set, used by the minimal solver.
  const Conditioner cc = makeConditioner(p.cur, p.valid);
  const Conditioner ck = makeConditioner(p.key, p.valid);
  std::vector<Eigen::Vector3d> cur_c(n, Eigen::Vector3d::Zero()), key_c(n, Eigen::Vector3d::Zero());
  for (int i : p.valid) {
    cur_c[i] = (cc.T * p.cur[i]).normalized();
    key_c[i] = (ck.T * p.key[i]).normalized();
  }
  std::mt19937_64 rng(options.seed);
  const std::uint64_t nv = p.valid.size();
  Hypothesis best;
  double best_cost = std::numeric_limits<double>::infinity();
  int needed = options.max_iterations;
  int degenerate = 0;
  const long max_degenerate = static_cast<long>(kMaxDegenerateFactor) * options.max_iterations;
  std::array<int, 4> sample{};
  std::array<Eigen::Vector3d, 4> sc, sk;
  while (best.iterations < needed && degenerate < max_degenerate) {
    // Four distinct indices.
    for (int j = 0; j < kSampleSize; ++j) {
      bool dup;
      do {
        sample[j] = p.valid[detail::uniformIndex(rng, nv)];
        dup = false;
        for (int q = 0; q < j; ++q) dup = dup || sample[q] == sample[j];
      } while (dup);
    }
    for (int j = 0; j < kSampleSize; ++j) {
      sc[j] = cur_c[sample[j]];
      sk[j] = key_c[sample[j]];
    }
    Eigen::Matrix3d hc;
    if (!solveMinimal(sc, sk, hc)) {
      ++degenerate;
      continue;
    }
    Eigen::Matrix3d h = cc.T_inv * hc * ck.T;
    // Oriented constraint: the four sample rays must map with one sign.
    int pos = 0;
    for (int j = 0; j < kSampleSize; ++j) pos += p.cur[sample[j]].dot(h * p.key[sample[j]]) > 0.0 ? 1 : 0;
    ++best.iterations;
    if (pos != 0 && pos != kSampleSize) continue;
    if (pos == 0) h = -h;
    int sign = 1, inl = 0;
    const double cost = scoreHypothesis(h, packed, thr.sin2, thr.cos2, sign, inl, best_cost);
    if (cost < best_cost) {
      best_cost = cost;
      best.h = sign > 0 ? h : Eigen::Matrix3d(-h);
      best.inliers = inl;
      needed = std::min(options.max_iterations,
                        requiredIterations(static_cast<double>(inl) / static_cast<double>(nv), options.confidence,
                                           options.max_iterations));
    }
  }
  return best;
}

/// The estimate after refinement, its inliers, and the DLT null-space gap on
/// `gap_set` (reused when the final inliers are that set).
struct Refined {
  Eigen::Matrix3d h;
  std::vector<int> inliers;
  double gap = 0.0;
  bool have_gap = false;
  std::vector<int> gap_set;
};

/// Normalized DLT on the RANSAC inliers, then rounds of angular refinement on the
/// re-selected inliers while the score improves.
Refined refine(const Eigen::Matrix3d& best_h, const UnitPairs& p, const PackedRays& packed, const Thresholds& thr,
               const RayHomographyOptions& options) {
  Refined r;
  r.h = best_h / best_h.norm();
  r.inliers = selectInliers(r.h, p.cur, p.key, p.valid, thr.cos2);
  int sign_unused = 1, count_unused = 0;
  double cost = scoreHypothesis(r.h, packed, thr.sin2, thr.cos2, sign_unused, count_unused);
  if (!options.refine) return r;
  for (int round = 0; round < kRefineRounds && r.inliers.size() >= static_cast<std::size_t>(kSampleSize); ++round) {
    // First round: normalized DLT on the RANSAC inliers; later rounds continue
    // the angular refinement from the current estimate on the re-selected set.
    Eigen::Matrix3d hr = r.h;
    if (round == 0) {
      double round_gap = 0.0;
      if (!dltOnSet(p.cur, p.key, r.inliers, hr, round_gap)) break;
      r.gap = round_gap;
      r.gap_set = r.inliers;
      r.have_gap = true;
      orientSign(hr, p.cur, p.key, r.inliers);
    }
    hr = refineLm(hr, p.cur, p.key, r.inliers);
    int sign = 1, count = 0;
    const double c = scoreHypothesis(hr, packed, thr.sin2, thr.cos2, sign, count);
    if (sign < 0) hr = -hr;
    if (!(c <= cost) || !hr.allFinite()) break;  // not better: keep the previous estimate
    r.h = hr;
    cost = c;
    std::vector<int> next = selectInliers(r.h, p.cur, p.key, p.valid, thr.cos2);
    const bool same = next == r.inliers;
    r.inliers = std::move(next);
    if (same) break;
  }
  return r;
}

/// Fills `res` from the refined estimate: det normalized to +1 (keeping the
/// oriented sign), inliers, residuals, spread, conditioning and the verdict.
void conclude(Refined& r, const UnitPairs& p, const RayHomographyOptions& options, RayHomographyResult& res) {
  Eigen::Matrix3d h = r.h;
  const std::vector<int>& inl = r.inliers;
  const double det = h.determinant();
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) {
    res.reason = "singular homography";
    return;
  }
  h /= std::cbrt(std::abs(det));
  res.cHk = h;
  res.num_inliers = static_cast<int>(inl.size());
  double sum2 = 0.0;
  for (int i : inl) {
    res.inliers[i] = 1;
    const double a = rayHomographyResidual(h, p.cur[i], p.key[i]);
    sum2 += a * a;
  }
  res.rms_angle = inl.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(inl.size()));
  res.spread = std::min(raySpread(p.cur, inl), raySpread(p.key, inl));
  if (!r.have_gap || r.gap_set != inl) {
    Eigen::Matrix3d unused;
    r.have_gap = dltOnSet(p.cur, p.key, inl, unused, r.gap);
  }
  const bool gap_ok = r.have_gap && r.gap >= kMinNullGap;
  res.well_conditioned = res.num_inliers >= options.min_inliers && res.spread >= options.min_spread && gap_ok;
  if (res.num_inliers < options.min_inliers) {
    res.reason = "too few inliers: " + std::to_string(res.num_inliers) + " < " + std::to_string(options.min_inliers);
    return;
  }
  if (det < 0.0) {
    res.reason = "non-physical homography: negative determinant (views on opposite sides of the plane)";
    return;
  }
  res.ok = true;
}

}  // namespace

void RayHomographyOptions::validate() const {
  internal::OptionErrors e("RayHomographyOptions");
  e.require(std::isfinite(inlier_angle) && inlier_angle > 0.0 && inlier_angle < kPi / 2, "inlier_angle", inlier_angle,
            "in (0, pi/2) rad");
  e.require(std::isfinite(confidence) && confidence > 0.0 && confidence < 1.0, "confidence", confidence, "in (0, 1)");
  e.require(max_iterations >= 1, "max_iterations", max_iterations, ">= 1");
  e.require(min_inliers >= kSampleSize, "min_inliers", min_inliers, ">= 4");
  e.require(std::isfinite(min_spread) && min_spread >= 0.0, "min_spread", min_spread, "finite and >= 0 rad");
  e.throwIfAny();
}

double rayHomographyResidual(const Eigen::Matrix3d& cHk, const Eigen::Vector3d& cur, const Eigen::Vector3d& key) {
  const Eigen::Vector3d y = cHk * key;
  const double nc = cur.norm();
  const double ny = y.norm();
  if (!(nc > 0.0) || !(ny > 0.0) || !y.allFinite() || !cur.allFinite()) return kPi;
  return std::atan2(cur.cross(y).norm(), cur.dot(y));
}

RayHomographyResult estimateRayHomography(const std::vector<Eigen::Vector3d>& cur_in,
                                          const std::vector<Eigen::Vector3d>& key_in,
                                          const RayHomographyOptions& options) {
  options.validate();
  if (cur_in.size() != key_in.size())
    throw InputError("", "cur/key", "ray vectors differ in size: " + std::to_string(cur_in.size()) + " vs " +
                                        std::to_string(key_in.size()));
  RayHomographyResult res;
  res.inliers.assign(cur_in.size(), 0);
  const UnitPairs p = unitPairs(cur_in, key_in);
  if (p.valid.size() < static_cast<std::size_t>(std::max(kSampleSize, options.min_inliers))) {
    res.reason = "too few valid correspondences: " + std::to_string(p.valid.size()) + " < " +
                 std::to_string(std::max(kSampleSize, options.min_inliers));
    return res;
  }
  const double cos_thr = std::cos(options.inlier_angle);
  Thresholds thr;
  thr.cos2 = cos_thr * cos_thr;
  thr.sin2 = 1.0 - thr.cos2;
  const PackedRays packed(p.cur, p.key, p.valid);
  const Hypothesis best = ransac(p, packed, thr, options);
  res.iterations = best.iterations;
  if (best.inliers < kSampleSize) {
    res.reason = best.iterations == 0 ? "every sample was degenerate (rays nearly on one great circle)"
                                      : "no consistent homography found";
    return res;
  }
  Refined r = refine(best.h, p, packed, thr, options);
  conclude(r, p, options, res);
  return res;
}

}  // namespace vmnav
