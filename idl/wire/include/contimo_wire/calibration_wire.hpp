#pragma once
//! Calibration over the wire (issue 12): the calibrate and backlash job goals and the evaluate request's input.
//! The IDL structs stay as they are (an older client's shorter sample must still deserialize in the daemon), so
//! these travel as JSON text in Request.motion_spec (at most max_motion_spec_length bytes), the job kind in
//! JobGoal.kind; the results come back as JSON text in Reply.description (calibration_report.hpp's keys).
//! Parsing here validates every bound, so wire::validate (and the request fuzzer) covers it. No IDL type here
//! (the client library's public headers include it); the request checks are in calibration_validate.hpp.
//!
//!   calibrate  {"measurements": CSV text, "source": "m.csv", "function": 0 (auto) | 1..13, "orientation_weight": m/rad}
//!   backlash   {"phi": rad, "resolution": m, "motor": {"steps_per_revolution": n, "min_detectable_steps": [a, b, c]}}
//!   evaluate   {"measurements": CSV text, "source": "poses.csv", "plan": motion spec JSON text (path rows only)}

#include <optional>
#include <string>

#include "contimo/robot_description.hpp"

namespace contimo::wire {

struct CalibrateGoal {
  std::string measurements;  //!< the CSV text
  std::string source;        //!< the file's name, for "file:line:column" messages and the record
  int function = 0;          //!< planar step 1: 0 auto, else a Table I index 1..13
  double orientation_weight = 0.0;  //!< [m/rad]; 0: the nominal mean r_p
};

struct BacklashGoal {
  double phi = 0.0;           //!< [rad]
  double resolution = 0.002;  //!< [m]
  std::optional<MotorParams> motor;  //!< overrides the robot file's
};

struct EvaluateInput {
  std::string measurements, source;
  std::string plan;  //!< motion spec JSON text; empty for pose rows
};

//! Bounds of the goals. The backlash grid's coarsest resolution is workspace's; its finest is coarser than the
//! local command's 0.1 mm, so one job's map (about 50 bytes of JSON per cell) stays a few MB.
inline constexpr double min_backlash_resolution = 5e-4;
inline constexpr double max_backlash_resolution = 0.1;
inline constexpr std::size_t max_source_name_length = 255;
//! A goal's JSON text at most [bytes]: Request.motion_spec's bound (wire::max_motion_spec_length).
inline constexpr std::size_t max_goal_length = 64 * 1024;
inline constexpr int max_motor_steps = 1 << 24;

//! Parse and check; nullopt when valid (then `out`, if given, holds the goal), else the reason, prefixed
//! with "job_start: " or "evaluate: ".
std::optional<std::string> parse_calibrate_goal(const std::string& text, CalibrateGoal* out = nullptr);
std::optional<std::string> parse_backlash_goal(const std::string& text, BacklashGoal* out = nullptr);
std::optional<std::string> parse_evaluate_input(const std::string& text, EvaluateInput* out = nullptr);

//! Client side: the JSON text of each (parse_* reads it back to an equal value).
std::string calibrate_goal_json(const CalibrateGoal& g);
std::string backlash_goal_json(const BacklashGoal& g);
std::string evaluate_input_json(const EvaluateInput& in);

}  // namespace contimo::wire
