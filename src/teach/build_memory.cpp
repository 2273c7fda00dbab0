// buildMemory(): from recorded paths to a visual memory (features, descriptors,
// odometry between key images, plane distances, junctions, connectivity).

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/geometry/planar_state.h"
#include "vmnav/memory/global_descriptor.h"
#include "vmnav/teach/teach_pipeline.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

vpHomogeneousMatrix planarMotion(const Eigen::Vector3d& d) {
  vpHomogeneousMatrix M;
  M.buildFrom(vpTranslationVector(d.x(), d.y(), 0.0), vpRotationMatrix(vpRxyzVector(0.0, 0.0, d.z())));
  return M;
}

/// The plane (normal and distance) of key image `key` from the pair (`cur`,
/// `key`) and the robot displacement `rkMrc` (current robot in the key robot
/// frame, from odometry): the homography's plane with the metric scale of the
/// odometry (estimatePlaneFromMotion). Not ok when it cannot be estimated.
PlaneFromMotion estimateKeyPlane(const CameraRig& rig, const KeyImage& cur, const KeyImage& key,
                                 const vpHomogeneousMatrix& rkMrc, const TeachOptions& o) {
  PlaneFromMotion none;
  if (cur.features.keypoints.empty() || key.features.keypoints.empty()) return none;
  const std::vector<cv::DMatch> matches = matchFeatures(cur.features, key.features);
  std::vector<Eigen::Vector3d> cur_rays, key_rays;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f pc = cur.features.keypoints[m.queryIdx].pt, pk = key.features.keypoints[m.trainIdx].pt;
    auto rc = rig.camera.lift({pc.x, pc.y});
    auto rk = rig.camera.lift({pk.x, pk.y});
    if (rc && rk) {
      cur_rays.push_back(*rc);
      key_rays.push_back(*rk);
    }
  }
  if (cur_rays.size() < 12) return none;
  const RayHomographyResult H = estimateRayHomography(cur_rays, key_rays, o.homography);
  if (!H.ok) return none;
  const vpHomogeneousMatrix cMk = rig.rMc.inverse() * rkMrc.inverse() * rig.rMc;
  if (cMk.getTranslationVector().frobeniusNorm() < o.min_dk_baseline) return none;
  PlaneFromMotion plane = estimatePlaneFromMotion(H.cHk, rkMrc, rig.rMc);
  if (!plane.ok || !std::isfinite(plane.dk) || plane.dk < o.min_dk || plane.dk > o.max_dk || !plane.nk.allFinite())
    return none;
  return plane;
}

}  // namespace

void TeachOptions::validate() const {
  internal::OptionErrors e("TeachOptions");
  e.require(std::isfinite(nominal_dk) && nominal_dk > 0, "nominal_dk", nominal_dk, "> 0 m");
  e.require(std::isfinite(min_dk) && min_dk > 0, "min_dk", min_dk, "> 0 m");
  e.require(std::isfinite(max_dk) && max_dk > min_dk, "max_dk", max_dk, "> min_dk");
  e.require(std::isfinite(min_dk_baseline) && min_dk_baseline >= 0, "min_dk_baseline", min_dk_baseline,
            ">= 0 m");
  e.require(std::isfinite(max_curvature) && max_curvature >= 0, "max_curvature", max_curvature,
            ">= 0 1/m (0: no check)");
  e.require(std::isfinite(max_key_rotation) && max_key_rotation >= 0 && max_key_rotation < M_PI, "max_key_rotation",
            max_key_rotation, "in [0, pi) rad (0: no limit)");
  e.nested("selector", selector);
  e.nested("features", features);
  e.nested("junctions", junctions);
  e.nested("homography", homography);
  e.throwIfAny();
}

std::string TeachReport::text() const {
  std::ostringstream os;
  os << "teach: " << paths.size() << " visual paths\n";
  for (const PathInfo& p : paths) {
    os << "  path " << p.path_id << " '" << p.name << "': " << p.key_images << " key images from " << p.frames
       << " frames, " << std::fixed << std::setprecision(2) << p.length_odometry_m << " m (odometry), dk estimated for "
       << p.dk_estimated;
    if (p.hypothesis2_violations > 0)
      os << ", WARNING: " << p.hypothesis2_violations << " key images without enough verified correspondences "
         << "(Hypothesis 2) - drive slower or in a richer scene";
    os << "\n";
    if (!p.poor_stretches.empty()) {
      os << "    scene too poor for Hypothesis 2 (path length, odometry):";
      const std::size_t shown = std::min<std::size_t>(p.poor_stretches.size(), 12);
      for (std::size_t i = 0; i < shown; ++i)
        os << (i ? "," : "") << " " << p.poor_stretches[i].from_m << "-" << p.poor_stretches[i].to_m << " m ("
           << p.poor_stretches[i].key_images << ")";
      if (shown < p.poor_stretches.size()) os << ", and " << p.poor_stretches.size() - shown << " more";
      os << "\n";
    }
  }
  os << "  junctions: " << junctions;
  if (junctions_outvoted > 0)
    os << " (" << junctions_outvoted
       << " candidate(s) outvoted by the other candidates of their paths or by chains of junctions: aliasing)";
  os << "\n";
  auto list = [&](const char* title, const std::vector<std::string>& names) {
    if (names.empty()) return;
    os << "    " << title << ":";
    for (std::size_t i = 0; i < names.size(); ++i) os << (i ? "," : "") << " " << names[i];
    os << "\n";
  };
  list("uncorroborated (one image pair is the only evidence)", junctions_uncorroborated);
  list("contested (a chain of junctions disagrees; nothing tells which is wrong)", junctions_contested);
  os << "  connectivity: " << (connectivity.strongly_connected ? "strongly connected" : "NOT strongly connected");
  if (!connectivity.strongly_connected) os << " (" << connectivity.components.size() << " components)";
  os << "\n";
  if (!connectivity.strongly_connected && !connectivity.summary.empty()) {
    // The first lines of the connectivity summary (which components cannot reach which).
    std::istringstream in(connectivity.summary);
    std::string line;
    for (int i = 0; i < 8 && std::getline(in, line); ++i) os << "    " << line << "\n";
  }
  return os.str();
}

