#include "vmnav/navigate/goal.h"

#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {
bool isInteger(const std::string& s) {
  if (s.empty()) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return s.size() < 10;
}
}  // namespace

int resolveGoal(const VisualMemory& memory, const std::string& spec, const LocalizerOptions& localizer,
                const std::string& option) {
  if (isInteger(spec)) {
    const int id = std::stoi(spec);
    if (!memory.hasKeyImage(id))
      throw InputError(option, "", "no key image with id " + spec + " in the memory (" +
                                       std::to_string(memory.size()) + " key images)");
    return id;
  }
  const auto colon = spec.rfind(':');
  std::error_code ec;
  if (colon != std::string::npos && !std::filesystem::exists(spec, ec)) {
    const std::string name = spec.substr(0, colon), index = spec.substr(colon + 1);
    for (const VisualPath& p : memory.paths()) {
      if (p.name != name) continue;
      const int n = static_cast<int>(p.key_ids.size());
      int i = 0;
      if (index == "mid") {
        i = n / 2;
      } else if (isInteger(index)) {
        i = std::stoi(index);
        if (i < 0) i += n;
      } else {
        throw InputError(option, "", "expected PATH:INDEX (INDEX an integer or 'mid'), got '" + spec + "'");
      }
      if (i < 0 || i >= n)
        throw InputError(option, "", "path '" + name + "' has " + std::to_string(n) + " key images, index '" +
                                         index + "' is out of range");
      return p.key_ids[i];
    }
    throw InputError(option, "", "no visual path named '" + name + "' in the memory");
  }
  if (!std::filesystem::is_regular_file(spec, ec))
    throw InputError(option, "", "'" + spec + "' is neither a key image id, PATH:INDEX, nor an image file");
  cv::Mat img = cv::imread(spec, cv::IMREAD_GRAYSCALE);
  if (img.empty()) throw InputError(spec, "", "cannot decode goal image");
  const CentralCamera& cam = memory.rig.camera;
  if (img.cols != cam.width() || img.rows != cam.height())
    throw InputError(spec, "", "goal image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                   ", the memory's camera is " + std::to_string(cam.width()) + "x" +
                                   std::to_string(cam.height()));
  Localizer loc(memory, localizer);
  const LocalizationResult r = loc.localize(img);
  if (!r.found || !r.confident)
    throw InputError(spec, "", "the goal image matches no key image of the memory with confidence");
  return r.key_id;
}

int defaultReplayGoal(const VisualMemory& memory, const std::string& images_dir, const std::string& option) {
  std::filesystem::path dir(images_dir);
  while (dir.has_relative_path() && dir.filename().empty()) dir = dir.parent_path();  // "run/P0/" -> "run/P0"
  const std::string name = dir.filename().string();
  const std::vector<VisualPath>& paths = memory.paths();
  for (const VisualPath& p : paths)
    if (p.name == name && !p.key_ids.empty()) return p.key_ids.back();
  if (paths.size() == 1 && !paths.front().key_ids.empty()) return paths.front().key_ids.back();
  std::string listed;
  for (const VisualPath& p : paths)
    listed += (listed.empty() ? "" : ", ") + p.name + " (" + std::to_string(p.key_ids.size()) + " key images)";
  throw InputError(option, "",
                   "not given, and the replayed directory '" + name +
                       "' names no path of the memory: give the goal as PATH:INDEX (e.g. PATH:-1, the end of "
                       "PATH), a key image id or an image file; the memory's paths: " +
                       (listed.empty() ? std::string("none") : listed));
}

}  // namespace vmnav
