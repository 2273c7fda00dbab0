#include "vmnav/geometry/planar_state.h"

#include <cmath>
#include <sstream>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {

Eigen::Matrix3d rotationOf(const vpHomogeneousMatrix& m) {
  Eigen::Matrix3d r;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

Eigen::Vector3d translationOf(const vpHomogeneousMatrix& m) { return Eigen::Vector3d(m[0][3], m[1][3], m[2][3]); }

vpHomogeneousMatrix makePose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  vpHomogeneousMatrix m;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) m[i][j] = r(i, j);
    m[i][3] = t(i);
  }
  return m;
}

bool finitePose(const vpHomogeneousMatrix& m) {
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

}  // namespace

void PlanarStateOptions::validate() const {
  std::ostringstream bad;
  auto add = [&bad](const std::string& what) {
    if (bad.tellp() > 0) bad << "; ";
    bad << what;
  };
  if (!std::isfinite(dk) || dk <= 0.0) add("field 'dk' must be finite and > 0 m, got " + formatValue(dk));
  if (!finitePose(rMc)) {
    add("field 'rMc' has non-finite elements");
  } else {
    const Eigen::Matrix3d r = rotationOf(rMc);
    const double err = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
    if (err > 1e-6 || r.determinant() < 0.0)
      add("field 'rMc' rotation is not a rotation matrix (|R^T R - I| = " + formatValue(err) + ")");
  }
  if (!previous_normal_k.allFinite())
    add("field 'previous_normal_k' must be finite, got (" + formatValue(previous_normal_k.x()) + ", " +
        formatValue(previous_normal_k.y()) + ", " + formatValue(previous_normal_k.z()) + ")");
  if (bad.tellp() > 0) throw InputError("PlanarStateOptions: " + bad.str());
}

PlanarState planarStateFromPose(const vpHomogeneousMatrix& rkMrc) {
  PlanarState s;
  s.s = rkMrc[0][3];
  s.y = rkMrc[1][3];
  s.theta = std::atan2(rkMrc[1][0], rkMrc[0][0]);
  return s;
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
  const std::optional<HomographySolution> chosen = selectHomographySolution(solutions, key_rays, cur_rays, sel);
  if (!chosen) {
    out.reason = "no decomposition puts the points in front of both views";
    return out;
  }
  out.solution = *chosen;
  const vpHomogeneousMatrix cMk = makePose(chosen->cRk, chosen->ctk_over_d * options.dk);
  out.rkMrc = options.rMc * cMk.inverse() * options.rMc.inverse();
  if (!finitePose(out.rkMrc)) {
    out.reason = "non-finite pose";
    return out;
  }
  out.state = planarStateFromPose(out.rkMrc);
  out.planar_error = planarMotionError(*chosen, sel.planar_axis_c);
  out.ok = true;
  return out;
}

Eigen::Matrix3d homographyFromMotion(const vpHomogeneousMatrix& rkMrc, const vpHomogeneousMatrix& rMc,
                                     const Eigen::Vector3d& nk, double dk) {
  if (!std::isfinite(dk) || dk <= 0.0) throw InputError("", "dk", "must be finite and > 0 m, got " + formatValue(dk));
  // kMc = rMc^-1 * rkMrc * rMc; cMk its inverse.
  const vpHomogeneousMatrix cMk = (rMc.inverse() * rkMrc * rMc).inverse();
  const Eigen::Vector3d n = nk.normalized();
  return rotationOf(cMk) + translationOf(cMk) * n.transpose() / dk;
}

}  // namespace vmnav
