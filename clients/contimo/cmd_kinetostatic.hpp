#pragma once
// `contimo ik|fk --model kinetostatic`: the load-aware CDR model, in process (--local).
#include <CLI/CLI.hpp>
#include <string>

namespace contimo::cli {

//! The options that choose the model and the load.
struct KinetostaticCli {
  std::string model = "cc";
  std::string load, moment, gravity_direction;
  bool no_gravity = false, shapes = false;
  //! True when the request is for the kinetostatic model (or names a load, which only it takes).
  bool wanted() const { return model == "kinetostatic"; }
};

//! Adds --model, --load, --moment, --gravity-direction, --no-gravity, --shapes to an ik or fk subcommand.
void add_kinetostatic_options(CLI::App& command, KinetostaticCli& options);

//! What main needs to run a kinetostatic request.
struct KinetostaticRun {
  bool local = false, json = false, inverse = true;
  std::string robot, robot_file, robot_dir;
  std::string point;  //!< --position (ik) or --actuation (fk)
};

//! -1 when the request is for constant curvature (main goes on); else solves and prints, and returns the exit
//! code (0 ok, 1 solver status not ok, 2 usage, 3 other errors). Load options without --model kinetostatic: 2.
int run_if_kinetostatic(const KinetostaticCli& options, const KinetostaticRun& run);

}  // namespace contimo::cli
