// Writes the images of a directory (name order) into an MJPG .avi, for the
// package test of examples/robot_loop.
//   vmnav_make_test_video IMAGE_DIR OUT.avi [FPS]
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: vmnav_make_test_video IMAGE_DIR OUT.avi [FPS]\n";
    return 2;
  }
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(argv[1]))
    if (e.path().extension() == ".pgm" || e.path().extension() == ".png") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "no images in " << argv[1] << '\n';
    return 2;
  }
  const double fps = argc > 3 ? std::stod(argv[3]) : 30.0;
  cv::VideoWriter writer;
  for (const auto& f : files) {
    cv::Mat gray = cv::imread(f, cv::IMREAD_GRAYSCALE), bgr;
    if (gray.empty()) {
      std::cerr << "cannot read " << f << '\n';
      return 2;
    }
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    if (!writer.isOpened() &&
        !writer.open(argv[2], cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, bgr.size(), true)) {
      std::cerr << "cannot open " << argv[2] << " for writing\n";
      return 2;
    }
    writer.write(bgr);
  }
  std::cout << files.size() << " frames -> " << argv[2] << '\n';
  return 0;
}
