#include "contimo_service/robot_set.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace contimo::service {

std::shared_ptr<const RobotSet> RobotSet::load(const std::string& dir) {
  auto set = std::make_shared<RobotSet>();
  set->dir_ = dir.empty() ? default_robot_dir() : dir;
  set->registry_ = RobotRegistry::load_directory(set->dir_);
  nlohmann::json names = nlohmann::json::array();
  for (const auto& n : set->registry_.names()) {
    names.push_back(n);
    set->known_ += (set->known_.empty() ? "" : ", ") + n;
    RobotDescription public_view = set->registry_.find(n)->description();
    public_view.source = std::filesystem::path(public_view.source).filename().string();
    set->descriptions_.emplace(n, describe_json(public_view, -1));
    set->kinetostatic_.emplace(n, std::make_unique<const KinetostaticModel>(set->registry_.find(n)->description()));
  }
  set->list_json_ = names.dump();
  return set;
}

const KinetostaticModel* RobotSet::kinetostatic(const std::string& name) const {
  auto it = kinetostatic_.find(name);
  return it == kinetostatic_.end() ? nullptr : it->second.get();
}

const std::string* RobotSet::description(const std::string& name) const {
  auto it = descriptions_.find(name);
  return it == descriptions_.end() ? nullptr : &it->second;
}

std::optional<std::string> RobotSet::unknown(const char* op, const std::string& name) const {
  if (registry_.find(name)) return std::nullopt;
  return std::string(op) + ": unknown robot '" + name + "' (known: " + known_ + ")";
}

}  // namespace contimo::service
