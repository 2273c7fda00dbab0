#include "geometry/ray_homography_fit_internal.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace vmnav {
namespace geometry_internal {
namespace {

constexpr int kSampleSize = 4;
/// Damped least-squares iterations per refinement round.
constexpr int kLmIterations = 6;

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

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

}  // namespace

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

}  // namespace geometry_internal
}  // namespace vmnav
