// Writes the small synthetic memory of the ROS tests: one path "P0" of three
// key images of random texture (the perspective camera, 640x480), and each key
// image again as a binary PGM (key_<index>.pgm) for the test to publish.
//   vmnav_ros_test_memory OUT_DIR        writes OUT_DIR/memory/, OUT_DIR/key_*.pgm
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/memory/memory_storage.h"
#include "vmnav/memory/visual_memory.h"
#include "vmnav/tracking/feature_detector.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " OUT_DIR\n";
    return 2;
  }
  try {
    const std::string out = argv[1];
    const vmnav::CameraRig rig = vmnav::loadCameraRig("perspective");
    std::vector<vmnav::KeyImage> keys(3);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      cv::Mat img(rig.camera.height(), rig.camera.width(), CV_8UC1);
      cv::RNG rng(300 + static_cast<int>(i));
      rng.fill(img, cv::RNG::UNIFORM, 0, 255);
      cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
      keys[i].image = img;
      keys[i].features = vmnav::detectFeatures(img, rig.camera.fieldOfViewMask());
      keys[i].dk = 5.0 - 0.6 * static_cast<double>(i);
      keys[i].dk_estimated = true;
      if (i > 0) keys[i].odo_from_previous = {0.6, 0.0, 0.0};
      const std::string pgm = out + "/key_" + std::to_string(i) + ".pgm";
      if (!cv::imwrite(pgm, img)) throw std::runtime_error("cannot write " + pgm);
    }
    vmnav::VisualMemory memory(rig);
    memory.addPath("P0", keys);
    vmnav::saveMemory(memory, out + "/memory");
  } catch (const std::exception& e) {
    std::cerr << "vmnav_ros_test_memory: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
