#include "vmnav/memory/memory_storage.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "vmnav/core/parallel_for.h"
#include <unordered_map>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "core/yaml_reader_internal.h"
#include "vmnav/core/error.h"

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#endif

namespace fs = std::filesystem;

namespace vmnav {
namespace {

constexpr char kFeatureMagic[8] = {'V', 'M', 'N', 'V', 'F', 'E', 'A', 'T'};
constexpr std::uint32_t kFeatureFormatVersion = 1;
constexpr std::size_t kFeatureHeaderSize = 8 + 4 + 4 + 4 + 4 + 4 + 8;  // 36 bytes
constexpr std::size_t kKeypointSize = 5 * 4 + 2 * 4;                  // 28 bytes
constexpr const char* kIndexFile = "memory.yaml";
constexpr const char* kCameraFile = "camera.yaml";

static_assert(sizeof(float) == 4, "32-bit floats required");

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  std::uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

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

std::string keyFileStem(int id) {
  char b[32];
  std::snprintf(b, sizeof b, "%06d", id);
  return b;
}

// ---------------------------------------------------------------- writing

std::string errnoText() { return std::strerror(errno); }

void fsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw InputError(p.string(), "", "cannot open to flush: " + errnoText());
  const int rc = ::fsync(fd);
  const std::string err = rc != 0 ? errnoText() : "";
  ::close(fd);
  if (rc != 0 && !directory) throw InputError(p.string(), "", "fsync failed: " + err);
}

void writeFileSynced(const fs::path& p, const std::uint8_t* data, std::size_t n) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(p.string(), "", "cannot create: " + errnoText());
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string err = errnoText();
      ::close(fd);
      throw InputError(p.string(), "", "write failed: " + err);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) {
    const std::string err = errnoText();
    ::close(fd);
    throw InputError(p.string(), "", "fsync failed: " + err);
  }
  if (::close(fd) != 0) throw InputError(p.string(), "", "close failed: " + errnoText());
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

