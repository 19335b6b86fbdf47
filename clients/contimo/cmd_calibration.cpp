// Registration of the calibration and accuracy commands, and what they share.
#include "cmd_calibration.hpp"
#include "contimo/exit_status.hpp"

#include <fstream>
#include <iostream>

#include "backend.hpp"
#include "contimo/measurements.hpp"

namespace contimo::cli {

void add_calibration_commands(CLI::App& app, CalibrationCommands& c) {
  c.calibrate = app.add_subcommand(
      "calibrate",
      "Fit the robot's model to measurements (a daemon job, or this process with --local; planar: the planar paper's two\n"
      "steps (section III-B) over the 13 Table I functions; CDR: its geometry). Writes a robot file every command accepts\n"
      "(--robot-file), or one the daemon serves once it is in its robot directory and contimod got SIGHUP.");
  c.calibrate->add_option("--measurements", c.measurements,
                          "CSV with a header row, SI units, angles in rad. planar: split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,"
                          "m3x,m3y,x,y,phi (m* may be empty); cdr: split,q1,q2,q3,x,y,z. split is train or test")
      ->required();
  c.calibrate->add_option("--out", c.out, "The calibrated robot file to write (only when the fit succeeds)")->required();
  c.calibrate->add_option("--function", c.function,
                          "planar step 1: auto (the best usable function on the test rows) or a Table I index 1..13")
      ->capture_default_str();
  c.calibrate->add_option("--orientation-weight", c.orientation_weight,
                          "planar step 2: metres per radian of orientation error (default: the platform radius r_p)");
  c.calibrate->add_option("--plot", c.plot, "Write an SVG of the platform error vectors before and after");
  c.calibrate->add_option("--name", c.name,
                          "The calibrated robot's name (default: the robot's own); another name lets one robot directory "
                          "serve both, e.g. after a daemon's reload (SIGHUP)");

  c.sample = app.add_subcommand(
      "calibrate-sample",
      "Write a synthetic measurement file: a true robot perturbed from the given one (by --seed), commanded by a\n"
      "model's IK, measured with Gaussian noise. Try calibrate and evaluate without a robot.");
  c.sample->add_option("--out", c.out, "The CSV to write")->required();
  c.sample->add_option("--kind", c.kind,
                       "calibration: the paper's 189 poses (126 train, 63 test); poses: 63 targets x --repeats for "
                       "evaluate; path: a planned motion's measured poses for evaluate --plan")
      ->check(CLI::IsMember({"calibration", "poses", "path"}))
      ->capture_default_str();
  c.sample->add_option("--seed", c.seed, "Picks the true robot and the noise")->capture_default_str();
  c.sample->add_option("--commanded-by", c.commanded_by,
                       "poses, path: the robot file whose IK commands the targets (e.g. calibrated.json; default: the robot)");
  c.sample->add_option("--repeats", c.repeats, "poses: measurements per target")->check(CLI::Range(1, 1000))->capture_default_str();
  c.sample->add_option("--plan", c.plan, "path: a motion spec file (default: the 50 mm circle at 50 mm/s)");
  c.sample->add_option("--noise", c.noise, "Standard deviation of each measured coordinate [m]")->capture_default_str();
  c.sample->add_option("--orientation-noise", c.orientation_noise, "Standard deviation of phi [rad]")->capture_default_str();
  c.sample->add_option("--true-function", c.true_function, "planar: the truth's Table I family, 5 or 7")
      ->check(CLI::IsMember({5, 7}))->capture_default_str();
  c.sample->add_option("--truth-out", c.truth_out, "Also write the true robot file here");

  c.evaluate = app.add_subcommand(
      "evaluate",
      "Accuracy from measurements (planar; a daemon request, or this process with --local). Pose rows target,x_cmd,y_cmd,phi_cmd,x,y,phi (a repeated target =\n"
      "repeated measurements): ISO 9283 AP and RP, repeatability as 2 sigma, accuracy mean/max/sigma/RMS, also as\n"
      "% of l_C. Path rows t,x,y,phi with --plan SPEC: path accuracy against the planned samples at the same times.");
  c.evaluate->add_option("--measurements", c.measurements, "The pose or path CSV")->required();
  c.evaluate->add_option("--plan", c.plan, "Path rows: the motion spec file (JSON, as for plan --spec) they followed");
  c.evaluate->add_option("--plot", c.plot, "Write an SVG of the error vectors");

  c.backlash = app.add_subcommand(
      "backlash",
      "Eq. 10 of the planar paper over the workspace (a daemon job, or this process with --local): dx = |J| 2 pi r_act n_S /\n"
      "n_spr per cell, as CSV and an SVG heat map (beside the CSV) with the maximum marked. Motors from the robot file\n"
      "(actuation.motor) or the options.");
  c.backlash->add_option("--out", c.out, "The CSV to write (x,y,phi,dx,dy,dphi,position_error,near_singular)")->required();
  c.backlash->add_option("--phi", c.phi, "Platform orientation [rad]")->capture_default_str();
  c.backlash->add_option("--resolution", c.resolution, "Grid step [m]")->check(CLI::Range(1e-4, 0.1))->capture_default_str();
  c.backlash->add_option("--steps-per-rev", c.steps_per_revolution, "n_spr: motor steps per revolution")->check(CLI::PositiveNumber);
  c.backlash->add_option("--min-steps", c.min_steps, "n_S,1,n_S,2,n_S,3: steps lost after a reversal, per motor");
  for (CLI::App* s : {c.calibrate, c.sample, c.evaluate, c.backlash}) s->fallthrough();
}

RobotDescription chosen_robot(const RobotChoice& c) {
  if (c.robot.empty() && c.robot_file.empty()) throw CLI::RequiredError("--robot or --robot-file");
  return make_local_backend(c.robot_dir, c.robot_file)->describe(c.robot);
}

std::string remote_robot(const RobotChoice& c) {
  if (!c.robot_file.empty()) throw CLI::ValidationError("--robot-file", "needs --local (the daemon serves its own robot directory)");
  if (c.robot.empty()) throw CLI::RequiredError("--robot");
  if (!c.remote) throw CLI::ValidationError("--local", "the daemon client is not available in this build; run with --local");
  return c.robot;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!(f << text)) throw std::runtime_error("cannot write " + path);
}

int run_calibration_command(const CalibrationCommands& c, const RobotChoice& robot) {
  try {
    if (c.calibrate->parsed()) return run_calibrate(c, robot);
    if (c.sample->parsed()) return run_calibrate_sample(c, robot);
    if (c.evaluate->parsed()) return run_evaluate(c, robot);
    return run_backlash(c, robot);
  } catch (const CLI::Error& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return 2;
  } catch (const MeasurementError& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return 3;
  } catch (const RobotFileError& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return exit_status::of(e);  // 4 when the daemon is unavailable
  }
}

}  // namespace contimo::cli
