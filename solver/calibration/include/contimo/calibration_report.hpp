#pragma once
//! The calibration, evaluation and backlash results as JSON: the keys `contimo calibrate/evaluate/backlash --json`
//! print, and what the daemon's jobs and evaluate request send (Reply.description), so the command line prints
//! the same whether the work ran in this process or in contimod. SI units.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "contimo/backlash.hpp"
#include "contimo/calibration.hpp"
#include "contimo/evaluation.hpp"

namespace contimo {

//! status, message, measurements, sha256, rows {train, test}, functions [...], selected_function, parameters
//! [{name, value, std_error, nominal}], unidentifiable, before/after {train, test: ErrorStats}, converged,
//! iterations. (No robot, command or out: the command line adds them.)
nlohmann::json calibration_report(const CalibrationResult& r, const Measurements& data);

//! Predicted-vs-measured pairs (for plots) as [[mx, my, mz, px, py, pz], ...] and back (malformed entries skipped).
nlohmann::json pairs_json(const std::vector<PoseError>& pairs);
std::vector<PoseError> pairs_of(const nlohmann::json& j);

//! Pose evaluation: layout "pose", measurements, targets, reference_length, iso9283 {...}, repeatability {...},
//! accuracy {ErrorStats with percentages of reference_length}.
nlohmann::json pose_evaluation_report(const PoseEvaluation& e);
//! Path evaluation: layout "path", reference_length, samples, duration, compared, after_plan_end, accuracy.
nlohmann::json path_evaluation_report(const PathEvaluation& e, const Trajectory& plan);

//! The whole map (cells as [x, y, dx, dy, dphi, position, near_singular]) and back. backlash_map_of throws
//! std::invalid_argument for a malformed one.
nlohmann::json backlash_map_json(const BacklashMap& m);
BacklashMap backlash_map_of(const nlohmann::json& j);
//! The summary `contimo backlash --json` prints (no cells): phi, resolution, cells (count), displacement, max.
nlohmann::json backlash_summary(const BacklashMap& m);

}  // namespace contimo
