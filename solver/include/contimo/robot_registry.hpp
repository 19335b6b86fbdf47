#pragma once
//! The robots a process serves, by name.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contimo/robot_model.hpp"

namespace contimo {

class RobotRegistry {
 public:
  //! Loads every `*.json` file of a directory. Throws RobotFileError on the first bad file
  //! or a duplicate name, or when the directory holds no robot.
  static RobotRegistry load_directory(const std::string& dir);

  //! Adds a model; throws RobotFileError if its name is taken.
  void add(std::unique_ptr<RobotModel> model);
  //! The model of that name, or nullptr.
  const RobotModel* find(const std::string& name) const;
  std::vector<std::string> names() const;
  bool empty() const { return models_.empty(); }

 private:
  std::map<std::string, std::shared_ptr<const RobotModel>> models_;
};

//! The directory of the robot files shipped with contimo: $CONTIMO_ROBOT_DIR if set, else the
//! installed share/contimo/robots beside the executable, else the source tree's deploy/robots.
std::string default_robot_dir();

}  // namespace contimo
