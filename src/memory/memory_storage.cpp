#include "vmnav/memory/memory_storage.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/atomic_directory_internal.h"
#include "memory/feature_file_internal.h"
#include "memory/memory_index_internal.h"
#include "vmnav/core/error.h"
#include "vmnav/core/parallel_for.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

using memory_internal::IndexedKeyImage;
using memory_internal::kCameraFile;
using memory_internal::kIndexFile;
using memory_internal::keyFileStem;
using memory_internal::MemoryIndex;

/// Writes the camera, each key image's PNG and feature file, then the index,
/// into the temporary directory `out`, telling `notify` after each file.
void writeMemoryFiles(const VisualMemory& m, const internal::AtomicDirectory& out,
                      const std::function<void(const std::string&)>& notify) {
  saveCameraRig(m.rig, (out / kCameraFile).string());
  out.syncFile(kCameraFile);
  notify(kCameraFile);
  for (const auto& k : m.keyImages()) {
    const std::string stem = keyFileStem(k.id);
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", k.image, png, {cv::IMWRITE_PNG_COMPRESSION, 1}))
      throw InputError(out.destination().string(), "key_images[id=" + std::to_string(k.id) + "].image",
                       "PNG encoding failed");
    out.writeFile("keys/" + stem + ".png", png.data(), png.size());
    notify("keys/" + stem + ".png");
    const auto feat = memory_internal::encodeFeatures(k);
    out.writeFile("features/" + stem + ".bin", feat.data(), feat.size());
    notify("features/" + stem + ".bin");
  }
  const std::string index = memory_internal::indexYaml(m);
  out.writeFile(kIndexFile, reinterpret_cast<const std::uint8_t*>(index.data()), index.size());
  notify(kIndexFile);
}

/// Throws InputError unless `dir_in` names an accessible directory.
void checkMemoryDirectory(const std::string& dir_in) {
  std::error_code ec;
  // An inaccessible directory (no search permission on it or a parent) is bad
  // input too, not an internal error.
  const fs::file_status dir_status = fs::status(fs::path(dir_in), ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw InputError(dir_in, "", "cannot access: " + ec.message());
  if (!fs::is_directory(dir_status)) throw InputError(dir_in, "", "not a directory (a visual memory is a directory)");
}

/// Reads and checks the image and feature files of key image `e`; the camera
/// images are `W` x `H` px, global descriptors `expected_glen` long.
void loadKeyFiles(IndexedKeyImage& e, int W, int H, int expected_glen) {
  const std::string img_file = e.image.string();
  std::error_code image_ec;
  if (!fs::is_regular_file(e.image, image_ec))
    throw InputError(img_file, "", "key image " + std::to_string(e.key.id) + ": file missing");
  cv::Mat img = cv::imread(img_file, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw InputError(img_file, "", "unreadable or not an image");
  if (img.type() != CV_8UC1)
    throw InputError(img_file, "", "must be 8-bit gray, got " + std::to_string(img.channels()) + " channel(s) of depth " +
                                       std::to_string(img.depth()));
  if (img.cols != W || img.rows != H)
    throw InputError(img_file, "", "size " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                       " differs from the camera's " + std::to_string(W) + "x" + std::to_string(H));
  e.key.image = img;
  memory_internal::FeatureData fd = memory_internal::readFeatureFile(e.features, e.key.id);
  for (std::size_t j = 0; j < fd.features.keypoints.size(); ++j) {
    const auto& pt = fd.features.keypoints[j].pt;
    if (pt.x < -0.5f || pt.y < -0.5f || pt.x > W - 0.5f || pt.y > H - 0.5f)
      throw InputError(e.features.string(), "keypoints[" + std::to_string(j) + "]",
                       "outside the image: (" + formatValue(pt.x) + ", " + formatValue(pt.y) + ")");
  }
  if (!fd.global.empty() && static_cast<int>(fd.global.total()) != expected_glen)
    throw InputError(e.features.string(), "global_descriptor",
                     "has " + std::to_string(fd.global.total()) + " values, expected " + std::to_string(expected_glen) +
                         " for this camera and descriptor options");
  e.key.features = std::move(fd.features);
  e.key.global_descriptor = fd.global;
}

/// Loads every key image's files, in parallel (decoding PNGs dominates); throws
/// the error of the first bad key image in index order.
void loadAllKeyFiles(MemoryIndex& index, int expected_glen) {
  const int W = index.rig.camera.width(), H = index.rig.camera.height();
  std::vector<std::string> errors(index.keys.size());
  auto load_one = [&](std::size_t i) {
    IndexedKeyImage& e = index.keys[i];
    try {
      loadKeyFiles(e, W, H, expected_glen);
    } catch (const InputError& err) {
      errors[i] = err.what();
    } catch (const std::exception& err) {
      errors[i] = e.image.string() + ": " + err.what();
    }
  };
  const unsigned nthreads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  parallelFor(index.keys.size(), index.keys.size() < 8 ? 1u : nthreads, load_one);
  for (const auto& err : errors)
    if (!err.empty()) throw InputError(err);
}

}  // namespace

void saveMemory(const VisualMemory& m, const std::string& dir_in, const SaveMemoryOptions& options) {
  if (!memory_internal::hostIsLittleEndian())
    throw InputError(dir_in, "", "saving memories needs a little-endian host");
  if (dir_in.empty()) throw InputError("", "dir", "empty memory directory name");
  if (m.rig.camera.width() <= 0) throw InputError(dir_in, "camera", "the memory has no valid camera");
  for (const auto& k : m.keyImages()) {
    if (k.image.empty() || k.image.type() != CV_8UC1)
      throw InputError(dir_in, "key_images[id=" + std::to_string(k.id) + "].image",
                       "a saved key image needs an 8-bit gray image");
  }
  internal::AtomicDirectoryOptions o;
  o.overwrite = options.overwrite;
  o.marker_file = kIndexFile;
  o.kind = "a visual memory";
  o.subdirectories = {"keys", "features"};
  const auto notify = [&](const std::string& rel) {
    if (options.after_file_written) options.after_file_written(rel);
  };
  internal::writeDirectoryAtomically(dir_in, o, [&](const internal::AtomicDirectory& out) {
    writeMemoryFiles(m, out, notify);
  });
}

VisualMemory loadMemory(const std::string& dir_in) {
  checkMemoryDirectory(dir_in);
  // memory.yaml (with the camera file) is checked completely before any image or
  // feature file is read.
  MemoryIndex index = memory_internal::readMemoryIndex(fs::path(dir_in));
  const int expected_glen = globalDescriptorGrid(index.rig.camera, index.descriptor_options).area();
  loadAllKeyFiles(index, expected_glen);
  VisualMemory mem(index.rig);
  mem.descriptor_options = index.descriptor_options;
  // Assemble (VisualMemory re-checks shapes and numbers).
  try {
    for (const auto& p : index.paths) {
      std::vector<KeyImage> ks;
      ks.reserve(p.members.size());
      for (std::size_t i : p.members) ks.push_back(std::move(index.keys[i].key));
      mem.restorePath(p.id, p.name, std::move(ks));
    }
    for (const auto& j : index.junctions) mem.addJunction(j);
  } catch (const InputError& e) {
    throw InputError(index.file + ": " + e.what());
  }
  return mem;
}

}  // namespace vmnav
