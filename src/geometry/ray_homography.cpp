#include "vmnav/geometry/ray_homography.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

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
/// Damped least-squares iterations per refinement round.
constexpr int kLmIterations = 6;
/// Smallest eigenvalue gap (second smallest / largest eigenvalue of the
/// conditioned DLT normal matrix) for a well-conditioned estimate.
constexpr double kMinNullGap = 1e-7;

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

bool finiteRay(const Eigen::Vector3d& v) { return v.allFinite() && v.squaredNorm() > 1e-24; }

/// Linear conditioning of a ray set: T = M^{-1/2}, M the second moment of the
/// rays, so that the conditioned rays have an isotropic second moment (the
/// sphere counterpart of the usual image-point normalization; valid for any sign of z).
struct Conditioner {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d T_inv = Eigen::Matrix3d::Identity();
  double min_eigen = 0.0;  ///< smallest eigenvalue of M (rad^2 of spread)
};

Conditioner makeConditioner(const std::vector<Eigen::Vector3d>& rays, const std::vector<int>& idx) {
  Conditioner c;
  if (idx.empty()) return c;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (int i : idx) m.noalias() += rays[i] * rays[i].transpose();
  m /= static_cast<double>(idx.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
  Eigen::Vector3d ev = es.eigenvalues();
  c.min_eigen = std::max(0.0, ev(0));
  const double floor_ev = std::max(ev(2), 1e-12) * 1e-6;
  Eigen::Vector3d s, s_inv;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max(ev(k), floor_ev);
    s(k) = 1.0 / std::sqrt(e);
    s_inv(k) = std::sqrt(e);
  }
  const Eigen::Matrix3d& v = es.eigenvectors();
  c.T = v * s.asDiagonal() * v.transpose();
  c.T_inv = v * s_inv.asDiagonal() * v.transpose();
  return c;
}

/// Adds `m ⊗ (k k^T)` to a 9x9 accumulator (row-major vec(H) ordering): the
/// structure of both the DLT normal matrix, `([c]x^T [c]x) ⊗ (k k^T)`, and the
/// Gauss–Newton matrix of the angular refinement.
inline void addKronecker(Mat9& acc, const Eigen::Matrix3d& m, const Eigen::Vector3d& k) {
  const Eigen::Matrix3d kk = k * k.transpose();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) acc.block<3, 3>(3 * a, 3 * b).noalias() += m(a, b) * kk;
}

Eigen::Matrix3d fromVec(const Vec9& h) {
  Eigen::Matrix3d m;
  m << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  return m;
}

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

/// Normalized DLT on a set of pairs (all three cross-product rows). Returns H in
/// the original ray space (sign arbitrary) and the null-space gap.
bool dltOnSet(const std::vector<Eigen::Vector3d>& cur, const std::vector<Eigen::Vector3d>& key,
              const std::vector<int>& idx, Eigen::Matrix3d& h_out, double& null_gap) {
  if (idx.size() < static_cast<std::size_t>(kSampleSize)) return false;
  const Conditioner cc = makeConditioner(cur, idx);
  const Conditioner ck = makeConditioner(key, idx);
  Mat9 ata = Mat9::Zero();
  for (int i : idx) {
    const Eigen::Vector3d c = (cc.T * cur[i]).normalized();
    const Eigen::Vector3d k = (ck.T * key[i]).normalized();
    // Rows of c x (H k) = ([c]x ⊗ k^T) vec(H): normal matrix (I - c c^T) ⊗ k k^T.
    addKronecker(ata, Eigen::Matrix3d::Identity() - c * c.transpose(), k);
  }
  Eigen::SelfAdjointEigenSolver<Mat9> es(ata);
  if (es.info() != Eigen::Success) return false;
  const Vec9 h = es.eigenvectors().col(0);
  const double top = std::max(es.eigenvalues()(8), 1e-300);
  null_gap = es.eigenvalues()(1) / top;
  const Eigen::Matrix3d hc = fromVec(h);
  Eigen::Matrix3d hh = cc.T_inv * hc * ck.T;
  const double n = hh.norm();
  if (!(n > 0.0) || !hh.allFinite()) return false;
  h_out = hh / n;
  return true;
}

