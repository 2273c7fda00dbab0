#include "vmnav/geometry/planar_state.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <sstream>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"
#include "vmnav/core/visp_planar_pose.h"

namespace vmnav {
namespace {

bool finitePose(const vpHomogeneousMatrix& m) {
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

/// Gauss–Newton iterations of the planar refinement.
constexpr int kPlanarIterations = 6;
/// Convergence: relative cost decrease, and parameter step (rad, dimensionless).
constexpr double kPlanarRelTol = 1e-7;
constexpr double kPlanarStepTol = 1e-5;

double chordCost(const Eigen::Matrix3d& h, const std::vector<Eigen::Vector3d>& key,
                 const std::vector<Eigen::Vector3d>& cur) {
  double c = 0.0;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const Eigen::Vector3d y = h * key[i];
    const double n = y.norm();
    c += n > 0.0 ? (y / n - cur[i]).squaredNorm() : 4.0;
  }
  return c;
}

/// Refines a decomposition solution under the planar-motion model: the rotation
/// is about `a` (unit, camera frame) and the translation orthogonal to it, so
/// `H = R(theta) R0 + tau n^T` with 5 parameters (angle, 2 for tau, 2 for n),
/// minimizing the chord distance between `normalize(H k_i)` and `c_i`.
/// With `fixed_normal` non-zero the normal is kept (3 parameters).
/// `axial`: the translation's known component along `a`, over the plane's
/// distance (two rigs whose centres differ in height; 0 with one rig).
HomographySolution refinePlanar(const HomographySolution& s0, const Eigen::Vector3d& a,
                                const std::vector<Eigen::Vector3d>& key, const std::vector<Eigen::Vector3d>& cur,
                                const Eigen::Vector3d& fixed_normal, double axial) {
  const bool fix_n = fixed_normal.squaredNorm() > 0.0;
  // Start: project the solution onto planar motion.
  // Yaw of R about a: the rotation of a vector orthogonal to a.
  const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  const Eigen::Vector3d re1 = s0.cRk * e1;
  double angle = std::atan2(re1.dot(e2), re1.dot(e1));
  auto rotation = [&](double th) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(th, a).toRotationMatrix());
  };
  Eigen::Vector3d n = s0.nk.normalized();
  Eigen::Vector3d t0 = s0.ctk_over_d;
  if (fix_n) {
    // Best translation for the imposed normal: tau = (H0 - R) n.
    n = fixed_normal.normalized();
    t0 = (s0.cRk + s0.ctk_over_d * s0.nk.transpose() - rotation(angle)) * n;
  }
  Eigen::Vector2d tau(t0.dot(e1), t0.dot(e2));
  auto translation = [&](const Eigen::Vector2d& t) {
    Eigen::Vector3d v = t.x() * e1 + t.y() * e2;
    if (axial != 0.0) v += axial * a;
    return v;
  };
  auto build = [&](double th, const Eigen::Vector2d& t, const Eigen::Vector3d& nn) {
    return Eigen::Matrix3d(rotation(th) + translation(t) * nn.transpose());
  };
  Eigen::Matrix3d h = build(angle, tau, n);
  double cost = chordCost(h, key, cur);
  const double start_cost = cost;
  for (int it = 0; it < kPlanarIterations; ++it) {
    const Eigen::Matrix3d r = rotation(angle);
    const Eigen::Vector3d t = translation(tau);
    const Eigen::Vector3d b1 = n.unitOrthogonal(), b2 = n.cross(b1);
    Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> jtr = Eigen::Matrix<double, 5, 1>::Zero();
    if (fix_n) {
      // Only the first 3 parameters move: pin the normal's.
      jtj(3, 3) = jtj(4, 4) = 1.0;
    }
    // Per point, with P = (I - u u^T) / |y| and r = u - c:
    //   J = [P (a x Rk), (n.k) P e1, (n.k) P e2, (b1.k) P t, (b2.k) P t].
    // Only four projected vectors are needed; J^T J and J^T r follow from their
    // dot products (scalar code: fixed 3x5 products vectorize poorly).
    double a_jtj[5][5] = {};
    double a_jtr[5] = {};
    for (std::size_t i = 0; i < key.size(); ++i) {
      const Eigen::Vector3d& k = key[i];
      const Eigen::Vector3d rk = r * k;
      const double nk = n.dot(k);
      const Eigen::Vector3d y = rk + t * nk;
      const double ny2 = y.squaredNorm();
      if (!(ny2 > 0.0)) continue;
      const double inv = 1.0 / std::sqrt(ny2);
      const Eigen::Vector3d u = y * inv;
      const Eigen::Vector3d res = u - cur[i];
      const Eigen::Vector3d v0 = a.cross(rk);
      auto proj = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d((v - u * u.dot(v)) * inv); };
      const Eigen::Vector3d p0 = proj(v0), p1 = proj(e1), p2 = proj(e2);
      double c[5] = {1.0, nk, nk, 0.0, 0.0};
      const Eigen::Vector3d* col[5] = {&p0, &p1, &p2, nullptr, nullptr};
      Eigen::Vector3d p3;
      int np = 3;
      if (!fix_n) {
        p3 = proj(t);
        c[3] = b1.dot(k);
        c[4] = b2.dot(k);
        col[3] = col[4] = &p3;
        np = 5;
      }
      for (int q = 0; q < np; ++q) {
        a_jtr[q] += c[q] * col[q]->dot(res);
        for (int w = q; w < np; ++w) a_jtj[q][w] += c[q] * c[w] * col[q]->dot(*col[w]);
      }
    }
    for (int q = 0; q < 5; ++q) {
      jtr(q) += a_jtr[q];
      for (int w = q; w < 5; ++w) {
        jtj(q, w) += a_jtj[q][w];
        if (w != q) jtj(w, q) += a_jtj[q][w];
      }
    }
    jtj.diagonal().array() += 1e-9 * (jtj.diagonal().array() + 1e-12);
    const Eigen::Matrix<double, 5, 1> delta = jtj.ldlt().solve(-jtr);
    if (!delta.allFinite()) break;
    const double angle_n = angle + delta(0);
    const Eigen::Vector2d tau_n = tau + delta.segment<2>(1);
    const Eigen::Vector3d n_n = fix_n ? n : Eigen::Vector3d((n + delta(3) * b1 + delta(4) * b2).normalized());
    const Eigen::Matrix3d h_n = build(angle_n, tau_n, n_n);
    const double cost_n = chordCost(h_n, key, cur);
    if (!(cost_n < cost)) break;
    const bool converged = cost - cost_n < kPlanarRelTol * cost || delta.norm() < kPlanarStepTol;
    angle = angle_n;
    tau = tau_n;
    n = n_n;
    cost = cost_n;
    if (converged) break;
  }
  if (!(cost <= start_cost)) return s0;
  HomographySolution out;
  out.cRk = rotation(angle);
  out.ctk_over_d = translation(tau);
  out.nk = n;
  return out;
}

}  // namespace

