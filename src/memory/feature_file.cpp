#include "memory/feature_file_internal.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace memory_internal {
namespace {

constexpr char kFeatureMagic[8] = {'V', 'M', 'N', 'V', 'F', 'E', 'A', 'T'};
constexpr std::uint32_t kFeatureFormatVersion = 1;
constexpr std::size_t kFeatureHeaderSize = 8 + 4 + 4 + 4 + 4 + 4 + 8;  // 36 bytes
constexpr std::size_t kKeypointSize = 5 * 4 + 2 * 4;                  // 28 bytes

static_assert(sizeof(float) == 4, "32-bit floats required");

std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void put(std::vector<std::uint8_t>& buf, T v) {
  const std::size_t at = buf.size();
  buf.resize(at + sizeof(T));
  std::memcpy(buf.data() + at, &v, sizeof(T));
}

template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  std::uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

std::vector<std::uint8_t> encodeFeatures(const KeyImage& k) {
  const KeyFeatures& f = k.features;
  const std::uint32_t n = static_cast<std::uint32_t>(f.keypoints.size());
  cv::Mat desc = f.descriptors;
  std::uint32_t cols = n > 0 ? static_cast<std::uint32_t>(desc.cols * desc.elemSize()) : 32u;
  if (n > 0 && !desc.isContinuous()) desc = desc.clone();
  cv::Mat g = k.global_descriptor;
  if (!g.empty() && !g.isContinuous()) g = g.clone();
  const std::uint32_t glen = static_cast<std::uint32_t>(g.total());

  std::vector<std::uint8_t> payload;
  payload.reserve(n * (kKeypointSize + cols) + glen * 4);
  for (const auto& kp : f.keypoints) {
    put<float>(payload, kp.pt.x);
    put<float>(payload, kp.pt.y);
    put<float>(payload, kp.size);
    put<float>(payload, kp.angle);
    put<float>(payload, kp.response);
    put<std::int32_t>(payload, kp.octave);
    put<std::int32_t>(payload, kp.class_id);
  }
  if (n > 0) payload.insert(payload.end(), desc.data, desc.data + static_cast<std::size_t>(n) * cols);
  for (std::uint32_t i = 0; i < glen; ++i) put<float>(payload, g.ptr<float>()[i]);

  std::vector<std::uint8_t> out;
  out.reserve(kFeatureHeaderSize + payload.size());
  out.resize(sizeof kFeatureMagic);
  std::memcpy(out.data(), kFeatureMagic, sizeof kFeatureMagic);
  put<std::uint32_t>(out, kFeatureFormatVersion);
  put<std::int32_t>(out, k.id);
  put<std::uint32_t>(out, n);
  put<std::uint32_t>(out, cols);
  put<std::uint32_t>(out, glen);
  put<std::uint64_t>(out, fnv1a(payload.data(), payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

FeatureData readFeatureFile(const fs::path& path, int expected_id) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "feature file missing or unreadable");
  std::vector<std::uint8_t> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, "", "read error");
  if (buf.size() < kFeatureHeaderSize)
    throw InputError(file, "header", "truncated: " + std::to_string(buf.size()) + " bytes, the header alone is " +
                                         std::to_string(kFeatureHeaderSize));
  if (std::memcmp(buf.data(), kFeatureMagic, 8) != 0) throw InputError(file, "magic", "not a vmnav feature file");
  const auto version = get<std::uint32_t>(buf.data() + 8);
  if (version != kFeatureFormatVersion)
    throw InputError(file, "version", "unsupported feature format version " + std::to_string(version) +
                                          " (this build reads " + std::to_string(kFeatureFormatVersion) + ")");
  const auto id = get<std::int32_t>(buf.data() + 12);
  const auto n = get<std::uint32_t>(buf.data() + 16);
  const auto cols = get<std::uint32_t>(buf.data() + 20);
  const auto glen = get<std::uint32_t>(buf.data() + 24);
  const auto checksum = get<std::uint64_t>(buf.data() + 28);
  if (id != expected_id)
    throw InputError(file, "key_id", "holds key image " + std::to_string(id) + ", expected " + std::to_string(expected_id));
  if (cols == 0 || cols > 1024) throw InputError(file, "descriptor_bytes", "invalid value " + std::to_string(cols));
  if (n > 10'000'000u) throw InputError(file, "keypoint_count", "implausible value " + std::to_string(n));
  if (glen > 10'000'000u) throw InputError(file, "global_length", "implausible value " + std::to_string(glen));
  const std::uint64_t expected = kFeatureHeaderSize + static_cast<std::uint64_t>(n) * (kKeypointSize + cols) +
                                 static_cast<std::uint64_t>(glen) * 4;
  if (buf.size() != expected)
    throw InputError(file, "size",
                     std::string(buf.size() < expected ? "truncated" : "trailing bytes") + ": " +
                         std::to_string(buf.size()) + " bytes, expected " + std::to_string(expected) + " for " +
                         std::to_string(n) + " keypoints of " + std::to_string(cols) +
                         " descriptor bytes and a global descriptor of " + std::to_string(glen));
  const std::uint8_t* p = buf.data() + kFeatureHeaderSize;
  if (fnv1a(p, buf.size() - kFeatureHeaderSize) != checksum) throw InputError(file, "checksum", "payload corrupt");
  FeatureData d;
  d.features.keypoints.resize(n);
  for (std::uint32_t i = 0; i < n; ++i, p += kKeypointSize) {
    cv::KeyPoint& kp = d.features.keypoints[i];
    kp.pt.x = get<float>(p);
    kp.pt.y = get<float>(p + 4);
    kp.size = get<float>(p + 8);
    kp.angle = get<float>(p + 12);
    kp.response = get<float>(p + 16);
    kp.octave = get<std::int32_t>(p + 20);
    kp.class_id = get<std::int32_t>(p + 24);
    if (!std::isfinite(kp.pt.x) || !std::isfinite(kp.pt.y) || !std::isfinite(kp.size) || !std::isfinite(kp.angle) ||
        !std::isfinite(kp.response))
      throw InputError(file, "keypoints[" + std::to_string(i) + "]", "non-finite value");
  }
  d.features.descriptors = cv::Mat(static_cast<int>(n), static_cast<int>(cols), CV_8U);
  if (n > 0) std::memcpy(d.features.descriptors.data, p, static_cast<std::size_t>(n) * cols);
  p += static_cast<std::size_t>(n) * cols;
  if (glen > 0) {
    d.global = cv::Mat(1, static_cast<int>(glen), CV_32F);
    std::memcpy(d.global.data, p, static_cast<std::size_t>(glen) * 4);
    if (!cv::checkRange(d.global)) throw InputError(file, "global_descriptor", "non-finite value");
  }
  return d;
}

}  // namespace memory_internal
}  // namespace vmnav
