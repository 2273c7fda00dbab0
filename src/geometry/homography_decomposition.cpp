#include "vmnav/geometry/homography_decomposition.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <sstream>

#include <visp3/vision/vpHomography.h>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"

namespace vmnav {
namespace {

/// Relative spread of the singular values of the normalized H under which the
/// motion is a pure rotation (translation/d below this).
constexpr double kPureRotationSpread = 1e-9;
/// A solution must reproduce the normalized H to this Frobenius error.
constexpr double kReconstructionTol = 1e-6;
/// Two solutions closer than this (Frobenius of R, t, n) are the same.
constexpr double kSameSolutionTol = 1e-9;

/// H scaled so that its middle singular value is 1 and det(H) > 0.
bool normalizeForDecomposition(const Eigen::Matrix3d& h_in, Eigen::Matrix3d& h, Eigen::Vector3d& sv) {
  if (!h_in.allFinite()) return false;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h_in);
  sv = svd.singularValues();
  if (!(sv(1) > 0.0) || !(sv(2) > 1e-12 * sv(0))) return false;
  h = h_in / sv(1);
  if (h.determinant() < 0.0) h = -h;
  sv /= sv(1);
  return true;
}

bool reproduces(const HomographySolution& s, const Eigen::Matrix3d& h) {
  if (!s.cRk.allFinite() || !s.ctk_over_d.allFinite() || !s.nk.allFinite()) return false;
  if ((s.cRk.transpose() * s.cRk - Eigen::Matrix3d::Identity()).norm() > kReconstructionTol) return false;
  if (s.cRk.determinant() < 0.0) return false;
  if (std::abs(s.nk.norm() - 1.0) > kReconstructionTol) return false;
  return (s.cRk + s.ctk_over_d * s.nk.transpose() - h).norm() <= kReconstructionTol * std::max(1.0, h.norm());
}

void addUnique(std::vector<HomographySolution>& out, const HomographySolution& s) {
  for (const auto& o : out) {
    if ((o.cRk - s.cRk).norm() + (o.ctk_over_d - s.ctk_over_d).norm() + (o.nk - s.nk).norm() < kSameSolutionTol)
      return;
  }
  out.push_back(s);
}

/// Adds `s` and the other member of its pair, (R, -t/d, -n): the same
/// homography R + (t/d) n^T with the plane seen from its other side.
void addPair(std::vector<HomographySolution>& out, const HomographySolution& s) {
  addUnique(out, s);
  HomographySolution m = s;
  m.nk = -s.nk;
  m.ctk_over_d = -s.ctk_over_d;
  addUnique(out, m);
}

/// Projects a near-rotation onto SO(3).
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0.0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) = -u.col(2);
    r = u * svd.matrixV().transpose();
  }
  return r;
}

std::vector<HomographySolution> pureRotation(const Eigen::Matrix3d& h) {
  HomographySolution s;
  s.cRk = nearestRotation(h);
  s.ctk_over_d.setZero();
  s.nk = Eigen::Vector3d::UnitZ();
  return {s};
}

}  // namespace

std::vector<HomographySolution> decomposeHomographyClosedForm(const Eigen::Matrix3d& cHk) {
  Eigen::Matrix3d h;
  Eigen::Vector3d sv;
  if (!normalizeForDecomposition(cHk, h, sv)) return {};
  if (sv(0) - sv(2) < kPureRotationSpread) return pureRotation(h);
  // Eigen decomposition of H^T H = V diag(s1^2, 1, s3^2) V^T (descending order).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(h.transpose() * h);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  Eigen::Matrix3d v;
  v.col(0) = es.eigenvectors().col(2);
  v.col(1) = es.eigenvectors().col(1);
  v.col(2) = es.eigenvectors().col(0);
  if (v.determinant() < 0.0) v = -v;
  const double s1 = ev(2), s3 = ev(0);  // squared singular values (middle one is 1)
  const double den = std::sqrt(std::max(s1 - s3, 1e-300));
  const double a = std::sqrt(std::max(1.0 - s3, 0.0)), b = std::sqrt(std::max(s1 - 1.0, 0.0));
  const Eigen::Vector3d v1 = v.col(0), v2 = v.col(1), v3 = v.col(2);
  std::vector<HomographySolution> out;
  for (int sign : {1, -1}) {
    const Eigen::Vector3d u = (a * v1 + sign * b * v3) / den;
    Eigen::Matrix3d uu, ww;
    uu << v2, u, v2.cross(u);
    const Eigen::Vector3d hv2 = h * v2, hu = h * u;
    ww << hv2, hu, hv2.cross(hu);
    HomographySolution s;
    s.cRk = nearestRotation(ww * uu.transpose());
    s.nk = v2.cross(u).normalized();
    s.ctk_over_d = (h - s.cRk) * s.nk;
    addPair(out, s);
  }
  return out;
}

