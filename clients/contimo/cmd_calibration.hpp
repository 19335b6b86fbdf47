#pragma once
// Calibration and accuracy commands, in this process with --local, else by contimod (calibrate and backlash as
// jobs, evaluate as a request; calibration_dds.cpp); the output is the same either way (the daemon sends the
// JSON of contimo/calibration_report.hpp and both paths print from it):
//   calibrate         fit the robot file to measurements (cmd_calibrate.cpp)
//   calibrate-sample  write a synthetic measurement file (cmd_calibrate.cpp)
//   evaluate          ISO 9283 pose accuracy and repeatability, path accuracy (cmd_accuracy.cpp)
//   backlash          the eq. 10 backlash map (cmd_accuracy.cpp)

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "contimo/backlash.hpp"

#include "contimo/robot_description.hpp"

namespace contimo::cli {

struct CalibrationCommands {
  CLI::App *calibrate = nullptr, *sample = nullptr, *evaluate = nullptr, *backlash = nullptr;
  // calibrate
  std::string measurements, out, function = "auto", plot, name;
  double orientation_weight = 0.0;
  // calibrate-sample
  std::string kind = "calibration", commanded_by, truth_out, plan;
  std::uint64_t seed = 1;
  int repeats = 20, true_function = 5;
  double noise = 1e-4, orientation_noise = 0.0017453292519943296;
  // backlash
  double phi = 0.0, resolution = 0.002;
  std::optional<int> steps_per_revolution;
  std::string min_steps;

  bool parsed() const {
    return calibrate->parsed() || sample->parsed() || evaluate->parsed() || backlash->parsed();
  }
};

//! The daemon's side of the commands (calibration_dds.cpp). Each returns the daemon's JSON answer
//! (client/calibration.hpp), null when the job was cancelled; throws std::runtime_error for a refusal or a
//! service failure (the daemon's message).
class CalibrationRemote {
 public:
  using Progress = std::function<void(double fraction, double elapsed_s)>;
  virtual ~CalibrationRemote() = default;
  virtual nlohmann::json calibrate(const std::string& robot, const std::string& csv, const std::string& source,
                                   int function, double orientation_weight, const Progress& progress,
                                   const std::atomic<bool>* cancel) = 0;
  virtual nlohmann::json backlash(const std::string& robot, const BacklashOptions& options, const Progress& progress,
                                  const std::atomic<bool>* cancel) = 0;
  virtual nlohmann::json evaluate(const std::string& robot, const std::string& csv, const std::string& source,
                                  const std::string& plan_spec) = 0;
};

//! The robot the command runs on, as main.cpp's options give it, and where the work runs.
struct RobotChoice {
  std::string robot, robot_file, robot_dir;
  bool json = false;
  bool local = true;  //!< false: calibrate, backlash and evaluate ask the daemon (remote())
  std::function<std::unique_ptr<CalibrationRemote>()> remote;
};

void add_calibration_commands(CLI::App& app, CalibrationCommands& c);
//! Runs the parsed one; returns the exit status (0 ok, 1 refused or not converged, 2 usage, 3 file errors).
int run_calibration_command(const CalibrationCommands& c, const RobotChoice& robot);

// The commands, one by one.
int run_calibrate(const CalibrationCommands& c, const RobotChoice& robot);
int run_calibrate_sample(const CalibrationCommands& c, const RobotChoice& robot);
int run_evaluate(const CalibrationCommands& c, const RobotChoice& robot);
int run_backlash(const CalibrationCommands& c, const RobotChoice& robot);

//! The robot description chosen by --robot / --robot-file / --robot-dir; throws std::runtime_error.
contimo::RobotDescription chosen_robot(const RobotChoice& robot);
//! The robot a daemon command names (--robot; --robot-file needs --local). Throws CLI::Error.
std::string remote_robot(const RobotChoice& robot);
//! Writes text to a file; throws std::runtime_error.
void write_text(const std::string& path, const std::string& text);

}  // namespace contimo::cli
