#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/textured_image.h"
#include "vmnav/camera/camera_rig.h"
#include "vmnav/core/error.h"
#include "vmnav/tracking/feature_detector.h"
#include "vmnav/tracking/feature_matcher.h"

namespace vmnav {
namespace {

const char* kCube0 = "/usr/share/visp-images-data/ViSP-images/cube/image.0000.pgm";

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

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
  o.edge_threshold = -1;
  try {
    o.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("max_features"), std::string::npos) << msg;
    EXPECT_NE(msg.find("patch_size"), std::string::npos) << msg;
    EXPECT_NE(msg.find("edge_threshold = -1"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(FeatureDetectorOptions::memoryDefaults().validate());
  FeatureMatchOptions m;
  EXPECT_NO_THROW(m.validate());
  EXPECT_NO_THROW(FeatureMatchOptions::memoryDefaults().validate());
  m.ratio = 1.5;
  EXPECT_THROW(m.validate(), InputError);
  m.ratio = 0.8;
  m.max_distance = -1;
  EXPECT_NE(messageOf([&] { m.validate(); }).find("max_distance = -1"), std::string::npos);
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

// The contrast fallback (docs/design.md §2.6.2), both modes: a rich image is
// described exactly as without it; in a low-contrast one every strong corner is
// kept with its descriptor, weak ones are added only in the cells that were
// poor, and the total stays within max_features.
TEST(FeatureDetector, ContrastFallbackOnlyFillsRoomInPoorCells) {
  const cv::Mat rich = loadCube0();
  ASSERT_FALSE(rich.empty());
  cv::Mat faint;  // the same scene at a tenth of its contrast, dimmed
  rich.convertTo(faint, CV_8U, 0.1, 40.0);
  for (const bool bucketing : {true, false}) {
    SCOPED_TRACE(bucketing ? "tracking's bucketed detection" : "memory's plain detection");
    FeatureDetectorOptions on = bucketing ? FeatureDetectorOptions{} : FeatureDetectorOptions::memoryDefaults();
    on.max_features = 300;
    FeatureDetectorOptions off = on;
    off.min_fast_threshold = off.fast_threshold;
    const KeyFeatures rich_on = detectFeatures(rich, cv::Mat(), on), rich_off = detectFeatures(rich, cv::Mat(), off);
    ASSERT_EQ(rich_off.keypoints.size(), 300u);  // rich: it fills max_features at FAST 12
    ASSERT_EQ(rich_on.keypoints.size(), rich_off.keypoints.size());
    EXPECT_EQ(cv::norm(rich_on.descriptors, rich_off.descriptors, cv::NORM_HAMMING), 0.0);

    const KeyFeatures strong = detectFeatures(faint, cv::Mat(), off), all = detectFeatures(faint, cv::Mat(), on);
    ASSERT_TRUE(all.consistent());
    std::printf("[figures] %s, cube image at 10%% contrast: %zu corners at FAST 12, %zu with the fallback\n",
                bucketing ? "bucketed" : "plain", strong.keypoints.size(), all.keypoints.size());
    ASSERT_LT(strong.keypoints.size(), 300u);
    EXPECT_GT(all.keypoints.size(), strong.keypoints.size() + 50);
    EXPECT_LE(all.keypoints.size(), 300u);
    // The strong corners first, unchanged, with their descriptors.
    for (std::size_t i = 0; i < strong.keypoints.size(); ++i) {
      EXPECT_EQ(all.keypoints[i].pt, strong.keypoints[i].pt) << i;
      EXPECT_EQ(cv::norm(all.descriptors.row(static_cast<int>(i)), strong.descriptors.row(static_cast<int>(i)),
                         cv::NORM_HAMMING),
                0.0);
    }
    // The weak ones only in cells the strong pass left poor.
    const int cells = on.grid_cols * on.grid_rows;
    std::vector<int> count(cells, 0);
    auto cellOf = [&](const cv::KeyPoint& k) {
      return std::min(on.grid_rows - 1, static_cast<int>(k.pt.y * on.grid_rows / faint.rows)) * on.grid_cols +
             std::min(on.grid_cols - 1, static_cast<int>(k.pt.x * on.grid_cols / faint.cols));
    };
    // The strong pass before bucketing holds at least the returned strong corners.
    for (const auto& k : strong.keypoints) ++count[cellOf(k)];
    const double requested = bucketing ? on.max_features * on.oversampling : on.max_features;
    for (std::size_t i = strong.keypoints.size(); i < all.keypoints.size(); ++i)
      EXPECT_LT(count[cellOf(all.keypoints[i])], on.min_cell_share * requested / cells)
          << "weak corner " << i << " in a cell that was not poor";
  }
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

// The memory's mode (one match per train row) against OpenCV's brute force.
TEST(FeatureMatcher, UniqueTrainAgreesWithOpenCvBruteForce) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const int nq = 1 + static_cast<int>(rng() % 300), nt = 1 + static_cast<int>(rng() % 300);
    const int cols = trial % 3 == 0 ? 61 : 32;  // also a width that is not a multiple of 8
    cv::Mat q(nq, cols, CV_8U), t(nt, cols, CV_8U);
    cv::randu(q, 0, 256);
    cv::randu(t, 0, 256);
    // Plant near copies so that some matches pass the ratio test.
    for (int i = 0; i < std::min(nq, nt) / 2; ++i) {
      t.row(i).copyTo(q.row(i));
      q.at<uchar>(i, 0) ^= 0x3;
    }
    FeatureMatchOptions o = FeatureMatchOptions::memoryDefaults();
    o.ratio = 0.8;
    o.max_distance = 200;
    const auto ours = matchDescriptors(q, t, o);
    cv::BFMatcher bf(cv::NORM_HAMMING);
    std::vector<std::vector<cv::DMatch>> knn;
    bf.knnMatch(q, t, knn, 2);
    std::map<int, cv::DMatch> best_per_train;
    for (const auto& m : knn) {
      if (m.empty() || m[0].distance > o.max_distance) continue;
      if (m.size() > 1 && !(m[0].distance < o.ratio * m[1].distance)) continue;
      auto it = best_per_train.find(m[0].trainIdx);
      if (it == best_per_train.end() || m[0].distance < it->second.distance) best_per_train[m[0].trainIdx] = m[0];
    }
    ASSERT_EQ(ours.size(), best_per_train.size()) << "trial " << trial;
    for (const auto& m : ours) {
      ASSERT_TRUE(best_per_train.count(m.trainIdx));
      EXPECT_EQ(m.distance, best_per_train[m.trainIdx].distance);
    }
  }
  const FeatureMatchOptions memory = FeatureMatchOptions::memoryDefaults();
  EXPECT_TRUE(matchDescriptors(cv::Mat(0, 32, CV_8U), cv::Mat(5, 32, CV_8U), memory).empty());
  EXPECT_THROW(matchDescriptors(cv::Mat(3, 32, CV_8U), cv::Mat(3, 16, CV_8U), memory), InputError);
}

// Plain ORB (the memory's way) in a catadioptric field of view.
TEST(FeatureDetector, PlainOrbStaysInsideTheFieldOfView) {
  const CameraRig rig = loadCameraRig("catadioptric");
  const cv::Mat fov = rig.camera.fieldOfViewMask();
  const cv::Mat img = test::texturedImage(5, rig.camera.width(), rig.camera.height());  // texture everywhere
  const FeatureDetectorOptions o = FeatureDetectorOptions::memoryDefaults();
  const cv::Mat detect = featureDetectionMask(fov, o);
  const cv::Mat fov_copy = fov.clone();
  const KeyFeatures f = detectFeatures(img, detect, o);
  EXPECT_EQ(cv::norm(fov, fov_copy, cv::NORM_INF), 0.0);  // the caller's mask is untouched
  ASSERT_GT(f.keypoints.size(), 100u);
  EXPECT_TRUE(f.consistent());
  EXPECT_EQ(f.descriptors.cols, 32);
  const int r = o.patch_size / 2;
  for (const auto& kp : f.keypoints) {
    // The whole descriptor patch (level 0) is in the field of view.
    for (int dy = -r; dy <= r; dy += r)
      for (int dx = -r; dx <= r; dx += r) {
        const int x = static_cast<int>(std::lround(kp.pt.x)) + dx, y = static_cast<int>(std::lround(kp.pt.y)) + dy;
        if (dx * dx + dy * dy > r * r) continue;
        ASSERT_GT(fov.at<uchar>(y, x), 0) << kp.pt;
      }
  }
  FeatureDetectorOptions bad = FeatureDetectorOptions::memoryDefaults();
  bad.max_features = 2;
  bad.scale_factor = 3.0;
  const std::string msg = messageOf([&] { bad.validate(); });
  EXPECT_NE(msg.find("max_features = 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scale_factor = 3"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vmnav
