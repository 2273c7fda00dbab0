#include "vmnav/navigate/key_state_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <Eigen/Geometry>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/planar_pose.h"
#include "vmnav/core/visp_eigen.h"

namespace vmnav {
namespace {
/// Distance between two states, heading counted as 1 m per rad.
double priorDistance(const PlanarState& a, const PlanarState& b) {
  return std::abs(wrapAngle(a.theta - b.theta)) + std::hypot(a.s - b.s, a.y - b.y);
}

/// The direction of travel (rad) of least robust epipolar cost for the heading
/// `theta`, searched every degree over a half turn, turned by pi when that
/// brings it nearer `phi_ref`. Each pair's coplanarity normal depends on theta
/// alone (planarEpipolarResidual()): it is computed once, not at every step.
double bestEpipolarDirection(const std::vector<Eigen::Vector3d>& key_level,
                             const std::vector<Eigen::Vector3d>& cur_level, double theta, double phi_ref,
                             const PlanarEpipolarOptions& options, double* cost_out = nullptr) {
  const double c2 = options.residual_scale * options.residual_scale;
  const double ct = std::cos(theta), st = std::sin(theta);
  std::vector<Eigen::Vector2d> normals;
  normals.reserve(key_level.size());
  for (std::size_t i = 0; i < key_level.size(); ++i) {
    if (!key_level[i].allFinite() || !cur_level[i].allFinite()) continue;
    const Eigen::Vector3d& c = cur_level[i];
    const Eigen::Vector3d n = key_level[i].cross(Eigen::Vector3d(ct * c.x() - st * c.y(), st * c.x() + ct * c.y(), c.z()));
    normals.emplace_back(n.x(), n.y());
  }
  constexpr int kSteps = 180;
  double best_cost = std::numeric_limits<double>::infinity(), best_phi = phi_ref;
  for (int k = 0; k < kSteps; ++k) {
    const double phi = M_PI * k / kSteps;
    const double cp = std::cos(phi), sp = std::sin(phi);
    double cost = 0.0;
    for (const Eigen::Vector2d& n : normals) {
      const double e = n.x() * cp + n.y() * sp;
      cost += std::log1p(e * e / c2);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best_phi = phi;
    }
  }
  if (cost_out) *cost_out = best_cost;
  return std::abs(wrapAngle(best_phi - phi_ref)) <= M_PI / 2 ? best_phi : wrapAngle(best_phi + M_PI);
}
}  // namespace

void KeyStateEstimatorOptions::validate() const {
  internal::OptionErrors e("KeyStateEstimatorOptions");
  e.require(min_inliers >= 4, "min_inliers", min_inliers, ">= 4");
  e.require(std::isfinite(floor_min_depression) && floor_min_depression >= 0 && floor_min_depression < 1.5,
            "floor_min_depression", floor_min_depression, "in [0, 1.5) rad");
  e.require(std::isfinite(floor_max_tilt) && floor_max_tilt > 0 && floor_max_tilt < 1.5, "floor_max_tilt",
            floor_max_tilt, "in (0, 1.5) rad");
  e.require(std::isfinite(nominal_dk) && nominal_dk > 0, "nominal_dk", nominal_dk, "> 0 m");
  e.require(max_planes >= 1, "max_planes", max_planes, ">= 1");
  e.require(std::isfinite(floor_max_prior_gap) && floor_max_prior_gap > 0, "floor_max_prior_gap", floor_max_prior_gap,
            "> 0");
  e.require(std::isfinite(max_key_normal_angle) && max_key_normal_angle > 0 && max_key_normal_angle < 1.6,
            "max_key_normal_angle", max_key_normal_angle, "in (0, 1.6) rad");
  e.require(std::isfinite(epipolar_alone_max_lateral_sigma) && epipolar_alone_max_lateral_sigma > 0,
            "epipolar_alone_max_lateral_sigma", epipolar_alone_max_lateral_sigma, "> 0 m");
  e.require(std::isfinite(epipolar_min_baseline) && epipolar_min_baseline >= 0, "epipolar_min_baseline",
            epipolar_min_baseline, ">= 0 m");
  e.require(std::isfinite(epipolar_max_theta_change) && epipolar_max_theta_change > 0, "epipolar_max_theta_change",
            epipolar_max_theta_change, "> 0 rad");
  e.require(std::isfinite(epipolar_max_direction_change) && epipolar_max_direction_change > 0,
            "epipolar_max_direction_change", epipolar_max_direction_change, "> 0 rad");
  e.nested("homography", homography);
  e.nested("epipolar", epipolar);
  e.nested("floor", floor);
  e.throwIfAny();
}

bool KeyStateEstimator::refineEpipolar(const Correspondences& pairs, PlanarState& state, const PlanarState* prior,
                                       bool search_theta, PlanarEpipolarResult* result) const {
  // Camera centres in the key robot frame: the key's at r_tc, the current one at
  // P + Rz(theta) r_tc for a robot at P = (s, y).
  const Eigen::Vector2d r_tc(rig_.rMc[0][3], rig_.rMc[1][3]), k_tc(key_rMc_[0][3], key_rMc_[1][3]);
  auto rot = [](double a, const Eigen::Vector2d& v) {
    return Eigen::Vector2d(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y());
  };
  const Eigen::Vector2d p0 = Eigen::Vector2d(state.s, state.y) + rot(state.theta, r_tc) - k_tc;
  // The prior's displacement of the camera centre gives the range when asked
  // (the plane's distance is not known), else the homography's does, and the
  // reference direction.
  const Eigen::Vector2d ref =
      prior ? Eigen::Vector2d(Eigen::Vector2d(prior->s, prior->y) + rot(prior->theta, r_tc) - k_tc) : p0;
  const double baseline = prior && options_.epipolar_range_from_prior ? ref.norm() : p0.norm();
  // Without a homography the refinement is the only estimate: its own
  // uncertainty decides (estimateEpipolarAlone()), not the baseline's bound.
  if (!(search_theta || baseline >= options_.epipolar_min_baseline) || !(baseline > 0)) return false;
  std::vector<Eigen::Vector3d> key_level, cur_level;
  key_level.reserve(pairs.size());
  cur_level.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    key_level.push_back(rRc_ * pairs.key_rays[i]);
    cur_level.push_back(rRc_ * pairs.cur_rays[i]);
  }
  // The direction of travel is searched over every azimuth (the homography's
  // may be a wrong decomposition's mirror image), then refined. The constraint
  // does not tell p from -p: the one nearer the reference direction (the
  // prior's, else the homography's) is kept.
  const double phi_ref = ref.norm() > 0 ? std::atan2(ref.y(), ref.x()) : std::atan2(p0.y(), p0.x());
  double theta0 = state.theta, phi0 = 0.0;
  if (!search_theta) {
    phi0 = bestEpipolarDirection(key_level, cur_level, theta0, phi_ref, options_.epipolar);
  } else {
    // No homography gave the heading: every degree within the allowed change
    // of the prior's, each with its best direction. The search only has to
    // land in the refinement's basin, which uses every pair: it runs on at
    // most 96 of them, evenly drawn (a bare room's frame has 20-40).
    constexpr std::size_t kSearchPairs = 96;
    std::vector<Eigen::Vector3d> key_s, cur_s;
    const std::size_t stride = (key_level.size() + kSearchPairs - 1) / kSearchPairs;
    for (std::size_t i = 0; i < key_level.size(); i += stride) {
      key_s.push_back(key_level[i]);
      cur_s.push_back(cur_level[i]);
    }
    const double step = M_PI / 180.0;
    const int half = static_cast<int>(std::floor(options_.epipolar_max_theta_change / step));
    double best = std::numeric_limits<double>::infinity();
    for (int k = -half; k <= half; ++k) {
      double cost = 0.0;
      const double th = state.theta + k * step;
      const double ph = bestEpipolarDirection(key_s, cur_s, th, phi_ref, options_.epipolar, &cost);
      if (cost < best) {
        best = cost;
        theta0 = th;
        phi0 = ph;
      }
    }
  }
  const PlanarEpipolarResult r = refinePlanarEpipolar(key_level, cur_level, theta0, phi0, options_.epipolar);
  if (result) *result = r;
  if (!r.ok || std::abs(wrapAngle(r.theta - state.theta)) > options_.epipolar_max_theta_change ||
      std::abs(wrapAngle(r.phi - phi_ref)) > options_.epipolar_max_direction_change)
    return false;
  // Without a homography, refused when the direction is too uncertain sideways
  // at this range.
  if (search_theta && !(baseline * r.phi_sigma < options_.epipolar_alone_max_lateral_sigma)) return false;
  const Eigen::Vector2d p1 = baseline * Eigen::Vector2d(std::cos(r.phi), std::sin(r.phi));
  const Eigen::Vector2d P1 = k_tc + p1 - rot(r.theta, r_tc);
  state.s = P1.x();
  state.y = P1.y();
  state.theta = r.theta;
  return true;
}