std::string indexYaml(const VisualMemory& m) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "vmnav_memory" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "schema_version" << YAML::Value << kMemorySchemaVersion;
  e << YAML::Key << "camera" << YAML::Value << kCameraFile;
  const GlobalDescriptorOptions& g = m.descriptor_options;
  e << YAML::Key << "global_descriptor" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "image_width" << YAML::Value << g.image_width;
  e << YAML::Key << "image_height" << YAML::Value << g.image_height;
  e << YAML::Key << "panorama_cols" << YAML::Value << g.panorama_cols;
  e << YAML::Key << "panorama_rows" << YAML::Value << g.panorama_rows;
  e << YAML::Key << "min_elevation" << YAML::Value << g.min_elevation;
  e << YAML::Key << "max_elevation" << YAML::Value << g.max_elevation;
  e << YAML::Key << "elevation_margin" << YAML::Value << g.elevation_margin;
  e << YAML::Key << "samples_per_cell" << YAML::Value << g.samples_per_cell;
  e << YAML::Key << "blur_sigma" << YAML::Value << g.blur_sigma;
  e << YAML::EndMap;

  e << YAML::Key << "paths" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : m.paths()) {
    e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << p.id;
    e << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << p.name;
    e << YAML::Key << "key_ids" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int id : p.key_ids) e << id;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;

  e << YAML::Key << "key_images" << YAML::Value << YAML::BeginSeq;
  for (const auto& k : m.keyImages()) {
    const std::string stem = keyFileStem(k.id);
    e << YAML::BeginMap;
    e << YAML::Key << "id" << YAML::Value << k.id;
    e << YAML::Key << "path" << YAML::Value << k.path_id;
    e << YAML::Key << "index" << YAML::Value << k.index;
    e << YAML::Key << "image" << YAML::Value << "keys/" + stem + ".png";
    e << YAML::Key << "features" << YAML::Value << "features/" + stem + ".bin";
    e << YAML::Key << "odo_from_previous" << YAML::Value << YAML::Flow << YAML::BeginSeq << k.odo_from_previous[0]
      << k.odo_from_previous[1] << k.odo_from_previous[2] << YAML::EndSeq;
    e << YAML::Key << "dk" << YAML::Value << k.dk;
    e << YAML::Key << "dk_estimated" << YAML::Value << k.dk_estimated;
    if (!k.nk.isZero())
      e << YAML::Key << "plane_normal" << YAML::Value << YAML::Flow << YAML::BeginSeq << k.nk[0] << k.nk[1]
        << k.nk[2] << YAML::EndSeq;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;

  e << YAML::Key << "junctions" << YAML::Value << YAML::BeginSeq;
  for (const auto& j : m.junctions()) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "from" << YAML::Value << j.from;
    e << YAML::Key << "to" << YAML::Value << j.to;
    e << YAML::Key << "weight" << YAML::Value << j.weight;
    e << YAML::Key << "automatic" << YAML::Value << j.automatic;
    e << YAML::Key << "matches" << YAML::Value << j.matches;
    e << YAML::Key << "inliers" << YAML::Value << j.inliers;
    e << YAML::Key << "s" << YAML::Value << j.s;
    e << YAML::Key << "y" << YAML::Value << j.y;
    e << YAML::Key << "theta" << YAML::Value << j.theta;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap << YAML::EndMap;
  if (!e.good()) throw InputError("", "memory.yaml", "cannot emit the index: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

bool renameExchange(const fs::path& a, const fs::path& b) {
#ifdef SYS_renameat2
  return ::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a;
  (void)b;
  errno = ENOSYS;
  return false;
#endif
}

std::atomic<int> g_save_counter{0};

// ---------------------------------------------------------------- reading

struct Yaml {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) const {
    std::string where = what;
    if (n.IsDefined() && n.Mark().line >= 0) where += " (line " + std::to_string(n.Mark().line + 1) + ")";
    throw InputError(file, field, where);
  }
  YAML::Node child(const YAML::Node& n, const char* key, const std::string& field) const {
    if (!n.IsMap()) fail(n, field, "expected a map");
    const YAML::Node c = n[key];
    if (!c.IsDefined() || c.IsNull()) fail(n, field.empty() ? key : field + "." + key, "missing");
    return c;
  }
  template <class T>
  T scalar(const YAML::Node& n, const std::string& field, const char* type) const {
    if (!n.IsScalar()) fail(n, field, std::string("expected ") + type);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, field, std::string("expected ") + type + ", got '" + n.Scalar() + "'");
    }
  }
  int integer(const YAML::Node& map, const char* key, const std::string& prefix) const {
    const std::string f = prefix.empty() ? key : prefix + "." + key;
    return scalar<int>(child(map, key, prefix), f, "an integer");
  }
  double number(const YAML::Node& map, const char* key, const std::string& prefix, bool allow_nan = false) const {
    const std::string f = prefix.empty() ? key : prefix + "." + key;
    const YAML::Node n = child(map, key, prefix);
    const double v = scalar<double>(n, f, "a number");
    if (!std::isfinite(v) && !(allow_nan && std::isnan(v))) fail(n, f, "must be finite, got " + formatValue(v));
    return v;
  }
  std::string text(const YAML::Node& map, const char* key, const std::string& prefix) const {
    const std::string f = prefix.empty() ? key : prefix + "." + key;
    return scalar<std::string>(child(map, key, prefix), f, "a string");
  }
  bool boolean(const YAML::Node& map, const char* key, const std::string& prefix) const {
    const std::string f = prefix.empty() ? key : prefix + "." + key;
    return scalar<bool>(child(map, key, prefix), f, "true or false");
  }
};

// A relative file name inside the memory directory (no absolute path, no "..").
fs::path memberFile(const fs::path& dir, const std::string& rel, const Yaml& y, const YAML::Node& n,
                    const std::string& field) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute()) y.fail(n, field, "must be a relative file name, got '" + rel + "'");
  for (const auto& part : p)
    if (part == "..") y.fail(n, field, "must stay inside the memory directory, got '" + rel + "'");
  return dir / p;
}

