#pragma once
// `contimo ik|fk --model kinetostatic`: the load-aware CDR model, in process (--local) or asked of contimod.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_description.hpp"

namespace contimo::cli {

//! The options that choose the model and the load.
struct KinetostaticCli {
  std::string model = "cc";
  std::string load, moment, gravity_direction;
  bool no_gravity = false, shapes = false;
  //! True when the request is for the kinetostatic model (or names a load, which only it takes).
  bool wanted() const { return model == "kinetostatic"; }
  //! True when a load option was given (they need --model kinetostatic).
  bool names_load() const { return !load.empty() || !moment.empty() || !gravity_direction.empty() || no_gravity; }
  //! The load these options describe. Throws CLI::ValidationError for a malformed triple.
  Load to_load() const;
};

//! Adds --model, --load, --moment, --gravity-direction, --no-gravity (and --shapes) to an ik, fk or plan subcommand.
void add_kinetostatic_options(CLI::App& command, KinetostaticCli& options, bool shapes = true);

//! A kinetostatic answer and the solve time measured where it ran.
struct KinetostaticTimed {
  KinetostaticResult result;
  double solve_time_us = 0.0;
};

//! Where a kinetostatic request is solved: in process, or by contimod (kinetostatic_dds.cpp).
class KinetostaticBackend {
 public:
  virtual ~KinetostaticBackend() = default;
  //! The robot's description; throws std::runtime_error if unknown.
  virtual RobotDescription describe(const std::string& robot) = 0;
  virtual KinetostaticTimed ik(const RobotDescription& robot, const KinetostaticIkRequest& request) = 0;
  virtual KinetostaticTimed fk(const RobotDescription& robot, const KinetostaticFkRequest& request) = 0;
};

//! What main needs to run a kinetostatic request.
struct KinetostaticRun {
  bool local = false, json = false, inverse = true;
  std::string robot, robot_file, robot_dir;
  std::string point;  //!< --position (ik) or --actuation (fk)
  //! Without --local: the daemon's backend (empty in a build without DDS).
  std::function<std::unique_ptr<KinetostaticBackend>()> remote;
};

//! -1 when the request is for constant curvature (main goes on); else solves and prints, and returns the exit
//! code (0 ok, 1 solver status not ok, 2 usage, 3 other errors). Load options without --model kinetostatic: 2.
int run_if_kinetostatic(const KinetostaticCli& options, const KinetostaticRun& run);

}  // namespace contimo::cli