double KeyStateEstimator::medianBearingOf(const Correspondences& pairs, const std::vector<std::size_t>& in_idx) const {
  std::vector<double> bearings;
  bearings.reserve(in_idx.size());
  for (std::size_t i : in_idx) {
    const Eigen::Vector3d rc = rRc_ * pairs.cur_rays[i], rk = rRc_ * pairs.key_rays[i];
    bearings.push_back(wrapAngle(std::atan2(rc.y(), rc.x()) - std::atan2(rk.y(), rk.x())));
  }
  if (bearings.empty()) return 0.0;
  std::nth_element(bearings.begin(), bearings.begin() + bearings.size() / 2, bearings.end());
  return bearings[bearings.size() / 2];
}

KeyStateEstimate KeyStateEstimator::estimateEpipolarAlone(const Correspondences& pairs,
                                                          const PlanarState* prior) const {
  KeyStateEstimate out;
  const bool level = std::abs(key_rMc_[2][3] - rig_.rMc[2][3]) < 1e-9;
  if (!options_.refine_epipolar || !options_.epipolar_without_plane || !prior || !level) return out;
  PlanarState state = *prior;
  PlanarEpipolarResult r;
  if (!refineEpipolar(pairs, state, prior, /*search_theta=*/true, &r)) return out;
  out.ok = true;
  out.state = state;
  out.epipolar_refined = true;
  out.epipolar_alone = true;
  // The inliers at the solution: pairs with parallax (the others fit any
  // direction) within three residual scales.
  const Eigen::AngleAxisd Rz(r.theta, Eigen::Vector3d::UnitZ());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Eigen::Vector3d a = (rRc_ * pairs.key_rays[i]).normalized(), b = (rRc_ * pairs.cur_rays[i]).normalized();
    if (!a.allFinite() || !b.allFinite() || a.cross(Rz * b).norm() < options_.epipolar.min_parallax) continue;
    if (std::abs(planarEpipolarResidual(a, b, r.theta, r.phi)) < 3.0 * options_.epipolar.residual_scale)
      out.inlier_indices.push_back(i);
  }
  out.inliers = static_cast<int>(out.inlier_indices.size());
  out.median_bearing = medianBearingOf(pairs, out.inlier_indices);
  return out;
}