void PlanarStateOptions::validate() const {
  internal::OptionErrors e("PlanarStateOptions");
  e.require(std::isfinite(dk) && dk > 0.0, "dk", dk, "finite and > 0 m");
  if (!finitePose(rMc)) {
    e.require(false, "rMc", std::string("non-finite elements"), "finite");
  } else {
    const Eigen::Matrix3d r = rotationOf(rMc);
    const double err = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
    e.require(err <= 1e-6 && r.determinant() >= 0.0, "rMc", "a rotation with |R^T R - I| = " + formatValue(err),
              "a rotation matrix");
  }
  if (key_rMc) {
    const bool finite = finitePose(*key_rMc);
    double gap = finite ? (rotationOf(*key_rMc) - rotationOf(rMc)).norm() : 0.0;
    e.require(finite && gap <= 1e-9, "key_rMc", finite ? "a rotation " + formatValue(gap) + " from rMc's" : "non-finite",
              "finite, with rMc's rotation");
  }
  e.require(previous_normal_k.allFinite(), "previous_normal_k", "(" + formatValue(previous_normal_k.x()) + ", " + formatValue(previous_normal_k.y()) + ", " + formatValue(previous_normal_k.z()) + ")", "finite");
  e.nested("selection", selection);
  e.throwIfAny();
}

PlanarState planarStateFromPose(const vpHomogeneousMatrix& rkMrc) {
  const PlanarPose p = toPlanarPose(rkMrc);
  return {p.x, p.y, p.yaw};
}

