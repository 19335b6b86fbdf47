#pragma once
// Where `contimo` sends its requests: the in-process solver (--local) or the daemon.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <atomic>

#include "contimo/constrained_ik.hpp"
#include "contimo/design_study.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"
#include "contimo/trajectory.hpp"
#include "contimo/types.hpp"

namespace contimo::cli {

struct Timed {
  Solution solution;
  double solve_time_us = 0.0;  //!< measured where the solver ran
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual Timed ik(const std::string& robot, const IkRequest& request) = 0;
  virtual Timed fk(const std::string& robot, const FkRequest& request) = 0;
  //! The robot's description; throws std::runtime_error if unknown.
  virtual RobotDescription describe(const std::string& robot) = 0;
  //! A checked trajectory; throws std::runtime_error for an unknown robot or a service failure (timeout, ...).
  virtual Trajectory plan(const std::string& /*robot*/, const MotionSpec& /*spec*/) {
    throw std::runtime_error("this backend does not plan trajectories");
  }
  //! Constrained IK by the daemon's Ipopt pool (--local solves in cmd_constrained.cpp instead).
  virtual ConstrainedIkResult constrained_ik(const std::string& /*robot*/, const ConstrainedIkRequest& /*request*/,
                                             double& /*solve_time_us*/) {
    throw std::runtime_error("constrained IK needs the daemon or --local");
  }
  //! A workspace job on the daemon; `cancel` (set from SIGINT) cancels it. Throws std::runtime_error when the
  //! job fails.
  virtual WorkspaceResult workspace(const std::string& /*robot*/, const WorkspaceRequest& /*request*/,
                                    const WorkspaceProgressFn& /*progress*/, const std::atomic<bool>* /*cancel*/) {
    throw std::runtime_error("workspace analysis needs the daemon or --local");
  }
  //! Where a daemon design study ran: each slice's instance ("" when one daemon took it all) and design count.
  struct DesignSlices {
    std::vector<std::string> instances;
    std::vector<std::size_t> designs;
  };
  struct DesignRemote {
    bool alpha_shapes = false;  //!< the planar paper's method (request.measure does not travel)
    double alpha = 0.005;       //!< its disk radius [m]
    std::size_t instances = 0;  //!< wait for this many serving instances first; 0: those seen in a status period
  };
  //! A design study as daemon jobs, spread over every daemon instance serving; `cancel` (SIGINT) cancels every
  //! slice. `request.measure` and `threads` do not travel. Throws std::runtime_error when a slice is refused or
  //! fails; a cancelled study is returned with status cancelled.
  virtual DesignStudyResult design(const std::string& /*robot*/, const DesignStudyRequest& /*request*/,
                                   const DesignRemote& /*how*/,
                                   const std::function<void(double, double)>& /*progress*/,
                                   const std::atomic<bool>* /*cancel*/, DesignSlices* /*slices*/) {
    throw std::runtime_error("design runs in this process: add --local");
  }
};

//! In-process solver over the robots of `robot_dir`, plus `robot_file` if given (it wins on a name clash).
std::unique_ptr<Backend> make_local_backend(const std::string& robot_dir, const std::string& robot_file);

}  // namespace contimo::cli
