#pragma once
//! Calibration of the planar robot's constant-curvature model (two steps, "Modeling, Calibration, and Evaluation
//! of a Tendon-Actuated Planar Parallel Continuum Robot", section III-B) and of the CDR's geometry, by bounded
//! nonlinear least squares (Ceres Solver). Conventions and limits: solver/calibration/README.md.
//!
//!   const Measurements data = read_measurements("m.csv", RobotType::planar);
//!   CalibrationResult r = calibrate(load_robot_file("planar.json"), data, {});
//!   if (r.status == Status::ok) write(calibrated_robot_json(r));
//!
//! Never throws for bad data: the status and message say what is wrong. A job may pass `progress`, called with
//! a fraction in [0, 1]; returning false cancels the run (status cancelled) at the next fit.

#include <functional>
#include <string>
#include <vector>

#include "contimo/evaluation.hpp"
#include "contimo/measurements.hpp"
#include "contimo/robot_description.hpp"

namespace contimo {

// The status is the one contimo::Status (types.hpp), so a daemon job reports it as it is:
//   ok; invalid_request: the data cannot determine the parameters (too few rows, no joints, rank deficiency: the
//   message says which and why), or the data are for another robot type, or the options are bad;
//   not_converged: the solver stopped without convergence (the result is not written); cancelled.

struct CalibrationOptions {
  int function = 0;                 //!< planar step 1: 0 = auto (the best usable Table I family on test rows), 1..13
  double orientation_weight = 0.0;  //!< [m/rad] weight of phi errors in step 2; 0: the nominal mean r_p
  int max_iterations = 200;         //!< per fit
  //! Below this reciprocal condition number of the column-scaled Jacobian a fit is rank deficient (refused);
  //! below `ill_conditioned` a Table I family is flagged and not selected.
  double rank_tolerance = 1e-10;
  double ill_conditioned = 1e-7;
};

struct ParameterEstimate {
  std::string name;    //!< e.g. "l_C,1", "psi_2", "k1,3", "r_p,1", "theta_p,2", "alpha_1"
  double value = 0;    //!< SI
  double std_error = 0;
  double nominal = 0;  //!< the value in the input robot file (k: the linear map's equivalent, else 0)
};

//! Step 1's outcome for one Table I family (Table I's analogue).
struct FunctionFit {
  int index = 0;
  std::string formula;
  double rms_train = 0, rms_test = 0;  //!< RMS of |M_i estimated - measured| [m]
  bool usable = false;                 //!< fitted, well conditioned, increasing: may be selected
  std::string note;                    //!< why not usable (excluded, ill-conditioned, not increasing, ...)
  double reciprocal_condition = 0;     //!< worst chain's, column-scaled Jacobian
  int iterations = 0;
  bool converged = false;
  std::vector<ParameterEstimate> parameters;  //!< l_C,i, psi_i, k_j,i
};

struct CalibrationResult {
  Status status = Status::invalid_request;
  std::string message;
  RobotType robot = RobotType::planar;
  std::vector<FunctionFit> functions;          //!< planar: all 13 families
  int selected_function = 0;
  std::vector<ParameterEstimate> parameters;   //!< every calibrated parameter of the result
  std::vector<std::string> unidentifiable;     //!< parameter names when refused for rank deficiency
  ErrorStats before_train, before_test, after_train, after_test;  //!< platform pose errors, input and result
  std::vector<PoseError> before_pairs, after_pairs;                //!< every row's, for plots
  std::vector<Split> pair_splits;
  bool converged = false;
  int iterations = 0;                          //!< summed over the fits of the result
  RobotDescription calibrated;                 //!< valid when ok
  std::string measurements, measurements_sha256;  //!< the data's source and digest (for the record)
};

using CalibrationProgress = std::function<bool(double progress)>;

//! Calibrates `nominal` on the measurements.
CalibrationResult calibrate(const RobotDescription& nominal, const Measurements& data, const CalibrationOptions& options,
                            const CalibrationProgress& progress = {});

//! The calibrated robot file (JSON text, loads with load_robot_file), with its `calibration` block; `date`
//! in ISO 8601 (UTC).
std::string calibrated_robot_json(const CalibrationResult& result, const std::string& date);

}  // namespace contimo
