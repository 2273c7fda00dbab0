#include "vmnav/eval/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <visp3/core/vpQuaternionVector.h>

#include "vmnav/core/error.h"

namespace fs = std::filesystem;

namespace vmnav {

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot write trajectory file");
  out << "# timestamp tx ty tz qx qy qz qw (robot frame in world frame, m)\n";
  out << std::fixed << std::setprecision(6);
  for (const StampedPose& p : poses) {
    vpQuaternionVector q(p.wMr.getRotationMatrix());
    out << p.timestamp << ' ' << p.wMr[0][3] << ' ' << p.wMr[1][3] << ' ' << p.wMr[2][3] << ' ' << q.x() << ' '
        << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  if (!out) throw InputError(path, "", "write error");
}

std::vector<StampedPose> readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open trajectory file");
  std::vector<StampedPose> poses;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    double v[8];
    for (double& x : v) {
      if (!(is >> x) || !std::isfinite(x))
        throw InputError(path + ":" + std::to_string(lineno), "", "expected 8 finite numbers");
    }
    vpQuaternionVector q(v[4], v[5], v[6], v[7]);
    if (std::abs(q.magnitude() - 1.0) > 1e-3)
      throw InputError(path + ":" + std::to_string(lineno), "quaternion", "not a unit quaternion");
    StampedPose p;
    p.timestamp = v[0];
    p.wMr.buildFrom(vpTranslationVector(v[1], v[2], v[3]), vpRotationMatrix(q));
    poses.push_back(p);
  }
  return poses;
}

std::string groundTruthDirFor(const std::string& memory_dir) {
  std::string d = memory_dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d + "_groundtruth";
}

void saveTeachGroundTruth(const TeachGroundTruth& truth, const std::string& dir) {
  const fs::path final_dir(dir);
  const fs::path tmp = final_dir.string() + ".tmp";
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw InputError(tmp.string(), "", "cannot create directory: " + ec.message());
  {
    std::ofstream csv(tmp / "keyimages.csv");
    csv << "# ground truth of key images (evaluation only): id,path,index,timestamp,x,y,yaw\n";
    csv << "# world: " << truth.world << "\n";
    csv << std::setprecision(10);
    std::vector<StampedPose> kp;
    for (const auto& [id, k] : truth.key_images) {
      csv << k.key_id << ',' << k.path_id << ',' << k.index << ',' << k.timestamp << ',' << k.wPr.x << ','
          << k.wPr.y << ',' << k.wPr.yaw << '\n';
      kp.push_back({k.timestamp, toHomogeneous(k.wPr)});
    }
    if (!csv) throw InputError((tmp / "keyimages.csv").string(), "", "write error");
    writeTum((tmp / "keyimages.tum").string(), kp);
  }
  for (const auto& [pid, traj] : truth.trajectories)
    writeTum((tmp / ("taught_path_" + std::to_string(pid) + ".tum")).string(), traj);
  if (truth.sensor) saveTeachSensorRecord(*truth.sensor, (tmp / kTeachSensorFile).string());
  const fs::path old = final_dir.string() + ".old";
  fs::remove_all(old, ec);
  if (fs::exists(final_dir)) fs::rename(final_dir, old, ec);
  fs::rename(tmp, final_dir, ec);
  if (ec) throw InputError(dir, "", "cannot move ground truth into place: " + ec.message());
  fs::remove_all(old, ec);
}

TeachGroundTruth loadTeachGroundTruth(const std::string& dir) {
  TeachGroundTruth truth;
  const fs::path csv_path = fs::path(dir) / "keyimages.csv";
  std::ifstream csv(csv_path);
  if (!csv) throw InputError(csv_path.string(), "", "cannot open ground truth file");
  std::string line;
  int lineno = 0;
  while (std::getline(csv, line)) {
    ++lineno;
    if (line.rfind("# world: ", 0) == 0) truth.world = line.substr(9);
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    KeyImageTruth k;
    if (!(is >> k.key_id >> k.path_id >> k.index >> k.timestamp >> k.wPr.x >> k.wPr.y >> k.wPr.yaw))
      throw InputError(csv_path.string() + ":" + std::to_string(lineno), "", "expected 7 values");
    truth.key_images[k.key_id] = k;
  }
  const fs::path sensor_path = fs::path(dir) / kTeachSensorFile;
  if (fs::exists(sensor_path)) truth.sensor = loadTeachSensorRecord(sensor_path.string());
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("taught_path_", 0) == 0 && entry.path().extension() == ".tum") {
      const int pid = std::atoi(name.substr(12).c_str());
      truth.trajectories[pid] = readTum(entry.path().string());
    }
  }
  return truth;
}

}  // namespace vmnav
