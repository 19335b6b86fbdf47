#pragma once
//! The JSON objects `contimo --json` prints (keys in the README): one solution (ik, fk) and one trajectory (plan).
//! The CLI and the HTTP gateway both answer with these, so an answer over HTTP is the CLI's, key for key.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "contimo/design_study.hpp"
#include "contimo/trajectory.hpp"
#include "contimo/types.hpp"
#include "contimo/workspace.hpp"

namespace contimo::cli {

nlohmann::json json_vec(const Vec3& v);
nlohmann::json json_mat(const Mat3& m);  //!< rows

//! An ik or fk answer; `backlash` (dx, dy, dphi) adds `backlash_error` [m] and `backlash_error_pose`.
nlohmann::json solution_object(const std::string& robot, const std::string& command, const Solution& s,
                               double solve_time_us, const std::optional<Vec3>& backlash = std::nullopt);
//! solution_object as one line of text.
std::string solution_json(const std::string& robot, const std::string& command, const Solution& s,
                          double solve_time_us, const std::optional<Vec3>& backlash = std::nullopt);
//! A plan: status, message, duration, length, the failure (when refused) and every sample.
nlohmann::json trajectory_object(const std::string& robot, const Trajectory& t);
//! `contimo workspace --json` (without the file names it wrote): the CDR's runs (one per interference setting,
//! with the ratio to the CDR paper's volume) or the planar area at phi of `results.front()`.
nlohmann::json workspace_object(const std::string& robot, bool cdr, double resolution,
                                const std::vector<WorkspaceResult>& results);

//! A design study's `designs` [{the swept parameters by name, `volume` (CDR, m^3) or `area` (planar, m^2)}] and
//! `optimum` (the same keys; null when no design completed), the keys `contimo design --json` prints them with.
nlohmann::json design_object(const DesignStudyResult& r);

}  // namespace contimo::cli
