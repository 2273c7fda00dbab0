#include "vmnav/tracking/patch_search.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PatchSearchOptions::validate() const {
  internal::OptionErrors e("PatchSearchOptions");
  e.require(patch_size >= 5 && patch_size % 2 == 1, "patch_size", patch_size, "must be odd and >= 5 px");
  e.require(search_radius >= 1, "search_radius", search_radius, "must be >= 1 px");
  e.require(pyramid_levels >= 0 && pyramid_levels <= 3, "pyramid_levels", pyramid_levels, "must be in [0, 3]");
  e.require(refine_radius >= 1, "refine_radius", refine_radius, "must be >= 1 px");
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

/// The best match of `key`'s patch (side 2h+1) centred at `at` within `r` px of
/// `guess` in `image`: its sub-pixel centre, score and the best score farther
/// than h from it; false when a window leaves the image.
struct Match {
  cv::Point2f centre;
  double best = -1.0, second = -1.0;
};

bool matchAt(const cv::Mat& key, const cv::Mat& image, cv::Point at, cv::Point guess, int h, int r, Match& m) {
  const cv::Rect bounds(0, 0, image.cols, image.rows);
  const cv::Rect patch(at.x - h, at.y - h, 2 * h + 1, 2 * h + 1);
  // The searched area, clipped to the image (displacements out of it are not searched).
  const cv::Rect area = cv::Rect(guess.x - h - r, guess.y - h - r, 2 * (h + r) + 1, 2 * (h + r) + 1) & bounds;
  if ((patch & bounds) != patch || area.width < 2 * h + 3 || area.height < 2 * h + 3) return false;
  cv::Mat score;
  cv::matchTemplate(image(area), key(patch), score, cv::TM_CCOEFF_NORMED);
  cv::Point peak;
  cv::minMaxLoc(score, nullptr, &m.best, nullptr, &peak);
  cv::Mat rest = score.clone();
  cv::rectangle(rest, cv::Rect(peak.x - h, peak.y - h, 2 * h + 1, 2 * h + 1), cv::Scalar(-1.0), cv::FILLED);
  m.second = -1.0;
  cv::minMaxLoc(rest, nullptr, &m.second);
  double dx = 0.0, dy = 0.0;
  if (peak.x > 0 && peak.x + 1 < score.cols)
    dx = vertex(score.at<float>(peak.y, peak.x - 1), m.best, score.at<float>(peak.y, peak.x + 1));
  if (peak.y > 0 && peak.y + 1 < score.rows)
    dy = vertex(score.at<float>(peak.y - 1, peak.x), m.best, score.at<float>(peak.y + 1, peak.x));
  // Score (0, 0) is the patch placed at the area's corner: centre at corner + (h, h).
  m.centre = cv::Point2f(static_cast<float>(area.x + h + peak.x + dx), static_cast<float>(area.y + h + peak.y + dy));
  return true;
}

}  // namespace

std::vector<std::optional<cv::Point2f>> searchPatches(const cv::Mat& key_image, const cv::Mat& image,
                                                      const std::vector<cv::Point2f>& key_points,
                                                      const PatchSearchOptions& options) {
  options.validate();
  if (key_image.type() != CV_8UC1 || image.type() != CV_8UC1 || key_image.size() != image.size())
    throw InputError("searchPatches", "image", "8-bit gray images of the same size are required");
  const int levels = options.pyramid_levels;
  std::vector<cv::Mat> keys{key_image}, images{image};
  for (int l = 1; l <= levels; ++l) {
    cv::Mat k, i;
    cv::pyrDown(keys.back(), k);
    cv::pyrDown(images.back(), i);
    keys.push_back(k);
    images.push_back(i);
  }
  std::vector<std::optional<cv::Point2f>> found(key_points.size());
  const int h = options.patch_size / 2;
  const double top = std::pow(2.0, levels);
  const int h_top = std::max(2, static_cast<int>(std::lround(h / top)));
  const int r_top = std::max(1, static_cast<int>(std::ceil(options.search_radius / top)));
  for (std::size_t i = 0; i < key_points.size(); ++i) {
    const cv::Point at(cvRound(key_points[i].x), cvRound(key_points[i].y));
    const cv::Rect patch(at.x - h, at.y - h, 2 * h + 1, 2 * h + 1);
    if ((patch & cv::Rect(0, 0, image.cols, image.rows)) != patch) continue;
    cv::Scalar mean, stddev;
    cv::meanStdDev(key_image(patch), mean, stddev);
    if (stddev[0] < options.min_patch_stddev) continue;
    // The wide search at the top level, with the uniqueness test there.
    const cv::Point at_top(cvRound(key_points[i].x / top), cvRound(key_points[i].y / top));
    Match m;
    if (!matchAt(keys[levels], images[levels], at_top, at_top, h_top, r_top, m)) continue;
    if (!(m.best >= options.min_score) || m.best - m.second < options.min_peak_margin) continue;
    cv::Point2f centre = m.centre;
    cv::Point at_prev = at_top;
    // Refinement at each finer level around the coarser match.
    bool ok = true;
    for (int l = levels - 1; l >= 0 && ok; --l) {
      const double scale = std::pow(2.0, l);
      const int hl = l == 0 ? h : std::max(2, static_cast<int>(std::lround(h / scale)));
      const cv::Point at_l(cvRound(key_points[i].x / scale), cvRound(key_points[i].y / scale));
      // The displacement found one level up, at this level.
      const cv::Point2f shift = 2.f * (centre - cv::Point2f(at_prev));
      const cv::Point guess(cvRound(at_l.x + shift.x), cvRound(at_l.y + shift.y));
      ok = matchAt(keys[l], images[l], at_l, guess, hl, options.refine_radius, m) && m.best >= options.min_score;
      centre = m.centre;
      at_prev = at_l;
    }
    if (!ok) continue;
    // The match is of the patch centred at the rounded key point.
    found[i] = cv::Point2f(static_cast<float>(centre.x + (key_points[i].x - at.x)),
                           static_cast<float>(centre.y + (key_points[i].y - at.y)));
  }
  return found;
}

}  // namespace vmnav