namespace {

std::vector<HomographySolution> decomposeHomographyVisp(const Eigen::Matrix3d& cHk) {
  Eigen::Matrix3d h;
  Eigen::Vector3d sv;
  if (!normalizeForDecomposition(cHk, h, sv)) return {};
  if (sv(0) - sv(2) < kPureRotationSpread) return pureRotation(h);
  const vpHomography vh = toVispHomography(h);
  std::list<vpRotationMatrix> vr;
  std::list<vpTranslationVector> vt;
  std::list<vpColVector> vn;
  // The list version keeps, of each (n, -n) pair, the normal that puts the point
  // (x, y) = (0, 0) of the key image in front; the other member is (R, -t, -n).
  vpHomography::computeDisplacement(vh, 0.0, 0.0, vr, vt, vn);
  std::vector<HomographySolution> out;
  auto ir = vr.begin();
  auto it = vt.begin();
  auto in = vn.begin();
  for (; ir != vr.end() && it != vt.end() && in != vn.end(); ++ir, ++it, ++in) {
    HomographySolution s;
    s.cRk = toEigen(*ir);
    s.ctk_over_d = toEigen(*it);
    s.nk = toEigen3(*in);
    if (!reproduces(s, h)) return {};  // degenerate configuration ViSP does not handle
    addPair(out, s);
  }
  return out;
}

}  // namespace

std::vector<HomographySolution> decomposeHomography(const Eigen::Matrix3d& cHk) {
  std::vector<HomographySolution> out = decomposeHomographyVisp(cHk);
  // ViSP's decomposition does not cover two equal singular values (translation
  // along the normal) and may lose a pair when n_z = 0: use the closed form then.
  if (out.size() != 4 && !(out.size() == 1 && out[0].ctk_over_d.isZero(0.0)))
    out = decomposeHomographyClosedForm(cHk);
  return out;
}

void SolutionSelectionOptions::validate() const {
  internal::OptionErrors e("SolutionSelectionOptions");
  e.require(planar_axis_c.allFinite(), "planar_axis_c", "(" + formatValue(planar_axis_c.x()) + ", " + formatValue(planar_axis_c.y()) + ", " + formatValue(planar_axis_c.z()) + ")", "finite");
  e.require(previous_normal_k.allFinite(), "previous_normal_k", "(" + formatValue(previous_normal_k.x()) + ", " + formatValue(previous_normal_k.y()) + ", " + formatValue(previous_normal_k.z()) + ")", "finite");
  e.require(std::isfinite(max_behind_fraction) && max_behind_fraction >= 0.0 && max_behind_fraction < 0.5,
            "max_behind_fraction", max_behind_fraction, "in [0, 0.5)");
  e.require(std::isfinite(planar_tolerance) && planar_tolerance >= 0.0, "planar_tolerance", planar_tolerance,
            "finite and >= 0");
  e.throwIfAny();
}

double planarMotionError(const HomographySolution& s, const Eigen::Vector3d& axis_c) {
  const double n = axis_c.norm();
  if (!(n > 0.0)) return 0.0;
  const Eigen::Vector3d a = axis_c / n;
  return (s.cRk * a - a).norm() + std::abs(a.dot(s.ctk_over_d));
}

double behindFraction(const HomographySolution& s, const std::vector<Eigen::Vector3d>& key_rays,
                      const std::vector<Eigen::Vector3d>& cur_rays) {
  if (s.ctk_over_d.squaredNorm() == 0.0) return 0.0;  // pure rotation: any plane fits
  const Eigen::Vector3d n_c = s.cRk * s.nk;
  // Plane in the current frame: n_c · X = dk (1 + n_c · t/dk); the sign of that
  // distance tells on which side the current camera is.
  const double side_c = 1.0 + n_c.dot(s.ctk_over_d);
  std::size_t behind = 0, total = 0;
  for (const auto& k : key_rays) {
    if (!k.allFinite()) continue;
    ++total;
    behind += s.nk.dot(k) > 0.0 ? 0 : 1;
  }
  for (const auto& c : cur_rays) {
    if (!c.allFinite()) continue;
    ++total;
    behind += n_c.dot(c) * side_c > 0.0 ? 0 : 1;
  }
  return total ? static_cast<double>(behind) / static_cast<double>(total) : 0.0;
}

std::optional<HomographySolution> selectHomographySolution(const std::vector<HomographySolution>& solutions,
                                                           const std::vector<Eigen::Vector3d>& key_rays,
                                                           const std::vector<Eigen::Vector3d>& cur_rays,
                                                           const SolutionSelectionOptions& options) {
  options.validate();
  // 1. Visibility.
  std::vector<const HomographySolution*> visible;
  for (const auto& s : solutions) {
    if (behindFraction(s, key_rays, cur_rays) <= options.max_behind_fraction) visible.push_back(&s);
  }
  if (visible.empty()) return std::nullopt;
  // 2. Planar motion.
  if (options.planar_axis_c.squaredNorm() > 0.0) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto* s : visible) best = std::min(best, planarMotionError(*s, options.planar_axis_c));
    std::vector<const HomographySolution*> planar;
    for (const auto* s : visible)
      if (planarMotionError(*s, options.planar_axis_c) <= best + options.planar_tolerance) planar.push_back(s);
    visible.swap(planar);
  }
  if (visible.size() == 1) return *visible.front();
  // 3. Continuity with the previous normal; without one, the plane facing the
  // key camera (normal closest to the mean key ray).
  Eigen::Vector3d reference = options.previous_normal_k;
  if (!(reference.squaredNorm() > 0.0)) {
    reference.setZero();
    for (const auto& k : key_rays)
      if (k.allFinite()) reference += k.normalized();
  }
  const HomographySolution* best = visible.front();
  double best_dot = -std::numeric_limits<double>::infinity();
  for (const auto* s : visible) {
    const double d = s->nk.dot(reference);
    if (d > best_dot) {
      best_dot = d;
      best = s;
    }
  }
  return *best;
}

}  // namespace vmnav
