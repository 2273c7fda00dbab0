#include "vmnav/robot/image_sequence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {

ImageSequenceSource::ImageSequenceSource(const std::string& dir, const ImageSequenceOptions& options)
    : dir_(dir), options_(options) {
  if (!(options.rate > 0) || !std::isfinite(options.rate))
    throw InputError("image sequence", "rate", "must be > 0 Hz, got " + formatValue(options.rate));
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "", "not a directory of images");
  static const std::vector<std::string> exts = {".png", ".pgm", ".ppm", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (std::find(exts.begin(), exts.end(), ext) != exts.end()) files_.push_back(e.path().string());
  }
  if (ec) throw InputError(dir, "", "cannot list directory: " + ec.message());
  std::sort(files_.begin(), files_.end());
  if (files_.empty()) throw InputError(dir, "", "no image files (png, pgm, ppm, jpg, bmp, tif)");
  const fs::path times = fs::path(dir) / "times.txt";
  if (fs::exists(times, ec)) {
    std::ifstream in(times);
    double t;
    int line = 0;
    std::string text;
    while (std::getline(in, text)) {
      ++line;
      if (text.empty() || text[0] == '#') continue;
      try {
        std::size_t used = 0;
        t = std::stod(text, &used);
      } catch (const std::exception&) {
        throw InputError(times.string() + ":" + std::to_string(line), "", "expected a time in seconds, got '" + text + "'");
      }
      if (!std::isfinite(t) || (!times_.empty() && t < times_.back()))
        throw InputError(times.string() + ":" + std::to_string(line), "", "times must be finite and non-decreasing");
      times_.push_back(t);
    }
    if (times_.size() != files_.size())
      throw InputError(times.string(), "", "holds " + std::to_string(times_.size()) + " times for " +
                                               std::to_string(files_.size()) + " images");
  }
}

cv::Mat ImageSequenceSource::read(std::size_t i) const {
  const std::string& f = files_.at(i);
  cv::Mat img = cv::imread(f, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw InputError(f, "", "cannot decode image");
  if (img.depth() == CV_16U) img.convertTo(img, CV_8U, 1.0 / 256);
  if (img.depth() != CV_8U) throw InputError(f, "", "unsupported pixel type (expected 8 or 16 bit)");
  if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  else if (img.channels() == 4) cv::cvtColor(img, img, cv::COLOR_BGRA2GRAY);
  if ((options_.expected_width > 0 && img.cols != options_.expected_width) ||
      (options_.expected_height > 0 && img.rows != options_.expected_height))
    throw InputError(f, "", "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                ", the camera expects " + std::to_string(options_.expected_width) + "x" +
                                std::to_string(options_.expected_height));
  return img;
}

std::optional<Frame> ImageSequenceSource::next() {
  if (pos_ >= files_.size()) return std::nullopt;
  Frame f;
  f.index = static_cast<int>(pos_);
  f.timestamp = times_.empty() ? pos_ / options_.rate : times_[pos_];
  f.image = read(pos_);
  ++pos_;
  return f;
}

}  // namespace vmnav
