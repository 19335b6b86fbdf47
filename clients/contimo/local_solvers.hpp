#pragma once
//! The two solves `contimo --local` hands to Ipopt and Ceres: constrained IK and calibration.
//!
//! They live in a module of their own (libcontimo-local-solvers.so), loaded the first time one of them runs,
//! so that every other command, above all a one-shot request to the daemon, starts without mapping Ipopt,
//! MUMPS, Ceres and their 25 libraries: that took a third of a `contimo ping` (12 of 35 ms of CPU before the
//! program's first line). Only descriptions and plain results cross the boundary; the module builds its own
//! model from the description.

#include "contimo/calibration.hpp"
#include "contimo/constrained_ik.hpp"

namespace contimo::cli {

//! Loads the module now (the first solve would otherwise), so that a timed solve times the solve only. Throws
//! std::runtime_error, saying where it looked, when the module is missing or of another build.
void load_local_solvers();

ConstrainedIkResult local_constrained_ik(const RobotDescription& robot, const ConstrainedIkRequest& request);

CalibrationResult local_calibrate(const RobotDescription& nominal, const Measurements& data,
                                  const CalibrationOptions& options, const CalibrationProgress& progress);

//! The module's entry point: one table, looked up by name with dlsym.
struct LocalSolverTable {
  int version;  //!< local_solvers_version: a module of another build is refused, not called
  ConstrainedIkResult (*constrained_ik)(const RobotDescription&, const ConstrainedIkRequest&);
  CalibrationResult (*calibrate)(const RobotDescription&, const Measurements&, const CalibrationOptions&,
                                 const CalibrationProgress&);
};
inline constexpr int local_solvers_version = 1;
inline constexpr const char* local_solvers_symbol = "contimo_local_solvers";

}  // namespace contimo::cli
