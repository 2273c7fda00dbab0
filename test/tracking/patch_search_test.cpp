// Patch search by normalized correlation around the key positions: known shifts
// recovered to a fraction of a pixel, insensitive to gain, and no answer on flat
// or repeated texture, out of the image, or with bad options.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"
#include "vmnav/tracking/patch_search.h"

using namespace vmnav;

namespace {

/// A smooth random texture (seeded), 8-bit.
cv::Mat texture(int w, int h, std::uint64_t seed) {
  cv::Mat noise(h, w, CV_32F);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.f, 1.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) noise.at<float>(y, x) = g(rng);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::Mat out;
  cv::normalize(noise, noise, 30, 225, cv::NORM_MINMAX);
  noise.convertTo(out, CV_8U);
  return out;
}

/// `img` moved by (dx, dy) px (sub-pixel, bilinear).
cv::Mat shifted(const cv::Mat& img, double dx, double dy) {
  cv::Mat out;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(img, out, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

std::vector<cv::Point2f> grid(int w, int h, int step, int margin) {
  std::vector<cv::Point2f> p;
  for (int y = margin; y < h - margin; y += step)
    for (int x = margin; x < w - margin; x += step) p.emplace_back(static_cast<float>(x), static_cast<float>(y));
  return p;
}

}  // namespace

TEST(PatchSearch, RecoversKnownShiftsToAFractionOfAPixel) {
  const cv::Mat key = texture(320, 240, 3);
  const auto points = grid(320, 240, 20, 60);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  double worst = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const double dx = u(rng), dy = u(rng);
    const cv::Mat view = shifted(key, dx, dy);
    const auto found = searchPatches(key, view, points);
    int n = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!found[i]) continue;
      ++n;
      worst = std::max(worst, std::hypot(found[i]->x - points[i].x - dx, found[i]->y - points[i].y - dy));
    }
    EXPECT_GE(n, static_cast<int>(0.9 * points.size())) << "shift " << dx << ", " << dy;
  }
  std::printf("[figures] patch search: worst position error %.3f px over 10 random shifts up to 30 px\n", worst);
  EXPECT_LE(worst, 0.5);  // measured 0.36 px (parabola vertex on the correlation peak)
}

TEST(PatchSearch, InsensitiveToGainAndOffset) {
  const cv::Mat key = texture(200, 200, 5);
  cv::Mat view;
  shifted(key, 4.0, -7.0).convertTo(view, CV_8U, 0.6, 20.0);
  const auto points = grid(200, 200, 25, 60);
  const auto found = searchPatches(key, view, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(found[i].has_value()) << i;
    EXPECT_NEAR(found[i]->x - points[i].x, 4.0, 0.25);
    EXPECT_NEAR(found[i]->y - points[i].y, -7.0, 0.25);
  }
}

TEST(PatchSearch, NoAnswerOnFlatOrRepeatedTextureOrNearTheBorder) {
  const cv::Mat flat(200, 200, CV_8U, cv::Scalar(120));
  EXPECT_FALSE(searchPatches(flat, flat, {{100.f, 100.f}})[0].has_value());
  // Vertical stripes of period 10 px: every 10 px along x matches as well.
  cv::Mat stripes(200, 200, CV_8U);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x)
      stripes.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(128 + 80 * std::sin(2 * M_PI * x / 10.0));
  EXPECT_FALSE(searchPatches(stripes, stripes, {{100.f, 100.f}})[0].has_value());
  // The patch leaves the image; near the border the search area is clipped.
  const cv::Mat tex = texture(200, 200, 7);
  EXPECT_FALSE(searchPatches(tex, tex, {{5.f, 100.f}})[0].has_value());
  const auto near_border = searchPatches(tex, shifted(tex, 3.0, 0.0), {{12.f, 100.f}})[0];
  ASSERT_TRUE(near_border.has_value());
  EXPECT_NEAR(near_border->x, 15.0, 0.3);
}

TEST(PatchSearch, BadInputsThrowNamingTheField) {
  const cv::Mat tex = texture(100, 100, 9);
  EXPECT_THROW(searchPatches(tex, tex(cv::Rect(0, 0, 50, 50)).clone(), {}), InputError);
  cv::Mat color;
  cv::cvtColor(tex, color, cv::COLOR_GRAY2BGR);
  EXPECT_THROW(searchPatches(tex, color, {}), InputError);
  PatchSearchOptions o;
  o.patch_size = 8;
  o.search_radius = 0;
  o.min_score = std::nan("");
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("patch_size = 8"), std::string::npos) << m;
    EXPECT_NE(m.find("search_radius = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("min_score = nan"), std::string::npos) << m;
  }
}
