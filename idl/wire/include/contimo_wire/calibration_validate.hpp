#pragma once
//! wire::validate's checks of the requests that carry calibration JSON in motion_spec (calibration_wire.hpp).

#include <optional>
#include <string>

#include "contimo.h"

namespace contimo::wire {

//! The checks of job_start's motion_spec for kinds that carry their goal there (calibrate, backlash,
//! design).
std::optional<std::string> validate_json_goal(const contimo_msgs::Request& r);
//! The checks of an evaluate request.
std::optional<std::string> validate_evaluate(const contimo_msgs::Request& r);

}  // namespace contimo::wire
