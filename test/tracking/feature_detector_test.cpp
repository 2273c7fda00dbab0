#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

const char* kCube0 = "/usr/share/visp-images-data/ViSP-images/cube/image.0000.pgm";

cv::Mat loadCube0() {
  cv::Mat im = cv::imread(kCube0, cv::IMREAD_GRAYSCALE);
  if (im.empty()) ADD_FAILURE() << "missing " << kCube0 << " (package visp-images-data)";
  return im;
}

TEST(FeatureDetector, OptionsValidateNamesEveryBadField) {
  FeatureDetectorOptions o;
  EXPECT_NO_THROW(o.validate());
  o.max_features = 0;
  o.patch_size = 8;
  try {
    o.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("max_features"), std::string::npos) << msg;
    EXPECT_NE(msg.find("patch_size"), std::string::npos) << msg;
  }
  FeatureMatchOptions m;
  EXPECT_NO_THROW(m.validate());
  m.ratio = 1.5;
  EXPECT_THROW(m.validate(), InputError);
}

TEST(FeatureDetector, RejectsBadImages) {
  EXPECT_THROW(detectFeatures(cv::Mat()), InputError);
  EXPECT_THROW(detectFeatures(cv::Mat(10, 10, CV_32F, 0.f)), InputError);
  cv::Mat im(100, 100, CV_8U, cv::Scalar(0));
  EXPECT_THROW(detectFeatures(im, cv::Mat(50, 50, CV_8U)), InputError);
  KeyFeatures flat = detectFeatures(im);
  EXPECT_TRUE(flat.keypoints.empty());
  EXPECT_TRUE(flat.consistent());
}

TEST(FeatureDetector, SpreadInsideMaskAndBounded) {
  cv::Mat im = loadCube0();
  ASSERT_FALSE(im.empty());
  cv::Mat mask(im.size(), CV_8U, cv::Scalar(0));
  cv::circle(mask, cv::Point(im.cols / 2, im.rows / 2), 130, cv::Scalar(255), -1);
  FeatureDetectorOptions o;
  o.max_features = 300;
  KeyFeatures f = detectFeatures(im, mask, o);
  ASSERT_TRUE(f.consistent());
  EXPECT_EQ(f.descriptors.cols, 32);
  EXPECT_GT(f.keypoints.size(), 200u);
  EXPECT_LE(f.keypoints.size(), 300u);
  // Inside the mask, at least a patch radius from its edge.
  for (const auto& k : f.keypoints) {
    const double r = std::hypot(k.pt.x - im.cols / 2, k.pt.y - im.rows / 2);
    EXPECT_LT(r, 130.0 - 10.0);
  }
  // Spread: every quadrant of the disc has a fair share.
  int quad[4] = {0, 0, 0, 0};
  for (const auto& k : f.keypoints)
    ++quad[(k.pt.x > im.cols / 2 ? 1 : 0) + (k.pt.y > im.rows / 2 ? 2 : 0)];
  for (int q : quad) EXPECT_GT(q, static_cast<int>(f.keypoints.size()) / 8);
  // Deterministic.
  KeyFeatures g = detectFeatures(im, mask, o);
  ASSERT_EQ(f.keypoints.size(), g.keypoints.size());
  EXPECT_EQ(cv::norm(f.descriptors, g.descriptors, cv::NORM_HAMMING), 0.0);
}

TEST(FeatureMatcher, MatchesUnderKnownHomography) {
  cv::Mat im = loadCube0();
  ASSERT_FALSE(im.empty());
  // Rotation 8 deg, scale 1.1, shift: a known warp.
  cv::Mat H = cv::getRotationMatrix2D(cv::Point2f(190, 140), 8.0, 1.1);
  H.push_back(cv::Mat((cv::Mat_<double>(1, 3) << 0, 0, 1)));
  H.at<double>(0, 2) += 6;
  cv::Mat warped;
  cv::warpPerspective(im, warped, H, im.size(), cv::INTER_LINEAR);
  KeyFeatures a = detectFeatures(im), b = detectFeatures(warped);
  std::vector<cv::DMatch> m = matchFeatures(a, b);
  ASSERT_GT(m.size(), 100u);
  int good = 0;
  for (const auto& d : m) {
    ASSERT_GE(d.queryIdx, 0);
    ASSERT_LT(d.queryIdx, static_cast<int>(a.keypoints.size()));
    ASSERT_LT(d.trainIdx, static_cast<int>(b.keypoints.size()));
    std::vector<cv::Point2f> p{a.keypoints[d.queryIdx].pt}, q;
    cv::perspectiveTransform(p, q, H);
    if (cv::norm(q[0] - b.keypoints[d.trainIdx].pt) < 3.0) ++good;
  }
  EXPECT_GT(good, 0.9 * m.size());
  for (std::size_t i = 1; i < m.size(); ++i) EXPECT_LT(m[i - 1].queryIdx, m[i].queryIdx);
  EXPECT_TRUE(matchFeatures(KeyFeatures{}, b).empty());
}

}  // namespace
}  // namespace vmnav
