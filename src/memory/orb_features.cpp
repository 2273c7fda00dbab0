#include "vmnav/memory/orb_features.h"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include <opencv2/features2d.hpp>

#include "vmnav/core/error.h"

namespace vmnav {

void OrbOptions::validate() const {
  std::ostringstream bad;
  auto add = [&](const char* f, const std::string& v, const char* why) {
    bad << (bad.tellp() > 0 ? "; " : "") << f << " = " << v << " (" << why << ")";
  };
  if (max_features < 8) add("max_features", std::to_string(max_features), "must be >= 8");
  if (!(scale_factor > 1.0 && scale_factor <= 2.0)) add("scale_factor", formatValue(scale_factor), "must be in (1, 2]");
  if (levels < 1) add("levels", std::to_string(levels), "must be >= 1");
  if (edge_threshold < 0) add("edge_threshold", std::to_string(edge_threshold), "must be >= 0");
  if (patch_size < 2) add("patch_size", std::to_string(patch_size), "must be >= 2");
  if (fast_threshold < 1 || fast_threshold > 254) add("fast_threshold", std::to_string(fast_threshold), "must be in [1, 254]");
  if (bad.tellp() > 0) throw InputError("", "OrbOptions", bad.str());
}

void BinaryMatchOptions::validate() const {
  std::ostringstream bad;
  if (!(ratio > 0.0 && ratio <= 1.0)) bad << "ratio = " << formatValue(ratio) << " (must be in (0, 1])";
  if (max_distance < 0) bad << (bad.tellp() > 0 ? "; " : "") << "max_distance = " << max_distance << " (must be >= 0)";
  if (bad.tellp() > 0) throw InputError("", "BinaryMatchOptions", bad.str());
}

KeyFeatures detectOrbFeatures(const cv::Mat& image, const cv::Mat& mask, const OrbOptions& o) {
  o.validate();
  if (image.empty() || image.type() != CV_8UC1)
    throw InputError("", "image", "ORB detection needs a non-empty 8-bit gray (CV_8UC1) image");
  if (!mask.empty() && (mask.size() != image.size() || mask.type() != CV_8UC1))
    throw InputError("", "mask", "must be CV_8UC1 of the image's size");
  auto orb = cv::ORB::create(o.max_features, static_cast<float>(o.scale_factor), o.levels, o.edge_threshold, 0, 2,
                             cv::ORB::HARRIS_SCORE, o.patch_size, o.fast_threshold);
  KeyFeatures f;
  orb->detectAndCompute(image, mask, f.keypoints, f.descriptors);
  if (f.descriptors.empty()) f.descriptors = cv::Mat(0, 32, CV_8U);
  return f;
}

KeyFeatures detectOrbFeatures(const cv::Mat& image, const CentralCamera& camera, const OrbOptions& o) {
  return detectOrbFeatures(image, camera.fieldOfViewMask(), o);
}

std::vector<cv::DMatch> matchBinaryFeatures(const cv::Mat& query, const cv::Mat& train, const BinaryMatchOptions& o) {
  o.validate();
  std::vector<cv::DMatch> out;
  if (query.rows == 0 || train.rows == 0) return out;
  if (query.depth() != CV_8U || train.depth() != CV_8U || query.cols != train.cols)
    throw InputError("", "descriptors", "binary descriptors must be CV_8U with the same number of columns (" +
                                            std::to_string(query.cols) + " vs " + std::to_string(train.cols) + ")");
  cv::BFMatcher matcher(cv::NORM_HAMMING, false);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, train, knn, 2);
  std::unordered_map<int, std::size_t> by_train;  // train index -> position in out
  for (const auto& m : knn) {
    if (m.empty()) continue;
    const cv::DMatch& best = m[0];
    if (best.distance > o.max_distance) continue;
    if (m.size() > 1 && !(best.distance < o.ratio * m[1].distance)) continue;
    auto it = by_train.find(best.trainIdx);
    if (it == by_train.end()) {
      by_train.emplace(best.trainIdx, out.size());
      out.push_back(best);
    } else if (best.distance < out[it->second].distance) {
      out[it->second] = best;
    }
  }
  return out;
}

}  // namespace vmnav