PlanarStateEstimate estimatePlanarState(const Eigen::Matrix3d& cHk, const std::vector<Eigen::Vector3d>& key_rays,
                                        const std::vector<Eigen::Vector3d>& cur_rays,
                                        const PlanarStateOptions& options) {
  options.validate();
  PlanarStateEstimate out;
  if (!cHk.allFinite()) {
    out.reason = "non-finite homography";
    return out;
  }
  const std::vector<HomographySolution> solutions = decomposeHomography(cHk);
  if (solutions.empty()) {
    out.reason = "homography cannot be decomposed (singular)";
    return out;
  }
  SolutionSelectionOptions sel = options.selection;
  // The robot's z axis seen from the camera: cRr * z_r = (rRc^T).col(2).
  const Eigen::Matrix3d rRc = rotationOf(options.rMc);
  sel.planar_axis_c = rRc.transpose().col(2);
  sel.previous_normal_k = options.previous_normal_k;
  std::optional<HomographySolution> chosen = selectHomographySolution(solutions, key_rays, cur_rays, sel);
  const bool known_normal = options.fix_normal && options.refine_planar && !options.previous_normal_k.isZero();
  if (!chosen && known_normal) {
    // Near the identity the decomposition's normals are noise and may all fail
    // the visibility test; with the normal known, refine from no motion.
    HomographySolution seed;
    seed.nk = options.previous_normal_k.normalized();
    chosen = seed;
  }
  if (!chosen) {
    out.reason = "no decomposition puts the points in front of both views";
    return out;
  }
  HomographySolution solution = *chosen;
  out.planar_error = planarMotionError(solution, sel.planar_axis_c);
  const vpHomogeneousMatrix& key_rMc = options.key_rMc ? *options.key_rMc : options.rMc;
  // The centres' height difference, along the robot's z axis (camera frame: the
  // planar axis), over the plane's distance (docs/design.md §2.11).
  const double axial = options.key_rMc ? (key_rMc[2][3] - options.rMc[2][3]) / options.dk : 0.0;
  if (options.refine_planar && key_rays.size() == cur_rays.size() && key_rays.size() >= 5) {
    std::vector<Eigen::Vector3d> key, cur;
    key.reserve(key_rays.size());
    cur.reserve(cur_rays.size());
    for (std::size_t i = 0; i < key_rays.size(); ++i) {
      if (!key_rays[i].allFinite() || !cur_rays[i].allFinite() || key_rays[i].squaredNorm() == 0.0 ||
          cur_rays[i].squaredNorm() == 0.0)
        continue;
      key.push_back(key_rays[i].normalized());
      cur.push_back(cur_rays[i].normalized());
    }
    const Eigen::Vector3d fixed =
        options.fix_normal ? Eigen::Vector3d(options.previous_normal_k) : Eigen::Vector3d::Zero();
    if (key.size() >= 5) solution = refinePlanar(solution, sel.planar_axis_c.normalized(), key, cur, fixed, axial);
  }
  out.solution = solution;
  const vpHomogeneousMatrix cMk = toVisp(solution.cRk, solution.ctk_over_d * options.dk);
  out.rkMrc = key_rMc * cMk.inverse() * options.rMc.inverse();
  if (!finitePose(out.rkMrc)) {
    out.reason = "non-finite pose";
    return out;
  }
  out.state = planarStateFromPose(out.rkMrc);
  out.ok = true;
  return out;
}

Eigen::Matrix3d homographyFromMotion(const vpHomogeneousMatrix& rkMrc, const vpHomogeneousMatrix& rMc,
                                     const Eigen::Vector3d& nk, double dk) {
  return homographyFromMotion(rkMrc, rMc, nk, dk, rMc);
}

Eigen::Matrix3d homographyFromMotion(const vpHomogeneousMatrix& rkMrc, const vpHomogeneousMatrix& rMc,
                                     const Eigen::Vector3d& nk, double dk, const vpHomogeneousMatrix& key_rMc) {
  if (!std::isfinite(dk) || dk <= 0.0) throw InputError("", "dk", "must be finite and > 0 m, got " + formatValue(dk));
  // kMc = key_rMc^-1 * rkMrc * rMc; cMk its inverse.
  const vpHomogeneousMatrix cMk = (key_rMc.inverse() * rkMrc * rMc).inverse();
  const Eigen::Vector3d n = nk.normalized();
  return rotationOf(cMk) + translationOf(cMk) * n.transpose() / dk;
}

PlaneFromMotion estimatePlaneFromMotion(const Eigen::Matrix3d& cHk, const vpHomogeneousMatrix& rkMrc,
                                        const vpHomogeneousMatrix& rMc) {
  PlaneFromMotion out;
  if (!cHk.allFinite() || !finitePose(rkMrc) || !finitePose(rMc)) {
    out.reason = "non-finite input";
    return out;
  }
  const double det = cHk.determinant();
  if (!(std::abs(det) > 1e-12)) {
    out.reason = "singular homography";
    return out;
  }
  const Eigen::Matrix3d h = cHk / std::cbrt(det);
  const vpHomogeneousMatrix cMk = (rMc.inverse() * rkMrc * rMc).inverse();
  const Eigen::Matrix3d r = rotationOf(cMk);
  const Eigen::Vector3d t = translationOf(cMk);
  if (!(t.norm() > 1e-3)) {
    out.reason = "translation too small to fix the plane (" + formatValue(t.norm()) + " m)";
    return out;
  }
  // Unknowns x = [lambda, m]: lambda h_ij - t_i m_j = r_ij.
  Eigen::Matrix<double, 9, 4> a = Eigen::Matrix<double, 9, 4>::Zero();
  Eigen::Matrix<double, 9, 1> b;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int row = 3 * i + j;
      a(row, 0) = h(i, j);
      a(row, 1 + j) = -t(i);
      b(row) = r(i, j);
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 9, 4>> qr(a);
  if (qr.rank() < 4) {
    out.reason = "degenerate plane fit";
    return out;
  }
  const Eigen::Vector4d x = qr.solve(b);
  const Eigen::Vector3d m = x.tail<3>();
  const double mn = m.norm();
  if (!x.allFinite() || !(mn > 1e-9)) {
    out.reason = "plane at infinity";
    return out;
  }
  out.nk = m / mn;
  out.dk = 1.0 / mn;
  out.residual = std::sqrt((a * x - b).squaredNorm() / 9.0);
  out.ok = true;
  return out;
}

}  // namespace vmnav
