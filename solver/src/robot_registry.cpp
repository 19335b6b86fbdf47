#include "contimo/robot_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace contimo {

namespace fs = std::filesystem;

RobotRegistry RobotRegistry::load_directory(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw RobotFileError(dir + ": (directory): not a readable directory");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // deterministic load order
  RobotRegistry reg;
  for (const auto& f : files) reg.add(make_model(load_robot_file(f.string())));
  if (reg.empty()) throw RobotFileError(dir + ": (directory): holds no robot file (*.json)");
  return reg;
}

void RobotRegistry::add(std::unique_ptr<RobotModel> model) {
  const std::string name = model->name();
  if (models_.count(name))
    throw RobotFileError(model->description().source + ": name: robot '" + name + "' is already defined by " +
                         models_.at(name)->description().source);
  models_.emplace(name, std::shared_ptr<const RobotModel>(std::move(model)));
}

const RobotModel* RobotRegistry::find(const std::string& name) const {
  auto it = models_.find(name);
  return it == models_.end() ? nullptr : it->second.get();
}

std::vector<std::string> RobotRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& kv : models_) out.push_back(kv.first);
  return out;
}

std::string default_robot_dir() {
  if (const char* env = std::getenv("CONTIMO_ROBOT_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "contimo" / "robots";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return CONTIMO_SOURCE_ROBOT_DIR;
}

}  // namespace contimo
