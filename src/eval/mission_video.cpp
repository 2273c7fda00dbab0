#include "vmnav/eval/mission_video.h"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vmnav/core/error.h"

namespace vmnav {

struct MissionVideoWriter::Impl {
  cv::VideoWriter writer;
  std::string path;
  double fps = 30;
};

MissionVideoWriter::MissionVideoWriter(const std::string& path, double fps) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->fps = fps;
}

MissionVideoWriter::~MissionVideoWriter() = default;

cv::Mat MissionVideoWriter::compose(const cv::Mat& current, const cv::Mat& key, const NavigationStepReport& r) {
  cv::Mat left, right;
  cv::cvtColor(current, left, cv::COLOR_GRAY2BGR);
  if (key.empty() || key.size() != current.size()) {
    right = cv::Mat(current.size(), CV_8UC3, cv::Scalar(30, 30, 30));
  } else {
    cv::cvtColor(key, right, cv::COLOR_GRAY2BGR);
  }
  for (std::size_t i = 0; i < r.cur_points.size(); ++i) {
    cv::circle(left, r.cur_points[i], 3, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
    if (i < r.key_points.size()) {
      cv::line(left, r.cur_points[i], r.key_points[i], cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
      cv::circle(right, r.key_points[i], 3, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
    }
  }
  cv::Mat canvas;
  cv::hconcat(left, right, canvas);
  cv::Mat banner(56, canvas.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  char line1[256], line2[256];
  std::snprintf(line1, sizeof line1, "t=%.2fs  %s  target key %d  inliers %d", r.timestamp,
                toString(r.phase).c_str(), r.target_key, r.inliers);
  if (r.estimate_ok)
    std::snprintf(line2, sizeof line2, "s=%+.3f m  y=%+.3f m  theta=%+.2f deg  V=%.3f m/s  omega=%+.2f deg/s",
                  r.state.s, r.state.y, r.state.theta * 180 / M_PI, r.command.v, r.command.omega * 180 / M_PI);
  else
    std::snprintf(line2, sizeof line2, "no estimate  V=%.3f m/s  omega=%+.2f deg/s  %s", r.command.v,
                  r.command.omega * 180 / M_PI, r.event.c_str());
  cv::putText(banner, line1, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::putText(banner, line2, {8, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  cv::Mat out;
  cv::vconcat(banner, canvas, out);
  return out;
}

void MissionVideoWriter::write(const cv::Mat& current, const cv::Mat& key, const NavigationStepReport& report) {
  if (current.empty()) return;
  cv::Mat frame = compose(current, key, report);
  if (!impl_->writer.isOpened()) {
    const int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    if (!impl_->writer.open(impl_->path, fourcc, impl_->fps, frame.size(), true))
      throw InputError(impl_->path, "", "cannot open a video writer (MJPG)");
  }
  impl_->writer.write(frame);
}

}  // namespace vmnav
