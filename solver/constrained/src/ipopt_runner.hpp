#pragma once
// Runs Ipopt on an NlpProblem. Ipopt-free header: the adapter lives in ipopt_nlp.hpp.

#include <string>

#include "contimo/constrained_ik.hpp"
#include "nlp_problem.hpp"

namespace contimo::constrained {

struct IpoptSettings {
  int max_iterations = 300;
  double tolerance = 1e-10;       // Ipopt's scaled KKT tolerance
  double constraint_tolerance = 1e-10;
};

struct IpoptOutcome {
  int status = -199;       // Ipopt::ApplicationReturnStatus
  std::string status_name;
  bool success = false;    // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  bool warm_started = false;  // `warm` matched the problem and was used
  Eigen::VectorXd x;
  WarmStart warm;          // x and multipliers at the end
};

//! One Ipopt solve, silent, options never read from a file. Holds a process-wide lock for the whole
//! application life: Ipopt 3.11 with MUMPS must never run in two threads of one process.
//! `warm` (if it matches the problem's sizes) starts from a previous primal-dual point.
IpoptOutcome run_ipopt(const NlpProblem& problem, const IpoptSettings& settings, const WarmStart* warm);

}  // namespace contimo::constrained
