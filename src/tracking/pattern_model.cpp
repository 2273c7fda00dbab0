#include "vmnav/tracking/pattern_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "tracking/sampling_internal.h"
#include "vmnav/core/error.h"

namespace vmnav {

void PatternModelOptions::validate() const {
  internal::OptionErrors e("PatternModelOptions");
  e.require(num_points >= 3, "num_points", num_points, "must be >= 3");
  e.require(num_samples >= 4 && num_samples <= 256, "num_samples", num_samples,
            "must be in [4, 256]");
  e.require(sample_step > 0.0 && std::isfinite(sample_step), "sample_step", sample_step,
            "must be > 0 px");
  e.require(blur_sigma >= 0.0 && std::isfinite(blur_sigma), "blur_sigma", blur_sigma,
            "must be >= 0 px");
  e.require(canny_low > 0.0, "canny_low", canny_low, "must be > 0");
  e.require(canny_high >= canny_low, "canny_high", canny_high, "must be >= canny_low");
  e.require(poly_epsilon > 0.0 && std::isfinite(poly_epsilon), "poly_epsilon", poly_epsilon,
            "must be > 0 px");
  e.require(min_contour_length >= 0.0, "min_contour_length", min_contour_length,
            "must be >= 0 px");
  e.require(min_gradient >= 0.0, "min_gradient", min_gradient, "must be >= 0");
  e.require(autocorr_shifts >= 1 && autocorr_shifts < num_samples, "autocorr_shifts",
            autocorr_shifts, "must be in [1, num_samples)");
  e.require(min_slope > 0.0 && std::isfinite(min_slope), "min_slope", min_slope,
            "must be > 0 1/px");
  e.require(min_points >= 3 && min_points <= num_points, "min_points", min_points,
            "must be in [3, num_points]");
  e.throwIfAny();
}

namespace {

struct Candidate {
  cv::Point2f p;
  float phi;
  float mag;
};

// Zero-mean, unit-norm copy of a profile; false when flat.
bool normalizeProfile(std::vector<float>& v) {
  double mean = 0.0;
  for (float x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double nn = 0.0;
  for (float& x : v) {
    x = static_cast<float>(x - mean);
    nn += static_cast<double>(x) * x;
  }
  if (nn < 1e-6) return false;
  const float inv = static_cast<float>(1.0 / std::sqrt(nn));
  for (float& x : v) x *= inv;
  return true;
}

double autoCorrelation(const cv::Mat& gray, cv::Point2f p, float phi, const float* model,
                       int n, double step, double lambda) {
  const float gx = std::cos(phi), gy = std::sin(phi);
  std::vector<float> obs(static_cast<std::size_t>(n));
  const float px = p.x + static_cast<float>(lambda) * gx, py = p.y + static_cast<float>(lambda) * gy;
  if (!internal::sampleProfile(gray, px, py, gx, gy, static_cast<float>(step), n, obs.data()))
    return std::numeric_limits<double>::quiet_NaN();
  return internal::centredCorrelation(model, obs.data(), n);
}

}  // namespace

double patternAutoCorrelation(const cv::Mat& gray, const PatternModel& model, int j,
                              double lambda) {
  const auto& pt = model.points.at(static_cast<std::size_t>(j));
  return autoCorrelation(gray, model.keyPoint(j), pt.phi,
                         model.profiles.data() + static_cast<std::size_t>(j) * model.num_samples,
                         model.num_samples, model.sample_step, lambda);
}

PatternModel buildPatternModel(const cv::Mat& gray, const cv::Rect2f& window,
                               const PatternModelOptions& o) {
  o.validate();
  if (gray.empty() || gray.type() != CV_8UC1)
    throw InputError("", "image", "buildPatternModel needs a non-empty 8-bit gray image");
  PatternModel m;
  m.num_samples = o.num_samples;
  m.sample_step = o.sample_step;
  const cv::Rect2f img(0.f, 0.f, static_cast<float>(gray.cols), static_cast<float>(gray.rows));
  m.window = window & img;
  m.centre = cv::Point2f(m.window.x + 0.5f * m.window.width, m.window.y + 0.5f * m.window.height);
  if (m.window.width < 8.f || m.window.height < 8.f) {
    m.reason = "window outside the image or smaller than 8 px";
    return m;
  }

  // Work on the window grown by a margin so that gradients at its border are sound.
  const int margin = 3;
  cv::Rect roi(static_cast<int>(std::floor(m.window.x)) - margin,
               static_cast<int>(std::floor(m.window.y)) - margin,
               static_cast<int>(std::ceil(m.window.width)) + 2 * margin,
               static_cast<int>(std::ceil(m.window.height)) + 2 * margin);
  roi &= cv::Rect(0, 0, gray.cols, gray.rows);
  cv::Mat sub = gray(roi), smooth;
  if (o.blur_sigma > 0.0)
    cv::GaussianBlur(sub, smooth, cv::Size(0, 0), o.blur_sigma);
  else
    smooth = sub.clone();
  cv::Mat dx, dy, edges;
  cv::Sobel(smooth, dx, CV_32F, 1, 0, 3, 1.0 / 8.0);  // gray levels per px
  cv::Sobel(smooth, dy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::Canny(smooth, edges, o.canny_low, o.canny_high, 3, true);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);

  // Candidates along the polygon sides, one per px, with a usable gradient and a
  // full profile inside the image.
  std::vector<Candidate> cand;
  const float half_len = 0.5f * static_cast<float>((o.num_samples - 1) * o.sample_step);
  for (const auto& c : contours) {
    if (cv::arcLength(c, true) < o.min_contour_length) continue;
    std::vector<cv::Point> poly;
    cv::approxPolyDP(c, poly, o.poly_epsilon, true);
    if (poly.size() < 2) continue;
    std::vector<cv::Point2f> poly_img;
    for (const auto& q : poly)
      poly_img.emplace_back(static_cast<float>(q.x + roi.x), static_cast<float>(q.y + roi.y));
    m.polygons.push_back(poly_img);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const cv::Point2f a = poly[i], b = poly[(i + 1) % poly.size()];
      const float len = static_cast<float>(cv::norm(b - a));
      const int steps = std::max(1, static_cast<int>(len));
      for (int t = 0; t < steps; ++t) {
        const cv::Point2f q = a + (b - a) * (static_cast<float>(t) / steps);
        const int qx = cvRound(q.x), qy = cvRound(q.y);
        if (qx < 0 || qy < 0 || qx >= roi.width || qy >= roi.height) continue;
        const cv::Point2f pimg(q.x + roi.x, q.y + roi.y);
        if (!m.window.contains(pimg)) continue;
        const float gxv = dx.at<float>(qy, qx), gyv = dy.at<float>(qy, qx);
        const float mag = std::hypot(gxv, gyv);
        if (mag < o.min_gradient || mag <= 0.f) continue;
        const float phi = std::atan2(gyv, gxv);
        const float ux = std::cos(phi), uy = std::sin(phi);
        const float ext = half_len + static_cast<float>(o.autocorr_shifts * o.sample_step);
        if (!internal::segmentInside(gray, pimg.x - ext * ux, pimg.y - ext * uy, 2.f * ext * ux,
                                     2.f * ext * uy, 2))
          continue;
        cand.push_back({pimg, phi, mag});
      }
    }
  }
  if (cand.empty()) {
    m.reason = "no contour with a usable gradient in the window";
    return m;
  }

