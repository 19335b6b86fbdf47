#pragma once
// `contimo --local ik ... --constrained [always|fallback]`: constrained IK in this process, single-threaded
// (one Ipopt at a time; the daemon uses the worker-process pool instead).

#include <CLI/CLI.hpp>
#include <string>

#include "backend.hpp"

namespace contimo::cli {

struct ConstrainedCliOptions {
  std::string policy;  // empty: Newton only; "always" or "fallback"
  double min_singularity = 0.0;
  bool no_interference = false;
  bool enabled() const { return !policy.empty(); }
};

//! Adds --constrained and its companions to the ik subcommand.
void add_constrained_option(CLI::App& ik, ConstrainedCliOptions& options);
//! Solves and prints; returns the exit status (0: ok, 1: nearest_feasible or worse).
int run_constrained_ik(Backend& backend, const std::string& robot, const IkRequest& request,
                       const ConstrainedCliOptions& options, bool json, bool local);

}  // namespace contimo::cli