KeyStateEstimator::KeyStateEstimator(const CameraRig& rig, const KeyStateEstimatorOptions& options)
    : KeyStateEstimator(rig, options, rig.rMc) {}

KeyStateEstimator::KeyStateEstimator(const CameraRig& rig, const KeyStateEstimatorOptions& options,
                                     const vpHomogeneousMatrix& key_rMc)
    : rig_(rig), key_rMc_(key_rMc), options_(options) {
  options_.validate();
  rRc_ = rotationOf(rig_.rMc);
  if ((rotationOf(key_rMc) - rRc_).norm() > 1e-9)
    throw InputError("", "key_rMc", "the key camera must have the current camera's orientation on the robot");
}

KeyStateEstimate KeyStateEstimator::estimate(const Correspondences& pairs, double dk, bool dk_estimated,
                                             std::uint64_t seed_offset, const PlanarState* prior,
                                             const Eigen::Vector3d& key_normal) {
  KeyStateEstimate out;
  // Fewer pairs than a homography needs: only the epipolar constraint alone may
  // still give an estimate.
  if (static_cast<int>(pairs.size()) < options_.min_inliers) {
    return estimateEpipolarAlone(pairs, prior);
  }
  RayHomographyOptions hopt = options_.homography;
  hopt.seed = options_.homography.seed + seed_offset;
  // The floor's distance to the key camera (the plane distance of the floor),
  // and whether both cameras are above the floor.
  const double camera_height = key_rMc_[2][3];
  const bool above_floor = camera_height > 0.05 && rig_.rMc[2][3] > 0.05;

  auto medianBearing = [&](const std::vector<std::size_t>& in_idx) { return medianBearingOf(pairs, in_idx); };
  // A floor estimate far from the prior is not used (a tiled floor repeats).
  auto nearPrior = [&](const PlanarState& st) {
    return !prior || (std::abs(st.s - prior->s) <= options_.floor_max_prior_gap &&
                      std::abs(st.y - prior->y) <= options_.floor_max_prior_gap &&
                      std::abs(wrapAngle(st.theta - prior->theta)) <= options_.floor_max_prior_gap);
  };
  if (options_.prefer_floor_plane && options_.floor_motion && above_floor) {
    // The floor's points registered directly: metric, and no lateral/rotation
    // confusion (they lie at every depth).
    FloorMotionOptions fo = options_.floor;
    fo.min_depression = options_.floor_min_depression;
    fo.seed = options_.floor.seed + seed_offset;
    const FloorMotionResult fm = estimateFloorMotion(pairs.key_rays, pairs.cur_rays, key_rMc_, rig_.rMc, fo);
    if (fm.ok && nearPrior(fm.state)) {
      out.ok = true;
      out.state = fm.state;
      out.inliers = fm.num_inliers;
      out.floor_plane = true;
      out.range_measured = true;
      out.dk_used = camera_height;
      for (std::size_t i = 0; i < fm.inliers.size(); ++i)
        if (fm.inliers[i]) out.inlier_indices.push_back(i);
      out.median_bearing = medianBearing(out.inlier_indices);
      return out;
    }
  }
  // Candidate subsets: the floor first (when asked), then every correspondence.
  std::vector<std::vector<std::size_t>> subsets;
  std::vector<bool> floor_subset;
  if (options_.prefer_floor_plane && above_floor) {
    std::vector<std::size_t> floor;
    const double sin_dep = std::sin(options_.floor_min_depression);
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if ((rRc_ * pairs.key_rays[i]).z() < -sin_dep) floor.push_back(i);
    if (static_cast<int>(floor.size()) >= options_.min_inliers) {
      subsets.push_back(std::move(floor));
      floor_subset.push_back(true);
    }
  }
  {
    std::vector<std::size_t> all(pairs.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    subsets.push_back(std::move(all));
    floor_subset.push_back(false);
  }
  // When the plane fitted to every correspondence is not the key image's taught
  // plane, the next planes are fitted to what is left (up to max_planes); the
  // first plane's estimate is the fallback.
  std::optional<KeyStateEstimate> fallback;
  Eigen::Vector3d fallback_normal = Eigen::Vector3d::Zero();
  int planes = 0;

  for (std::size_t attempt = 0; attempt < subsets.size(); ++attempt) {
    const std::vector<std::size_t> idx = subsets[attempt];
    const bool floor_attempt = floor_subset[attempt];
    std::vector<Eigen::Vector3d> cur, key;
    cur.reserve(idx.size());
    key.reserve(idx.size());
    for (std::size_t i : idx) {
      cur.push_back(pairs.cur_rays[i]);
      key.push_back(pairs.key_rays[i]);
    }
    const RayHomographyResult H = estimateRayHomography(cur, key, hopt);
    if (!H.ok || H.num_inliers < options_.min_inliers) continue;
    std::vector<Eigen::Vector3d> key_in, cur_in;
    std::vector<std::size_t> in_idx;
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (!H.inliers[j]) continue;
      key_in.push_back(key[j]);
      cur_in.push_back(cur[j]);
      in_idx.push_back(idx[j]);
    }
    PlanarStateOptions sopt;
    sopt.rMc = rig_.rMc;
    sopt.key_rMc = key_rMc_;
    sopt.refine_planar = options_.refine_planar;
    sopt.dk = dk_estimated && dk > 0 ? dk : options_.nominal_dk;
    // On the floor subset, prefer the decomposition whose normal is the floor's.
    const Eigen::Vector3d floor_normal_c = rRc_.transpose() * Eigen::Vector3d(0, 0, -1);
    sopt.previous_normal_k = floor_attempt ? floor_normal_c : previous_normal_;
    const bool know_plane = !floor_attempt && !key_normal.isZero() && key_normal.allFinite();
    if (know_plane && previous_normal_.isZero()) sopt.previous_normal_k = key_normal.normalized();
    PlanarStateEstimate est = estimatePlanarState(H.cHk, key_in, cur_in, sopt);
    bool used_key_plane = false;
    // The taught plane when the fitted normal is close to it, or when no
    // decomposition could be chosen (near the identity, where the normal is not
    // observable but the motion is).
    if (know_plane &&
        (!est.ok || std::acos(std::clamp(est.solution.nk.normalized().dot(key_normal.normalized()), -1.0, 1.0)) <
                        options_.max_key_normal_angle)) {
      // The taught plane: keep its normal (and its metric distance dk).
      PlanarStateOptions o = sopt;
      o.previous_normal_k = key_normal.normalized();
      o.refine_planar = true;
      o.fix_normal = true;
      PlanarStateEstimate fixed = estimatePlanarState(H.cHk, key_in, cur_in, o);
      if (fixed.ok) {
        est = std::move(fixed);
        used_key_plane = true;
      }
    }
    if (!used_key_plane && prior && !floor_attempt && previous_normal_.isZero()) {
      // No continuity yet: try each decomposition solution as the normal to
      // continue from and keep the state closest to the prior.
      double best = est.ok ? priorDistance(est.state, *prior) : std::numeric_limits<double>::infinity();
      for (const HomographySolution& cand : decomposeHomography(H.cHk)) {
        PlanarStateOptions o = sopt;
        o.previous_normal_k = cand.nk;
        PlanarStateEstimate e = estimatePlanarState(H.cHk, key_in, cur_in, o);
        if (!e.ok) continue;
        const double d = priorDistance(e.state, *prior);
        if (d < best) {
          best = d;
          est = std::move(e);
        }
      }
    }
    if (!est.ok) continue;
    // Is the plane the floor? n_k points from the key camera to the plane.
    const Eigen::Vector3d n_r = rRc_ * est.solution.nk;
    const bool is_floor = -n_r.z() > std::cos(options_.floor_max_tilt);
    if (floor_attempt && !is_floor) continue;
    if (is_floor && above_floor) {
      // The floor's normal and distance are known from rMc: refine the planar
      // motion (yaw, x, y) with them fixed.
      sopt.dk = camera_height;
      sopt.previous_normal_k = floor_normal_c;
      sopt.refine_planar = true;
      sopt.fix_normal = true;
      est = estimatePlanarState(H.cHk, key_in, cur_in, sopt);
      if (!est.ok || !nearPrior(est.state)) continue;
    }
    if (!std::isfinite(est.state.s) || !std::isfinite(est.state.y) || !std::isfinite(est.state.theta)) continue;
    const bool search_on = know_plane && !used_key_plane && !is_floor && ++planes < options_.max_planes;
    if (search_on) {
      std::vector<std::size_t> rest;
      for (std::size_t j = 0; j < idx.size(); ++j)
        if (!H.inliers[j]) rest.push_back(idx[j]);
      if (static_cast<int>(rest.size()) >= options_.min_inliers) {
        subsets.push_back(std::move(rest));
        floor_subset.push_back(false);
      }
    }
    out = KeyStateEstimate{};
    out.ok = true;
    out.state = est.state;
    // The planar epipolar refinement's baseline is horizontal: not with two
    // centres at different heights.
    const bool level = std::abs(key_rMc_[2][3] - rig_.rMc[2][3]) < 1e-9;
    // On an unknown plane only: the floor's and the taught plane's distances are
    // known, and their homographies measure the motion whole.
    if (options_.refine_epipolar && !is_floor && !used_key_plane && level)
      out.epipolar_refined = refineEpipolar(pairs, out.state, prior);
    out.inliers = H.num_inliers;
    out.floor_plane = is_floor;
    out.key_plane = used_key_plane;
    out.dk_used = sopt.dk;
    // The floor's distance is the camera height; the taught plane's the one
    // measured at teach time; an unknown plane's is a guess.
    out.range_measured =
        !out.epipolar_refined && ((is_floor && above_floor) || (used_key_plane && dk_estimated && dk > 0));
    out.inlier_indices = in_idx;
    out.median_bearing = medianBearing(in_idx);
    if (search_on && attempt + 1 < subsets.size()) {
      if (!fallback) {
        fallback = out;
        fallback_normal = est.solution.nk;
      }
      continue;
    }
    if (fallback && !used_key_plane) {
      // No plane matched the taught one: the largest plane's estimate.
      previous_normal_ = fallback_normal;
      return *fallback;
    }
    previous_normal_ = est.solution.nk;
    return out;
  }
  if (fallback) {
    previous_normal_ = fallback_normal;
    return *fallback;
  }
  // No plane: the epipolar constraint alone, when asked (docs/design.md §2.10.17).
  return estimateEpipolarAlone(pairs, prior);
}

}  // namespace vmnav
