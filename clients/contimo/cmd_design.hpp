#pragma once
// `contimo --local design`: the papers' design studies (CDR paper §2.2: alpha and L; planar paper §II-C: r_Base),
// the workspace of every design, the optimum, a CSV table and SVG pictures.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "backend.hpp"

namespace contimo::cli {

struct DesignOptions {
  std::vector<std::string> sweeps;   // NAME=FROM:TO:STEP; alpha in degrees, lengths in m
  std::optional<double> resolution;  // default 10 mm (cdr), 2 mm (planar)
  double phi = 0.0;
  std::string interference = "on";   // on | off
  std::string hold = "tube";         // tube | translator
  std::string structural, box;       // on | off; empty: as the robot file says
  std::string csv, svg_dir;
  int threads = 2;
  std::string method = "grid";       // planar: grid | alpha (the planar paper's alpha shapes)
  double alpha = 0.005;              // planar, alpha method: alpha-disk radius [m]
  int instances = 0;                 // daemon: instances to wait for before cutting the study; 0: those seen
};

CLI::App* add_design_command(CLI::App& app, DesignOptions& options);
//! Runs the study (in this process with `local`, else as daemon jobs); returns the exit status (0: completed,
//! 130: interrupted).
int run_design(Backend& backend, const std::string& robot, const DesignOptions& options, bool json, bool local);

}  // namespace contimo::cli
