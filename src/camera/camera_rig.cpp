#include "vmnav/camera/camera_rig.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <streambuf>

#include <opencv2/core/persistence.hpp>
#include <visp3/core/vpException.h>
#include <visp3/core/vpXmlParserCamera.h>

#include "core/yaml_reader_internal.h"
#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/core/visp_eigen.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// While alive, what is written to std::cout is dropped: ViSP's XML camera parser
/// reports the camera it found there, and stdout is the apps' report. The stream's
/// buffer and state are restored on destruction.
class QuietStdout {
 public:
  QuietStdout() : state_(std::cout.rdstate()), saved_(std::cout.rdbuf(&drop_)) {}
  ~QuietStdout() {
    std::cout.rdbuf(saved_);
    std::cout.clear(state_);
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  /// Accepts every character and keeps none.
  struct Drop : std::streambuf {
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
  };
  Drop drop_;
  std::ios_base::iostate state_;
  std::streambuf* saved_;
};

std::string readText(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a directory, expected a camera file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open camera file for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

enum class Format { kVmnav, kVispXml, kOmnidir };

Format detectFormat(const std::string& path, const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw InputError(path, "", "file is empty");
  if (text[first] == '<') return Format::kVispXml;
  if (text.compare(first, 9, "%YAML:1.0") == 0 || text.find("camera_matrix") != std::string::npos)
    return Format::kOmnidir;
  return Format::kVmnav;
}

/// The default rotation of a forward-looking camera: z_c = x_r, x_c = -y_r, y_c = -z_r.
vpRotationMatrix forwardLooking() {
  vpRotationMatrix R;
  R[0][0] = 0;  R[0][1] = 0;  R[0][2] = 1;
  R[1][0] = -1; R[1][1] = 0;  R[1][2] = 0;
  R[2][0] = 0;  R[2][1] = -1; R[2][2] = 0;
  return R;
}

/// Downward axis: z_c = -z_r, x_c = -y_r, y_c = -x_r.
vpRotationMatrix downLooking() {
  vpRotationMatrix R;
  R[0][0] = 0;  R[0][1] = -1; R[0][2] = 0;
  R[1][0] = -1; R[1][1] = 0;  R[1][2] = 0;
  R[2][0] = 0;  R[2][1] = 0;  R[2][2] = -1;
  return R;
}

/// Largest accepted image side (px); larger values are typos or corrupt files.
constexpr double kMaxImageSide = 1 << 16;

/// An image side read from a file: an integer in [1, kMaxImageSide] px.
int imageSide(double v, const std::string& file, const std::string& field) {
  if (!(v >= 1.0 && v <= kMaxImageSide) || v != std::floor(v))
    throw InputError(file, field, "must be an integer in [1, " + std::to_string(static_cast<int>(kMaxImageSide)) +
                                      "] px, got " + formatValue(v));
  return static_cast<int>(v);
}

CentralCameraParameters parseInlineIntrinsics(const yamlio::YamlFile& f, const YAML::Node& n) {
  f.checkKeys(n, {"image_width", "image_height", "xi", "gx", "gy", "s", "u0", "v0", "distortion",
                  "min_elevation_deg", "max_elevation_deg"}, "intrinsics");
  const std::string& file = f.path();
  CentralCameraParameters p;
  p.width = imageSide(static_cast<double>(f.integer(f.require(n, "image_width", "intrinsics"), "intrinsics.image_width")),
                      file, "intrinsics.image_width");
  p.height = imageSide(static_cast<double>(f.integer(f.require(n, "image_height", "intrinsics"), "intrinsics.image_height")),
                       file, "intrinsics.image_height");
  p.xi = f.number(n, "xi", "intrinsics.xi", 0.0);
  p.gx = f.number(f.require(n, "gx", "intrinsics"), "intrinsics.gx");
  p.gy = f.number(f.require(n, "gy", "intrinsics"), "intrinsics.gy");
  p.s = f.number(n, "s", "intrinsics.s", 0.0);
  p.u0 = f.number(f.require(n, "u0", "intrinsics"), "intrinsics.u0");
  p.v0 = f.number(f.require(n, "v0", "intrinsics"), "intrinsics.v0");
  if (n["distortion"]) {
    auto d = f.numbers(n["distortion"], "intrinsics.distortion", 4);
    p.distortion = {d[0], d[1], d[2], d[3]};
  }
  if (n["min_elevation_deg"] || n["max_elevation_deg"]) {
    p.has_elevation_limits = true;
    p.min_elevation = f.number(n, "min_elevation_deg", "intrinsics.min_elevation_deg", -90) * kDeg;
    p.max_elevation = f.number(n, "max_elevation_deg", "intrinsics.max_elevation_deg", 90) * kDeg;
  }
  return p;
}

vpHomogeneousMatrix parseHandEye(const yamlio::YamlFile& f, const YAML::Node& n) {
  if (!n.IsMap()) f.fail(n, "rMc", "expected a map with 'translation' and 'rotation'");
  f.checkKeys(n, {"translation", "rotation"}, "rMc");
  auto t = f.numbers(f.require(n, "translation", "rMc"), "rMc.translation", 3);
  auto r = f.numbers(f.require(n, "rotation", "rMc"), "rMc.rotation", 9);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  const double ortho = (R * R.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (ortho > 1e-4 || std::abs(R.determinant() - 1.0) > 1e-4)
    f.fail(n["rotation"], "rMc.rotation",
           "must be a rotation matrix (orthonormal, det +1), got |R R^T - I| = " + formatValue(ortho) +
               ", det = " + formatValue(R.determinant()));
  // Re-orthonormalize (SVD) so small rounding in the file does not propagate.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  R = svd.matrixU() * svd.matrixV().transpose();
  return toVisp(R, Eigen::Vector3d(t[0], t[1], t[2]));
}

CentralCamera loadReferencedIntrinsics(const yamlio::YamlFile& f, const YAML::Node& n) {
  const std::string ref = f.string(n, "intrinsics_file");
  fs::path p(ref);
  if (p.is_relative()) p = fs::path(f.path()).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) f.fail(n, "intrinsics_file", "referenced file not found: '" + p.string() + "'");
  const std::string text = readText(p.string());
  switch (detectFormat(p.string(), text)) {
    case Format::kVispXml: return loadVispXmlCamera(p.string());
    case Format::kOmnidir: return loadOmnidirCamera(p.string());
    default:
      f.fail(n, "intrinsics_file", "must be a ViSP XML or cv::omnidir YAML calibration: '" + p.string() + "'");
  }
}

/// A vmnav camera YAML (docs/design.md §5): intrinsics inline or referenced, rMc.
void readVmnavCamera(const std::string& path, CameraRig& rig) {
  const yamlio::YamlFile f(path);
  const YAML::Node& root = f.topLevelMap();
  YAML::Node version = root["vmnav_camera"];
  if (!version)
    throw InputError(path, "vmnav_camera",
                     "not a camera file: expected a vmnav camera YAML (key 'vmnav_camera'), a ViSP XML or "
                     "a cv::omnidir YAML calibration");
  f.checkKeys(root, {"vmnav_camera", "name", "intrinsics", "intrinsics_file", "rMc"}, "");
  if (f.integer(version, "vmnav_camera") != 1)
    f.fail(version, "vmnav_camera", "unsupported version '" + version.Scalar() + "' (expected 1)");
  if (root["name"]) rig.name = f.string(root["name"], "name");
  if (root["intrinsics"] && root["intrinsics_file"])
    f.fail(root, "intrinsics", "give either 'intrinsics' or 'intrinsics_file', not both");
  if (root["intrinsics"]) {
    rig.camera = CentralCamera(parseInlineIntrinsics(f, root["intrinsics"]), path);
  } else if (root["intrinsics_file"]) {
    rig.camera = loadReferencedIntrinsics(f, root["intrinsics_file"]);
  } else {
    f.fail(root, "intrinsics", "missing required field (or 'intrinsics_file')");
  }
  rig.rMc = root["rMc"] ? parseHandEye(f, root["rMc"]) : defaultHandEye(!rig.camera.isPerspective());
}

double readFsScalar(const cv::FileNode& n, const std::string& file, const std::string& field) {
  double v = 0;
  if (n.isReal() || n.isInt()) {
    v = static_cast<double>(n);
  } else if (n.isMap() || n.isSeq()) {
    cv::Mat m;
    n >> m;
    if (m.total() != 1) throw InputError(file, field, "expected a scalar or a 1x1 matrix");
    m.convertTo(m, CV_64F);
    v = m.at<double>(0);
  } else {
    throw InputError(file, field, "expected a number");
  }
  if (!std::isfinite(v)) throw InputError(file, field, "must be finite, got " + formatValue(v));
  return v;
}

}  // namespace

vpHomogeneousMatrix defaultHandEye(bool catadioptric) {
  vpHomogeneousMatrix M;
  if (catadioptric) {
    M.buildFrom(vpTranslationVector(0.0, 0.0, 0.45), downLooking());
  } else {
    M.buildFrom(vpTranslationVector(0.10, 0.0, 0.30), forwardLooking());
  }
  return M;
}

CentralCamera loadVispXmlCamera(const std::string& path, const std::string& camera_name, int width,
                                int height) {
  const std::string text = readText(path);
  if (text.find("<camera>") == std::string::npos)
    throw InputError(path, "camera", "no <camera> element: not a ViSP XML camera file");
  std::string name = camera_name;
  if (name.empty()) {
    const auto b = text.find("<name>"), e = text.find("</name>");
    if (b != std::string::npos && e != std::string::npos && e > b) name = text.substr(b + 6, e - b - 6);
  }
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  name = trim(name);
  vpXmlParserCamera parser;
  vpCameraParameters cam;
  bool ok = false;
  for (auto model : {vpCameraParameters::perspectiveProjWithDistortion,
                     vpCameraParameters::perspectiveProjWithoutDistortion}) {
    vpXmlParserCamera p;
    int status = vpXmlParserCamera::SEQUENCE_ERROR;
    try {
      const QuietStdout quiet;
      status = p.parse(cam, path, name, model, 0, 0);
    } catch (const vpException& e) {
      // ViSP rejects some values itself (e.g. px = 0) by throwing.
      throw InputError(path, "camera", std::string("invalid ViSP camera: ") + e.getMessage());
    }
    if (status == vpXmlParserCamera::SEQUENCE_OK) {
      parser.setWidth(p.getWidth());
      parser.setHeight(p.getHeight());
      ok = true;
      break;
    }
  }
  if (!ok)
    throw InputError(path, "camera", "no perspective model for camera '" + name + "' could be parsed");
  int w = static_cast<int>(parser.getWidth()), h = static_cast<int>(parser.getHeight());
  if (w == 0) w = width;
  if (h == 0) h = height;
  if (w <= 0 || h <= 0)
    throw InputError(path, "image_width/image_height", "missing image size (got " + std::to_string(w) + "x" +
                                                           std::to_string(h) + ")");
  // ViSP does not reject non-finite or negative values; our validation does.
  return CentralCamera::fromVisp(cam, w, h, path);
}

/// Reads a small OpenCV matrix node (at most 16 elements): the declared size of an
/// `!!opencv-matrix` is checked before cv::read allocates it, so a corrupt file
/// cannot ask for gigabytes.
static cv::Mat readSmallMatrix(const cv::FileNode& n, const std::string& path, const std::string& field) {
  if (n.isMap()) {
    const cv::FileNode r = n["rows"], c = n["cols"];
    if (!r.isInt() || !c.isInt()) throw InputError(path, field, "expected an opencv-matrix with integer rows and cols");
    const int rows = static_cast<int>(r), cols = static_cast<int>(c);
    if (rows < 1 || cols < 1 || rows > 16 || cols > 16 || rows * cols > 16)
      throw InputError(path, field, "matrix size " + std::to_string(rows) + "x" + std::to_string(cols) +
                                        " is out of range (at most 16 elements)");
    const cv::FileNode d = n["data"];
    if (!d.isSeq() || static_cast<int>(d.size()) != rows * cols)
      throw InputError(path, field, "data must hold rows*cols = " + std::to_string(rows * cols) + " numbers");
  } else if (n.isSeq()) {
    if (n.size() < 1 || n.size() > 16) throw InputError(path, field, "expected at most 16 numbers");
  } else {
    throw InputError(path, field, "expected a matrix");
  }
  cv::Mat m;
  n >> m;
  if (m.empty() || m.total() > 16) throw InputError(path, field, "not a readable matrix");
  return m;
}

CentralCamera loadOmnidirCamera(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML))
      throw InputError(path, "", "cannot open cv::omnidir calibration file");
  } catch (const cv::Exception& e) {
    throw InputError(path, "", std::string("invalid OpenCV YAML: ") + e.err);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // OpenCV's parser lets standard exceptions through: a fuzzed file made it
    // throw std::length_error (test/fuzz/regressions/camera_yaml/crash-f3a7bbe...).
    throw InputError(path, "", std::string("invalid OpenCV YAML (") + e.what() + ")");
  }
  try {
    CentralCameraParameters p;
    const cv::FileNode Kn = fs["camera_matrix"];
    if (Kn.empty()) throw InputError(path, "camera_matrix", "missing required field");
    cv::Mat K = readSmallMatrix(Kn, path, "camera_matrix");
    if (K.rows != 3 || K.cols != 3) throw InputError(path, "camera_matrix", "must be a 3x3 matrix");
    K.convertTo(K, CV_64F);
    p.gx = K.at<double>(0, 0);
    p.s = K.at<double>(0, 1);
    p.u0 = K.at<double>(0, 2);
    p.gy = K.at<double>(1, 1);
    p.v0 = K.at<double>(1, 2);
    cv::FileNode Dn = fs["distortion_coefficients"];
    if (Dn.empty()) Dn = fs["D"];
    if (!Dn.empty()) {
      cv::Mat D = readSmallMatrix(Dn, path, "distortion_coefficients");
      if (D.total() != 4)
        throw InputError(path, "distortion_coefficients", "must hold 4 values (k1, k2, p1, p2), got " +
                                                             std::to_string(D.total()));
      D.convertTo(D, CV_64F);
      p.distortion = {D.at<double>(0), D.at<double>(1), D.at<double>(2), D.at<double>(3)};
    }
    const cv::FileNode xin = fs["xi"];
    if (xin.empty()) throw InputError(path, "xi", "missing required field");
    p.xi = readFsScalar(xin, path, "xi");
    const cv::FileNode wn = fs["image_width"], hn = fs["image_height"];
    if (wn.empty()) throw InputError(path, "image_width", "missing image size");
    if (hn.empty()) throw InputError(path, "image_height", "missing image size");
    p.width = imageSide(readFsScalar(wn, path, "image_width"), path, "image_width");
    p.height = imageSide(readFsScalar(hn, path, "image_height"), path, "image_height");
    const cv::FileNode mn = fs["min_elevation_deg"], mx = fs["max_elevation_deg"];
    if (!mn.empty() || !mx.empty()) {
      p.has_elevation_limits = true;
      if (!mn.empty()) p.min_elevation = readFsScalar(mn, path, "min_elevation_deg") * kDeg;
      if (!mx.empty()) p.max_elevation = readFsScalar(mx, path, "max_elevation_deg") * kDeg;
    }
    return CentralCamera(p, path);
  } catch (const cv::Exception& e) {
    throw InputError(path, "", std::string("invalid cv::omnidir calibration: ") + e.err);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("invalid cv::omnidir calibration (") + e.what() + ")");
  }
}

