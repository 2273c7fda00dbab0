#include "verification_internal.h"

#include <algorithm>

namespace vmnav::internal {

LiftedFeatures liftFeatures(const KeyFeatures& f, const CentralCamera& camera) {
  LiftedFeatures out;
  out.features = &f;
  out.rays.resize(f.keypoints.size(), Eigen::Vector3d::Zero());
  out.valid.assign(f.keypoints.size(), 0);
  for (std::size_t i = 0; i < f.keypoints.size(); ++i) {
    const auto r = camera.lift(Eigen::Vector2d(f.keypoints[i].pt.x, f.keypoints[i].pt.y));
    if (r && r->allFinite()) {
      out.rays[i] = r->normalized();
      out.valid[i] = 1;
    }
  }
  return out;
}

PairEvidence verifyPair(const LiftedFeatures& cur, const LiftedFeatures& key, const FeatureMatchOptions& match,
                        const RayHomographyOptions& homography, int min_matches) {
  PairEvidence ev;
  if (!cur.features || !key.features) return ev;
  const auto matches = matchDescriptors(cur.features->descriptors, key.features->descriptors, match);
  std::vector<Eigen::Vector3d> cr, kr;
  cr.reserve(matches.size());
  kr.reserve(matches.size());
  for (const auto& m : matches) {
    if (!cur.valid[m.queryIdx] || !key.valid[m.trainIdx]) continue;
    cr.push_back(cur.rays[m.queryIdx]);
    kr.push_back(key.rays[m.trainIdx]);
  }
  ev.matches = static_cast<int>(cr.size());
  if (ev.matches < std::max(4, min_matches)) return ev;
  const RayHomographyResult h = estimateRayHomography(cr, kr, homography);
  if (!h.ok) return ev;
  ev.homography_ok = true;
  ev.inliers = h.num_inliers;
  ev.cHk = h.cHk;
  for (std::size_t i = 0; i < cr.size(); ++i)
    if (i < h.inliers.size() && h.inliers[i]) {
      ev.cur_inlier_rays.push_back(cr[i]);
      ev.key_inlier_rays.push_back(kr[i]);
    }
  return ev;
}

}  // namespace vmnav::internal
