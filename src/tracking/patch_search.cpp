#include "vmnav/tracking/patch_search.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "tracking/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PatchSearchOptions::validate() const {
  internal::OptionErrors e("PatchSearchOptions");
  e.require(patch_size >= 5 && patch_size % 2 == 1, "patch_size", patch_size, "must be odd and >= 5 px");
  e.require(search_radius >= 1, "search_radius", search_radius, "must be >= 1 px");
  e.require(std::isfinite(min_score) && min_score > 0 && min_score <= 1, "min_score", min_score, "must be in (0, 1]");
  e.require(std::isfinite(min_peak_margin) && min_peak_margin >= 0, "min_peak_margin", min_peak_margin,
            "must be >= 0");
  e.require(std::isfinite(min_patch_stddev) && min_patch_stddev >= 0, "min_patch_stddev", min_patch_stddev,
            "must be >= 0");
  e.throwIfAny();
}

namespace {

/// Offset in (-0.5, 0.5) of the parabola's vertex through three samples.
double vertex(double a, double b, double c) {
  const double d = a - 2 * b + c;
  return d < 0 ? std::clamp(0.5 * (a - c) / d, -0.5, 0.5) : 0.0;
}

}  // namespace

std::vector<std::optional<cv::Point2f>> searchPatches(const cv::Mat& key_image, const cv::Mat& image,
                                                      const std::vector<cv::Point2f>& key_points,
                                                      const PatchSearchOptions& options) {
  options.validate();
  if (key_image.type() != CV_8UC1 || image.type() != CV_8UC1 || key_image.size() != image.size())
    throw InputError("searchPatches", "image", "8-bit gray images of the same size are required");
  std::vector<std::optional<cv::Point2f>> found(key_points.size());
  const int h = options.patch_size / 2, r = options.search_radius;
  const cv::Rect bounds(0, 0, image.cols, image.rows);
  for (std::size_t i = 0; i < key_points.size(); ++i) {
    const int x = cvRound(key_points[i].x), y = cvRound(key_points[i].y);
    const cv::Rect patch(x - h, y - h, 2 * h + 1, 2 * h + 1);
    const cv::Rect area(x - h - r, y - h - r, 2 * (h + r) + 1, 2 * (h + r) + 1);
    if ((patch & bounds) != patch || (area & bounds) != area) continue;
    cv::Scalar mean, stddev;
    cv::meanStdDev(key_image(patch), mean, stddev);
    if (stddev[0] < options.min_patch_stddev) continue;
    cv::Mat score;
    cv::matchTemplate(image(area), key_image(patch), score, cv::TM_CCOEFF_NORMED);
    double best = 0.0;
    cv::Point at;
    cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
    if (!(best >= options.min_score)) continue;
    // The best score away from the peak: another match of a repeated texture.
    cv::Mat rest = score.clone();
    cv::rectangle(rest, cv::Rect(at.x - h, at.y - h, 2 * h + 1, 2 * h + 1), cv::Scalar(-1.0), cv::FILLED);
    double second = -1.0;
    cv::minMaxLoc(rest, nullptr, &second);
    if (best - second < options.min_peak_margin) continue;
    double dx = 0.0, dy = 0.0;
    if (at.x > 0 && at.x + 1 < score.cols)
      dx = vertex(score.at<float>(at.y, at.x - 1), best, score.at<float>(at.y, at.x + 1));
    if (at.y > 0 && at.y + 1 < score.rows)
      dy = vertex(score.at<float>(at.y - 1, at.x), best, score.at<float>(at.y + 1, at.x));
    // The score's origin is the patch placed at the area's corner.
    found[i] = cv::Point2f(static_cast<float>(key_points[i].x + (at.x - r) + dx),
                           static_cast<float>(key_points[i].y + (at.y - r) + dy));
  }
  return found;
}

}  // namespace vmnav
