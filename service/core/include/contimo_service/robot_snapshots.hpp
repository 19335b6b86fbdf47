#pragma once
//! Private copies of a RobotSet's files for the Ipopt worker processes, which load a robot directory themselves
//! at start. Pointing them at the live --robot-dir would let a broken file dropped there (which the daemon's
//! reload refuses, keeping the previous set) stop every worker that restarts afterwards, after a crash or a
//! reload: the copies hold exactly the files of the set the daemon serves. Not thread-safe (the engine calls it
//! under its reload lock); removes its directories when destroyed.

#include <string>
#include <vector>

#include "contimo_service/robot_set.hpp"

namespace contimo::service {

class RobotSnapshots {
 public:
  RobotSnapshots() = default;
  ~RobotSnapshots();
  RobotSnapshots(const RobotSnapshots&) = delete;
  RobotSnapshots& operator=(const RobotSnapshots&) = delete;

  //! A new directory (under the system's temporary directory) with a copy of each robot's file; the ones
  //! before the previous snapshot are removed (a worker starting may still be reading the previous one).
  //! Throws std::filesystem::filesystem_error.
  std::string take(const RobotSet& set);

 private:
  std::vector<std::string> dirs_;
  int next_ = 0;
};

}  // namespace contimo::service