  // Farthest-point sampling from the strongest gradient: well spread points.
  // Each pick is then checked for distinctiveness (profile not flat, steep enough
  // auto-correlation); rejected picks are skipped.
  std::vector<float> dist(cand.size(), std::numeric_limits<float>::max());
  std::vector<char> used(cand.size(), 0);
  std::size_t next = 0;
  for (std::size_t i = 1; i < cand.size(); ++i)
    if (cand[i].mag > cand[next].mag) next = i;
  const int ns = o.num_samples;
  std::vector<float> prof(static_cast<std::size_t>(ns));
  const int max_picks = static_cast<int>(std::min<std::size_t>(cand.size(), 8 * o.num_points));
  for (int pick = 0; pick < max_picks && static_cast<int>(m.points.size()) < o.num_points; ++pick) {
    used[next] = 1;
    const Candidate& c = cand[next];
    // Update the distances and choose the next farthest candidate now.
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const float d = static_cast<float>(cv::norm(cand[i].p - c.p));
      dist[i] = std::min(dist[i], d);
    }
    const Candidate chosen = c;
    std::size_t far = next;
    float best = -1.f;
    for (std::size_t i = 0; i < cand.size(); ++i)
      if (!used[i] && dist[i] > best) {
        best = dist[i];
        far = i;
      }

    const float ux = std::cos(chosen.phi), uy = std::sin(chosen.phi);
    bool ok = internal::sampleProfile(gray, chosen.p.x, chosen.p.y, ux, uy,
                                      static_cast<float>(o.sample_step), ns, prof.data()) &&
              normalizeProfile(prof);
    double w = 0.0;
    if (ok) {
      // Least-squares line C(λ) ≈ 1 - W |λ| through (0, 1) on shifts ±k·delta.
      double num = 0.0, den = 0.0;
      for (int k = 1; k <= o.autocorr_shifts && ok; ++k) {
        const double lam = k * o.sample_step;
        for (double sgn : {-1.0, 1.0}) {
          const double c_l = autoCorrelation(gray, chosen.p, chosen.phi, prof.data(), ns,
                                             o.sample_step, sgn * lam);
          if (std::isnan(c_l)) {
            ok = false;
            break;
          }
          num += lam * (1.0 - c_l);
          den += lam * lam;
        }
      }
      if (ok) w = num / den;
      ok = ok && w >= o.min_slope;
    }
    if (ok) {
      PatternPoint pp;
      pp.offset = chosen.p - m.centre;
      pp.phi = chosen.phi;
      pp.slope = static_cast<float>(w);
      m.points.push_back(pp);
      m.profiles.insert(m.profiles.end(), prof.begin(), prof.end());
    }
    if (best < 0.f) break;  // every candidate used
    next = far;
  }
  if (static_cast<int>(m.points.size()) < o.min_points) {
    m.reason = "only " + std::to_string(m.points.size()) + " distinctive contour points (need " +
               std::to_string(o.min_points) + ")";
    return m;
  }
  m.valid = true;
  return m;
}

}  // namespace vmnav
