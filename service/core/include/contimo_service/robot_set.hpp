#pragma once
//! The robots one daemon serves, loaded once and shared by every thread: solver models are immutable (const
//! solves), so one set serves all lanes. A request keeps the set it was admitted under (a shared_ptr in its
//! Work), so a reload (SIGHUP) swaps the set without touching requests in flight.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_registry.hpp"

namespace contimo::service {

class RobotSet {
 public:
  //! Loads every robot file of `dir` (empty: default_robot_dir()). Throws RobotFileError.
  static std::shared_ptr<const RobotSet> load(const std::string& dir);

  const std::string& directory() const { return dir_; }
  const RobotRegistry& registry() const { return registry_; }
  const RobotModel* find(const std::string& name) const { return registry_.find(name); }
  //! Every robot has one (a planar robot's answers invalid_request: the model is defined for the CDR only).
  const KinetostaticModel* kinetostatic(const std::string& name) const;
  std::vector<std::string> names() const { return registry_.names(); }
  //! "a, b, c": for "unknown robot" messages.
  const std::string& known() const { return known_; }
  //! describe: the robot's describe_json with the file's name only (the daemon's layout is no client's business).
  const std::string* description(const std::string& name) const;
  //! describe of no robot: a JSON array of the names.
  const std::string& list_json() const { return list_json_; }
  //! "<op>: unknown robot 'x' (known: ...)" when the robot is not served; nullopt when it is.
  std::optional<std::string> unknown(const char* op, const std::string& name) const;

 private:
  std::string dir_;
  RobotRegistry registry_;
  std::map<std::string, std::unique_ptr<const KinetostaticModel>> kinetostatic_;
  std::map<std::string, std::string> descriptions_;
  std::string list_json_;
  std::string known_;
};

}  // namespace contimo::service