CameraRig loadCameraRig(const std::string& name_or_path) {
  // A bare name is a preset of share/cameras, a name with a '/' or an extension
  // a file (resolveDataFile's rule): `--camera perspective` is the preset even
  // when the working directory holds a `perspective` directory or file.
  const std::string path = resolveDataFile(name_or_path, "cameras", ".yaml");
  const std::string text = readText(path);
  CameraRig rig;
  rig.source = path;
  rig.name = fs::path(path).stem().string();
  switch (detectFormat(path, text)) {
    case Format::kVispXml:
      rig.camera = loadVispXmlCamera(path);
      rig.rMc = defaultHandEye(false);
      return rig;
    case Format::kOmnidir:
      rig.camera = loadOmnidirCamera(path);
      rig.rMc = defaultHandEye(!rig.camera.isPerspective());
      return rig;
    case Format::kVmnav:
      break;
  }
  readVmnavCamera(path, rig);
  return rig;
}

void saveCameraRig(const CameraRig& rig, const std::string& path) {
  const CentralCameraParameters& p = rig.camera.parameters();
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "vmnav_camera" << YAML::Value << 1;
  out << YAML::Key << "name" << YAML::Value << rig.name;
  out << YAML::Key << "intrinsics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "image_width" << YAML::Value << p.width;
  out << YAML::Key << "image_height" << YAML::Value << p.height;
  out << YAML::Key << "xi" << YAML::Value << p.xi;
  out << YAML::Key << "gx" << YAML::Value << p.gx;
  out << YAML::Key << "gy" << YAML::Value << p.gy;
  out << YAML::Key << "s" << YAML::Value << p.s;
  out << YAML::Key << "u0" << YAML::Value << p.u0;
  out << YAML::Key << "v0" << YAML::Value << p.v0;
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginSeq << p.distortion.k1
      << p.distortion.k2 << p.distortion.p1 << p.distortion.p2 << YAML::EndSeq;
  if (p.has_elevation_limits) {
    out << YAML::Key << "min_elevation_deg" << YAML::Value << p.min_elevation / kDeg;
    out << YAML::Key << "max_elevation_deg" << YAML::Value << p.max_elevation / kDeg;
  }
  out << YAML::EndMap;
  out << YAML::Key << "rMc" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "translation" << YAML::Value << YAML::Flow << YAML::BeginSeq << rig.rMc[0][3]
      << rig.rMc[1][3] << rig.rMc[2][3] << YAML::EndSeq;
  out << YAML::Key << "rotation" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out << rig.rMc[i][j];
  out << YAML::EndSeq << YAML::EndMap << YAML::EndMap;

  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(path, "", "cannot write camera file");
    f << "# vmnav camera: intrinsics (unified model, px) and hand-eye rMc (m)\n" << out.c_str() << "\n";
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError(path, "", "write error");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path, "", "cannot rename temporary file: " + ec.message());
  }
}

}  // namespace vmnav