/// Makes most of `idx` map with a positive dot product.
void orientSign(Eigen::Matrix3d& h, const std::vector<Eigen::Vector3d>& cur, const std::vector<Eigen::Vector3d>& key,
                const std::vector<int>& idx) {
  int pos = 0;
  for (int i : idx) pos += cur[i].dot(h * key[i]) > 0.0 ? 1 : 0;
  if (2 * pos < static_cast<int>(idx.size())) h = -h;
}

/// Sum of squared tangent-plane residuals (≈ sin^2 of the angles) of a signed H.
double angularCost(const Eigen::Matrix3d& h, const std::vector<Eigen::Vector3d>& cur,
                   const std::vector<Eigen::Vector3d>& key, const std::vector<int>& idx) {
  double cost = 0.0;
  for (int i : idx) {
    const Eigen::Vector3d y = h * key[i];
    const double n = y.norm();
    if (!(n > 0.0)) {
      cost += 4.0;
      continue;
    }
    const Eigen::Vector3d u = y / n;
    cost += (u - cur[i]).squaredNorm();  // chord^2 = 4 sin^2(angle/2), sign-aware
  }
  return cost;
}

/// Damped least squares on the chord residual `normalize(H k) - c` over a fixed
/// inlier set; H kept at unit Frobenius norm. Returns the refined H.
Eigen::Matrix3d refineLm(const Eigen::Matrix3d& h0, const std::vector<Eigen::Vector3d>& cur,
                         const std::vector<Eigen::Vector3d>& key, const std::vector<int>& idx) {
  Eigen::Matrix3d h = h0 / h0.norm();
  double cost = angularCost(h, cur, key, idx);
  double lambda = 1e-3;
  for (int it = 0; it < kLmIterations; ++it) {
    Mat9 jtj = Mat9::Zero();
    Vec9 jtr = Vec9::Zero();
    for (int i : idx) {
      const Eigen::Vector3d& k = key[i];
      const Eigen::Vector3d y = h * k;
      const double n2 = y.squaredNorm();
      if (!(n2 > 0.0)) continue;
      const double n = std::sqrt(n2);
      const Eigen::Vector3d u = y / n;
      const Eigen::Vector3d r = u - cur[i];
      // J = P (I3 ⊗ k^T) with P = (I - u u^T) / |y| symmetric idempotent up to
      // scale: J^T J = (P^T P) ⊗ k k^T, J^T r = (P r) ⊗ k.
      const Eigen::Matrix3d ptp = (Eigen::Matrix3d::Identity() - u * u.transpose()) / n2;
      addKronecker(jtj, ptp, k);
      const Eigen::Vector3d pr = (r - u * u.dot(r)) / n;
      for (int a = 0; a < 3; ++a) jtr.segment<3>(3 * a).noalias() += pr(a) * k;
    }
    // The scale direction (h itself) is a null direction of J; pin it.
    Vec9 hv;
    hv << h(0, 0), h(0, 1), h(0, 2), h(1, 0), h(1, 1), h(1, 2), h(2, 0), h(2, 1), h(2, 2);
    jtj.noalias() += hv * hv.transpose();
    bool improved = false;
    for (int attempt = 0; attempt < 6; ++attempt) {
      Mat9 a = jtj;
      a.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      const Vec9 delta = a.ldlt().solve(-jtr);
      if (!delta.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      Eigen::Matrix3d hn = h + fromVec(delta);
      const double nn = hn.norm();
      if (!(nn > 0.0)) {
        lambda *= 10.0;
        continue;
      }
      hn /= nn;
      const double cn = angularCost(hn, cur, key, idx);
      if (cn < cost) {
        const double rel = (cost - cn) / std::max(cost, 1e-300);
        h = hn;
        cost = cn;
        lambda = std::max(lambda * 0.1, 1e-9);
        improved = true;
        if (rel < 1e-8) it = kLmIterations;  // converged
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }
  return h;
}

/// Smallest eigenvalue of the second moment of the rays, as an angle (rad).
double raySpread(const std::vector<Eigen::Vector3d>& rays, const std::vector<int>& idx) {
  return std::sqrt(makeConditioner(rays, idx).min_eigen);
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

}  // namespace

void RayHomographyOptions::validate() const {
  std::ostringstream bad;
  auto add = [&bad](const std::string& field, const std::string& what) {
    if (bad.tellp() > 0) bad << "; ";
    bad << "field '" << field << "' " << what;
  };
  if (!std::isfinite(inlier_angle) || inlier_angle <= 0.0 || inlier_angle >= kPi / 2)
    add("inlier_angle", "must be in (0, pi/2) rad, got " + formatValue(inlier_angle));
  if (!std::isfinite(confidence) || confidence <= 0.0 || confidence >= 1.0)
    add("confidence", "must be in (0, 1), got " + formatValue(confidence));
  if (max_iterations < 1) add("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  if (min_inliers < kSampleSize)
    add("min_inliers", "must be >= 4, got " + std::to_string(min_inliers));
  if (!std::isfinite(min_spread) || min_spread < 0.0)
    add("min_spread", "must be finite and >= 0 rad, got " + formatValue(min_spread));
  if (bad.tellp() > 0) throw InputError("RayHomographyOptions: " + bad.str());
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
  const std::size_t n = cur_in.size();
  res.inliers.assign(n, 0);

  // Unit rays; invalid pairs never take part.
  std::vector<Eigen::Vector3d> cur(n), key(n);
  std::vector<int> valid;
  valid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (finiteRay(cur_in[i]) && finiteRay(key_in[i])) {
      cur[i] = cur_in[i].normalized();
      key[i] = key_in[i].normalized();
      valid.push_back(static_cast<int>(i));
    } else {
      cur[i].setZero();
      key[i].setZero();
    }
  }
  if (valid.size() < static_cast<std::size_t>(std::max(kSampleSize, options.min_inliers))) {
    res.reason = "too few valid correspondences: " + std::to_string(valid.size()) + " < " +
                 std::to_string(std::max(kSampleSize, options.min_inliers));
    return res;
  }

  const double cos_thr = std::cos(options.inlier_angle);
  const double cos2_thr = cos_thr * cos_thr;
  const double sin2_thr = 1.0 - cos2_thr;

  // Conditioning of the whole set, used by the minimal solver.
  const Conditioner cc = makeConditioner(cur, valid);
  const Conditioner ck = makeConditioner(key, valid);
  std::vector<Eigen::Vector3d> cur_c(n, Eigen::Vector3d::Zero()), key_c(n, Eigen::Vector3d::Zero());
  for (int i : valid) {
    cur_c[i] = (cc.T * cur[i]).normalized();
    key_c[i] = (ck.T * key[i]).normalized();
  }

  const PackedRays packed(cur, key, valid);
  std::mt19937_64 rng(options.seed);
  const std::uint64_t nv = valid.size();
  Eigen::Matrix3d best_h = Eigen::Matrix3d::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  int best_inliers = 0;
  int needed = options.max_iterations;
  int iterations = 0;
  int degenerate = 0;
  const long max_degenerate = static_cast<long>(kMaxDegenerateFactor) * options.max_iterations;
  std::array<int, 4> sample{};
  std::array<Eigen::Vector3d, 4> sc, sk;
  while (iterations < needed && degenerate < max_degenerate) {
    // Four distinct indices.
    for (int j = 0; j < kSampleSize; ++j) {
      bool dup;
      do {
        sample[j] = valid[detail::uniformIndex(rng, nv)];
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
    for (int j = 0; j < kSampleSize; ++j) pos += cur[sample[j]].dot(h * key[sample[j]]) > 0.0 ? 1 : 0;
    ++iterations;
    if (pos != 0 && pos != kSampleSize) continue;
    if (pos == 0) h = -h;
    int sign = 1, inl = 0;
    const double cost = scoreHypothesis(h, packed, sin2_thr, cos2_thr, sign, inl, best_cost);
    if (cost < best_cost) {
      best_cost = cost;
      best_h = sign > 0 ? h : Eigen::Matrix3d(-h);
      best_inliers = inl;
      needed = std::min(options.max_iterations,
                        requiredIterations(static_cast<double>(inl) / static_cast<double>(nv), options.confidence,
                                           options.max_iterations));
    }
  }
  res.iterations = iterations;
  if (best_inliers < kSampleSize) {
    res.reason = iterations == 0 ? "every sample was degenerate (rays nearly on one great circle)"
                                 : "no consistent homography found";
    return res;
  }

  Eigen::Matrix3d h = best_h / best_h.norm();
  std::vector<int> inl = selectInliers(h, cur, key, valid, cos2_thr);
  int sign_unused = 1, count_unused = 0;
  double cost = scoreHypothesis(h, packed, sin2_thr, cos2_thr, sign_unused, count_unused);
  // Null-space gap of the DLT on `gap_set` (reused when the final inliers are that set).
  double gap = 0.0;
  bool have_gap = false;
  std::vector<int> gap_set;
  if (options.refine) {
    for (int round = 0; round < kRefineRounds && inl.size() >= static_cast<std::size_t>(kSampleSize); ++round) {
      // First round: normalized DLT on the RANSAC inliers; later rounds continue
      // the angular refinement from the current estimate on the re-selected set.
      Eigen::Matrix3d hr = h;
      if (round == 0) {
        double round_gap = 0.0;
        if (!dltOnSet(cur, key, inl, hr, round_gap)) break;
        gap = round_gap;
        gap_set = inl;
        have_gap = true;
        orientSign(hr, cur, key, inl);
      }
      hr = refineLm(hr, cur, key, inl);
      int sign = 1, count = 0;
      const double c = scoreHypothesis(hr, packed, sin2_thr, cos2_thr, sign, count);
      if (sign < 0) hr = -hr;
      if (!(c <= cost) || !hr.allFinite()) break;  // not better: keep the previous estimate
      h = hr;
      cost = c;
      std::vector<int> next = selectInliers(h, cur, key, valid, cos2_thr);
      const bool same = next == inl;
      inl = std::move(next);
      if (same) break;
    }
  }

  // Normalize det to +1 (keeping the oriented sign).
  const double det = h.determinant();
  if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) {
    res.reason = "singular homography";
    return res;
  }
  h /= std::cbrt(std::abs(det));
  res.cHk = h;
  res.num_inliers = static_cast<int>(inl.size());
  double sum2 = 0.0;
  for (int i : inl) {
    res.inliers[i] = 1;
    const double a = rayHomographyResidual(h, cur[i], key[i]);
    sum2 += a * a;
  }
  res.rms_angle = inl.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(inl.size()));
  res.spread = std::min(raySpread(cur, inl), raySpread(key, inl));
  if (!have_gap || gap_set != inl) {
    Eigen::Matrix3d unused;
    have_gap = dltOnSet(cur, key, inl, unused, gap);
  }
  const bool gap_ok = have_gap && gap >= kMinNullGap;
  res.well_conditioned = res.num_inliers >= options.min_inliers && res.spread >= options.min_spread && gap_ok;
  if (res.num_inliers < options.min_inliers) {
    res.reason = "too few inliers: " + std::to_string(res.num_inliers) + " < " + std::to_string(options.min_inliers);
    return res;
  }
  if (det < 0.0) {
    res.reason = "non-physical homography: negative determinant (views on opposite sides of the plane)";
    return res;
  }
  res.ok = true;
  return res;
}

}  // namespace vmnav