VisualMemory buildMemory(const CameraRig& rig, const std::vector<RecordedPath>& paths, const TeachOptions& options,
                         TeachReport* report) {
  options.validate();
  VisualMemory memory(rig);
  const cv::Mat mask = rig.camera.fieldOfViewMask();
  TeachReport rep;
  for (const RecordedPath& rp : paths) {
    if (rp.keys.empty()) throw InputError(rp.name, "", "path has no key image");
    std::vector<KeyImage> keys;
    double length = 0;
    for (std::size_t i = 0; i < rp.keys.size(); ++i) {
      const RecordedKeyImage& r = rp.keys[i];
      if (r.image.empty() || r.image.type() != CV_8UC1 || r.image.cols != rig.camera.width() ||
          r.image.rows != rig.camera.height())
        throw InputError(rp.name, "key image " + std::to_string(i),
                         "image must be 8-bit gray of the camera's size " + std::to_string(rig.camera.width()) + "x" +
                             std::to_string(rig.camera.height()));
      KeyImage k;
      k.image = r.image.clone();
      k.features = r.features.keypoints.empty() ? detectFeatures(k.image, mask, options.features) : r.features;
      k.global_descriptor = computeGlobalDescriptor(k.image, rig.camera, memory.descriptor_options);
      if (i > 0) {
        const PlanarPose d = between(rp.keys[i - 1].odometry.oPr, r.odometry.oPr);
        k.odo_from_previous = Eigen::Vector3d(d.x, d.y, d.yaw);
        const double dist = k.odo_from_previous.head<2>().norm();
        length += dist;
        if (options.max_curvature > 0) {
          // Hypothesis 1: forward motion with a bounded turn between consecutive key images.
          if (k.odo_from_previous.x() < -0.02)
            throw InputError(rp.name, "key image " + std::to_string(i),
                             "violates Hypothesis 1: the robot moved backwards (dx = " +
                                 formatValue(k.odo_from_previous.x()) + " m) since the previous key image");
          const double curvature = std::abs(k.odo_from_previous.z()) / std::max(dist, 0.05);
          if (curvature > options.max_curvature && std::abs(k.odo_from_previous.z()) > 0.2)
            throw InputError(rp.name, "key image " + std::to_string(i),
                             "violates Hypothesis 1: turn of " + formatValue(k.odo_from_previous.z() * 180 / M_PI) +
                                 " deg over " + formatValue(dist) + " m exceeds the curvature bound " +
                                 formatValue(options.max_curvature) + " 1/m");
        }
      }
      k.dk = options.nominal_dk;
      k.dk_estimated = false;
      keys.push_back(std::move(k));
    }
    // Plane distances: key i from the pair (i-1 as current, i as key); the first key from (1, 0).
    int estimated = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      PlaneFromMotion plane;
      if (i > 0) {
        // Current = key i-1; its pose in key i's robot frame is the inverse of the odometry i-1 -> i.
        const vpHomogeneousMatrix rkMrc = planarMotion(keys[i].odo_from_previous).inverse();
        plane = estimateKeyPlane(rig, keys[i - 1], keys[i], rkMrc, options);
      } else if (keys.size() > 1) {
        const vpHomogeneousMatrix rkMrc = planarMotion(keys[1].odo_from_previous);
        plane = estimateKeyPlane(rig, keys[1], keys[0], rkMrc, options);
      }
      if (plane.ok) {
        keys[i].dk = plane.dk;
        keys[i].nk = plane.nk.normalized();
        keys[i].dk_estimated = true;
        ++estimated;
      }
    }
    const int pid = memory.addPath(rp.name, std::move(keys));
    TeachReport::PathInfo info;
    info.name = rp.name;
    info.path_id = pid;
    info.key_images = static_cast<int>(rp.keys.size());
    info.frames = rp.frames;
    info.dk_estimated = estimated;
    info.hypothesis2_violations = rp.hypothesis2_violations;
    info.poor_stretches = rp.poor_stretches;
    info.length_odometry_m = length;
    rep.paths.push_back(info);
  }
  JunctionSearchReport search;
  rep.junctions = static_cast<int>(findJunctions(memory, options.junctions, &search).size());
  rep.junctions_outvoted = static_cast<int>(search.outvoted.size());
  auto name = [&](int id) {
    const KeyImage& k = memory.keyImage(id);
    return memory.path(k.path_id).name + "[" + std::to_string(k.index) + "]";
  };
  for (const Junction& j : search.uncorroborated) rep.junctions_uncorroborated.push_back(name(j.from) + " -> " + name(j.to));
  for (const Junction& j : search.added)
    for (const JunctionCandidate& c : search.contested)
      if (c.junction.from == j.from && c.junction.to == j.to)
        rep.junctions_contested.push_back(name(j.from) + " -> " + name(j.to));
  rep.connectivity = memory.connectivity();
  if (report) *report = rep;
  return memory;
}

}  // namespace vmnav
