#pragma once
/// @file
/// A seeded random textured image, shared by the feature and memory tests.

#include <algorithm>
#include <random>

#include <opencv2/imgproc.hpp>

namespace vmnav::test {

/// A random textured 8-bit image (blobs, lines and noise): plenty of corners.
inline cv::Mat texturedImage(unsigned seed, int w, int h) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> gray(0, 255), xs(0, w - 1), ys(0, h - 1), rad(2, std::max(3, w / 12));
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(gray(rng)));
  for (int i = 0; i < 60; ++i)
    cv::circle(img, {xs(rng), ys(rng)}, rad(rng), cv::Scalar(gray(rng)), cv::FILLED, cv::LINE_AA);
  for (int i = 0; i < 30; ++i)
    cv::rectangle(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), cv::FILLED);
  for (int i = 0; i < 25; ++i)
    cv::line(img, {xs(rng), ys(rng)}, {xs(rng), ys(rng)}, cv::Scalar(gray(rng)), 1 + static_cast<int>(rng() % 3));
  cv::Mat noise(h, w, CV_8UC1);
  cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, 0, 12);  // seeded: the same seed gives the same image
  img += noise;
  return img;
}

}  // namespace vmnav::test
