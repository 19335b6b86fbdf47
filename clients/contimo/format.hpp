#pragma once
// How `contimo` prints a solution for people (the JSON object: contimo_cli/json_output.hpp). Shared by local and daemon modes
// so both print the same thing.

#include <optional>
#include <string>

#include "contimo/robot_description.hpp"
#include "contimo/types.hpp"
#include "contimo_cli/json_output.hpp"  // solution_json: the JSON object of a result

namespace contimo::cli {

//! Lines for a person: SI values, angles also in degrees.
std::string solution_text(const std::string& robot, const std::string& command, const Solution& s,
                          double solve_time_us);
//! `describe` for a person.
std::string description_text(const RobotDescription& d);

}  // namespace contimo::cli
