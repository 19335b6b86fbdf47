#pragma once
// `contimo --local workspace`: workspace analysis with a progress bar, CSV and SVG output.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "backend.hpp"

namespace contimo::cli {

struct WorkspaceOptions {
  std::optional<double> resolution;  // default: 5 mm (CDR), 1 mm (planar)
  double phi = 0.0;
  std::string interference = "on";   // on | off | both
  std::string out;                   // CSV path; the SVG goes beside it (.svg)
  int threads = 2;
};

//! Adds the `workspace` subcommand and its options.
CLI::App* add_workspace_command(CLI::App& app, WorkspaceOptions& options);
//! Runs it in this process; returns the exit status (0: completed).
int run_workspace(Backend& backend, const std::string& robot, const WorkspaceOptions& options, bool json, bool local);

}  // namespace contimo::cli