struct FeatureData {
  KeyFeatures features;
  cv::Mat global;
};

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

}  // namespace

// ======================================================================= save

void saveMemory(const VisualMemory& m, const std::string& dir_in, const SaveMemoryOptions& options) {
  if (!hostIsLittleEndian()) throw InputError(dir_in, "", "saving memories needs a little-endian host");
  if (dir_in.empty()) throw InputError("", "dir", "empty memory directory name");
  if (m.rig.camera.width() <= 0) throw InputError(dir_in, "camera", "the memory has no valid camera");
  for (const auto& k : m.keyImages()) {
    if (k.image.empty() || k.image.type() != CV_8UC1)
      throw InputError(dir_in, "key_images[id=" + std::to_string(k.id) + "].image",
                       "a saved key image needs an 8-bit gray image");
  }
  fs::path dir = fs::path(dir_in).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // trailing slash
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  const std::string name = dir.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string(), "", "cannot create directory: " + ec.message());
  const fs::file_status dir_status = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(dir.string(), "", "cannot access: " + ec.message());
  const bool exists = fs::exists(dir_status);
  if (exists) {
    if (!fs::is_directory(dir_status)) throw InputError(dir.string(), "", "exists and is not a directory");
    if (!options.overwrite) throw InputError(dir.string(), "", "exists (overwrite disabled)");
    if (!fs::exists(dir / kIndexFile) && !fs::is_empty(dir))
      throw InputError(dir.string(), "", "exists and is not a visual memory (no memory.yaml): refusing to replace it");
  }
  const fs::path tmp = parent / ("." + name + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(g_save_counter.fetch_add(1)));
  fs::remove_all(tmp, ec);
  auto notify = [&](const std::string& rel) {
    if (options.after_file_written) options.after_file_written(rel);
  };
  try {
    fs::create_directories(tmp / "keys");
    fs::create_directories(tmp / "features");
    saveCameraRig(m.rig, (tmp / kCameraFile).string());
    fsyncPath(tmp / kCameraFile, false);
    notify(kCameraFile);
    for (const auto& k : m.keyImages()) {
      const std::string stem = keyFileStem(k.id);
      std::vector<std::uint8_t> png;
      if (!cv::imencode(".png", k.image, png, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw InputError(dir.string(), "key_images[id=" + std::to_string(k.id) + "].image", "PNG encoding failed");
      writeFileSynced(tmp / "keys" / (stem + ".png"), png.data(), png.size());
      notify("keys/" + stem + ".png");
      const auto feat = encodeFeatures(k);
      writeFileSynced(tmp / "features" / (stem + ".bin"), feat.data(), feat.size());
      notify("features/" + stem + ".bin");
    }
    const std::string index = indexYaml(m);
    writeFileSynced(tmp / kIndexFile, reinterpret_cast<const std::uint8_t*>(index.data()), index.size());
    notify(kIndexFile);
    fsyncPath(tmp / "keys", true);
    fsyncPath(tmp / "features", true);
    fsyncPath(tmp, true);
    if (exists) {
      if (!renameExchange(tmp, dir)) {
        // No atomic exchange on this file system: move the old one aside, then in.
        const fs::path old = parent / ("." + name + ".old-" + std::to_string(::getpid()));
        fs::remove_all(old, ec);
        fs::rename(dir, old);
        try {
          fs::rename(tmp, dir);
        } catch (...) {
          fs::rename(old, dir, ec);
          throw;
        }
        fs::remove_all(old, ec);
      } else {
        fs::remove_all(tmp, ec);  // now holds the previous memory
      }
    } else {
      fs::rename(tmp, dir);
    }
    fsyncPath(parent, true);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw InputError(dir.string(), "", std::string("save failed: ") + e.what());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

// ======================================================================= load

VisualMemory loadMemory(const std::string& dir_in) {
  const fs::path dir(dir_in);
  std::error_code ec;
  // An inaccessible directory (no search permission on it or a parent) is bad
  // input too, not an internal error.
  const fs::file_status dir_status = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw InputError(dir_in, "", "cannot access: " + ec.message());
  if (!fs::is_directory(dir_status)) throw InputError(dir_in, "", "not a directory (a visual memory is a directory)");
  const fs::path index_path = dir / kIndexFile;
  const Yaml y{index_path.string()};
  if (!fs::exists(fs::symlink_status(index_path, ec))) throw InputError(y.file, "", "missing: not a visual memory");
  const std::string index_text = yamlio::readTextFile(y.file);
  YAML::Node doc;
  try {
    doc = YAML::Load(index_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(y.file, "", "invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(y.file, "", std::string("cannot read: ") + e.what());
  }
  if (!doc.IsMap() || !doc["vmnav_memory"].IsMap()) throw InputError(y.file, "vmnav_memory", "missing: not a vmnav memory index");
  const YAML::Node root = doc["vmnav_memory"];
  const int version = y.integer(root, "schema_version", "");
  if (version != kMemorySchemaVersion)
    y.fail(root["schema_version"], "schema_version",
           "unsupported version " + std::to_string(version) + " (this build reads " +
               std::to_string(kMemorySchemaVersion) + ")");

  // Camera.
  const std::string cam_rel = y.text(root, "camera", "");
  const fs::path cam_path = memberFile(dir, cam_rel, y, root["camera"], "camera");
  if (!fs::is_regular_file(cam_path, ec)) y.fail(root["camera"], "camera", "file '" + cam_path.string() + "' missing");
  VisualMemory mem(loadCameraRig(cam_path.string()));
  const int W = mem.rig.camera.width(), H = mem.rig.camera.height();

  // Descriptor options.
  {
    const YAML::Node g = y.child(root, "global_descriptor", "");
    const std::string pre = "global_descriptor";
    GlobalDescriptorOptions o;
    o.image_width = y.integer(g, "image_width", pre);
    o.image_height = y.integer(g, "image_height", pre);
    o.panorama_cols = y.integer(g, "panorama_cols", pre);
    o.panorama_rows = y.integer(g, "panorama_rows", pre);
    o.min_elevation = y.number(g, "min_elevation", pre);
    o.max_elevation = y.number(g, "max_elevation", pre);
    o.elevation_margin = y.number(g, "elevation_margin", pre);
    o.samples_per_cell = y.integer(g, "samples_per_cell", pre);
    o.blur_sigma = y.number(g, "blur_sigma", pre);
    try {
      o.validate();
    } catch (const InputError& e) {
      throw InputError(y.file + ": " + e.what());
    }
    mem.descriptor_options = o;
  }
  const int expected_glen = globalDescriptorGrid(mem.rig.camera, mem.descriptor_options).area();

  // Key images (index entries).
  const YAML::Node keys = y.child(root, "key_images", "");
  if (!keys.IsSequence()) y.fail(keys, "key_images", "expected a list");
  struct Entry {
    KeyImage key;
    YAML::Node node;
    std::string field;
    fs::path image, features;
  };
  std::vector<Entry> entries;
  std::unordered_map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const YAML::Node n = keys[i];
    const std::string f = "key_images[" + std::to_string(i) + "]";
    if (!n.IsMap()) y.fail(n, f, "expected a map");
    Entry e;
    e.node = n;
    e.field = f;
    e.key.id = y.integer(n, "id", f);
    if (e.key.id < 0) y.fail(n["id"], f + ".id", "must be >= 0, got " + std::to_string(e.key.id));
    if (!by_id.emplace(e.key.id, entries.size()).second)
      y.fail(n["id"], f + ".id", "duplicate key image id " + std::to_string(e.key.id));
    e.key.path_id = y.integer(n, "path", f);
    e.key.index = y.integer(n, "index", f);
    e.image = memberFile(dir, y.text(n, "image", f), y, n["image"], f + ".image");
    e.features = memberFile(dir, y.text(n, "features", f), y, n["features"], f + ".features");
    const YAML::Node odo = y.child(n, "odo_from_previous", f);
    if (!odo.IsSequence() || odo.size() != 3) y.fail(odo, f + ".odo_from_previous", "expected [dx, dy, dyaw]");
    for (int j = 0; j < 3; ++j) {
      const double v = y.scalar<double>(odo[j], f + ".odo_from_previous", "a number");
      if (!std::isfinite(v)) y.fail(odo, f + ".odo_from_previous", "component " + std::to_string(j) + " is " + formatValue(v));
      e.key.odo_from_previous[j] = v;
    }
    e.key.dk = y.number(n, "dk", f);
    if (e.key.dk <= 0) y.fail(n["dk"], f + ".dk", "must be > 0, got " + formatValue(e.key.dk));
    e.key.dk_estimated = y.boolean(n, "dk_estimated", f);
    if (n.IsMap() && n["plane_normal"]) {
      // Optional: unit normal of the dk plane in the key camera frame.
      const YAML::Node pn = n["plane_normal"];
      if (!pn.IsSequence() || pn.size() != 3) y.fail(pn, f + ".plane_normal", "expected [nx, ny, nz]");
      for (int j = 0; j < 3; ++j) {
        const double v = y.scalar<double>(pn[j], f + ".plane_normal", "a number");
        if (!std::isfinite(v)) y.fail(pn, f + ".plane_normal", "component " + std::to_string(j) + " is " + formatValue(v));
        e.key.nk[j] = v;
      }
      if (std::abs(e.key.nk.norm() - 1.0) > 1e-3)
        y.fail(pn, f + ".plane_normal", "must be a unit vector, norm is " + formatValue(e.key.nk.norm()));
    }
    entries.push_back(std::move(e));
  }

  // Paths: membership and order must agree with the key images.
  const YAML::Node paths = y.child(root, "paths", "");
  if (!paths.IsSequence()) y.fail(paths, "paths", "expected a list");
  struct PathEntry {
    int id;
    std::string name;
    std::vector<std::size_t> members;
  };
  std::vector<PathEntry> path_entries;
  std::set<int> path_ids;
  std::vector<int> owner(entries.size(), -1);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const YAML::Node n = paths[i];
    const std::string f = "paths[" + std::to_string(i) + "]";
    if (!n.IsMap()) y.fail(n, f, "expected a map");
    PathEntry p;
    p.id = y.integer(n, "id", f);
    if (p.id < 0) y.fail(n["id"], f + ".id", "must be >= 0, got " + std::to_string(p.id));
    if (!path_ids.insert(p.id).second) y.fail(n["id"], f + ".id", "duplicate path id " + std::to_string(p.id));
    p.name = n["name"].IsDefined() && !n["name"].IsNull() ? y.text(n, "name", f) : std::string();
    const YAML::Node ids = y.child(n, "key_ids", f);
    if (!ids.IsSequence() || ids.size() == 0) y.fail(ids, f + ".key_ids", "expected a non-empty list of key image ids");
    for (std::size_t j = 0; j < ids.size(); ++j) {
      const std::string fj = f + ".key_ids[" + std::to_string(j) + "]";
      const int id = y.scalar<int>(ids[j], fj, "an integer");
      auto it = by_id.find(id);
      if (it == by_id.end()) y.fail(ids[j], fj, "refers to missing key image " + std::to_string(id));
      if (owner[it->second] != -1)
        y.fail(ids[j], fj, "key image " + std::to_string(id) + " already belongs to path " + std::to_string(owner[it->second]));
      owner[it->second] = p.id;
      const KeyImage& k = entries[it->second].key;
      if (k.path_id != p.id || k.index != static_cast<int>(j))
        y.fail(entries[it->second].node, entries[it->second].field,
               "says path " + std::to_string(k.path_id) + " index " + std::to_string(k.index) + " but path " +
                   std::to_string(p.id) + " lists it at index " + std::to_string(j));
      p.members.push_back(it->second);
    }
    path_entries.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (owner[i] == -1)
      y.fail(entries[i].node, entries[i].field, "key image " + std::to_string(entries[i].key.id) + " is in no path");

  // Junctions (checked before the heavy file reads).
  const YAML::Node js = root["junctions"];
  std::vector<Junction> junctions;
  if (js.IsDefined() && !js.IsNull()) {
    if (!js.IsSequence()) y.fail(js, "junctions", "expected a list");
    for (std::size_t i = 0; i < js.size(); ++i) {
      const YAML::Node n = js[i];
      const std::string f = "junctions[" + std::to_string(i) + "]";
      if (!n.IsMap()) y.fail(n, f, "expected a map");
      Junction j;
      j.from = y.integer(n, "from", f);
      j.to = y.integer(n, "to", f);
      if (!by_id.count(j.from)) y.fail(n["from"], f + ".from", "refers to missing key image " + std::to_string(j.from));
      if (!by_id.count(j.to)) y.fail(n["to"], f + ".to", "refers to missing key image " + std::to_string(j.to));
      if (j.from == j.to) y.fail(n, f, "joins key image " + std::to_string(j.from) + " to itself");
      if (n["weight"].IsDefined()) j.weight = y.number(n, "weight", f);
      if (!(j.weight > 0)) y.fail(n["weight"], f + ".weight", "must be > 0, got " + formatValue(j.weight));
      if (n["automatic"].IsDefined()) j.automatic = y.boolean(n, "automatic", f);
      if (n["matches"].IsDefined()) j.matches = y.integer(n, "matches", f);
      if (n["inliers"].IsDefined()) j.inliers = y.integer(n, "inliers", f);
      if (n["s"].IsDefined()) j.s = y.number(n, "s", f, true);
      if (n["y"].IsDefined()) j.y = y.number(n, "y", f, true);
      if (n["theta"].IsDefined()) j.theta = y.number(n, "theta", f, true);
      junctions.push_back(j);
    }
  }

  // Images and features (in parallel: decoding PNGs dominates).
  std::vector<std::string> errors(entries.size());
  auto load_one = [&](std::size_t i) {
    Entry& e = entries[i];
    try {
      const std::string img_file = e.image.string();
      std::error_code image_ec;
      if (!fs::is_regular_file(e.image, image_ec)) throw InputError(img_file, "", "key image " + std::to_string(e.key.id) + ": file missing");
      cv::Mat img = cv::imread(img_file, cv::IMREAD_UNCHANGED);
      if (img.empty()) throw InputError(img_file, "", "unreadable or not an image");
      if (img.type() != CV_8UC1)
        throw InputError(img_file, "", "must be 8-bit gray, got " + std::to_string(img.channels()) + " channel(s) of depth " +
                                           std::to_string(img.depth()));
      if (img.cols != W || img.rows != H)
        throw InputError(img_file, "", "size " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                           " differs from the camera's " + std::to_string(W) + "x" + std::to_string(H));
      e.key.image = img;
      FeatureData fd = readFeatureFile(e.features, e.key.id);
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
    } catch (const InputError& err) {
      errors[i] = err.what();
    } catch (const std::exception& err) {
      errors[i] = e.image.string() + ": " + err.what();
    }
  };
  const unsigned nthreads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  parallelFor(entries.size(), entries.size() < 8 ? 1u : nthreads, load_one);
  for (const auto& err : errors)
    if (!err.empty()) throw InputError(err);

  // Assemble (VisualMemory re-checks shapes and numbers).
  try {
    for (const auto& p : path_entries) {
      std::vector<KeyImage> ks;
      ks.reserve(p.members.size());
      for (std::size_t i : p.members) ks.push_back(std::move(entries[i].key));
      mem.restorePath(p.id, p.name, std::move(ks));
    }
    for (const auto& j : junctions) mem.addJunction(j);
  } catch (const InputError& e) {
    throw InputError(y.file + ": " + e.what());
  }
  return mem;
}

}  // namespace vmnav
