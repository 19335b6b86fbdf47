#pragma once
//! The HTTP API's request bodies (JSON) as the client library's requests. Every parser throws BadRequest with a
//! message naming the key at fault; the gateway answers it with 400. The keys follow the CLI's options:
//!
//!   POST /v1/ik    {"robot": "cdr", "position": [x, y, z]}  or  {"robot": "planar", "pose": [x, y, phi]},
//!                  optional "seed": [a, b, c] (an actuation)
//!   POST /v1/fk    {"robot": ..., "actuation": [a, b, c]}  or  "curvature": [k1, k2, k3] (planar),
//!                  optional "seed": [x, y, z|phi] (a pose)
//!   POST /v1/plan  {"robot": ..., "spec": {a motion spec, README "Trajectories"}} (an object, or its JSON text)
//!   POST /v1/jobs  {"kind": "workspace", "robot": ..., "resolution": m, "phi": rad, "interference": bool,
//!                   "threads": n}  |  {"kind": "calibrate" | "backlash", "robot": ..., "goal": {...}}
//!                  (the goals of contimo_wire/calibration_wire.hpp)

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "contimo/trajectory.hpp"
#include "contimo/types.hpp"
#include "contimo/workspace.hpp"
#include "contimo_wire/calibration_wire.hpp"
#include "contimo_wire/design_wire.hpp"

namespace contimo::gateway {

struct BadRequest : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

//! The body as a JSON object; BadRequest names the parser's complaint.
nlohmann::json parse_body(const std::string& body);
//! body["robot"]: a non-empty string.
std::string robot_of(const nlohmann::json& body);

IkRequest ik_request(const nlohmann::json& body);
FkRequest fk_request(const nlohmann::json& body);
//! The spec read as `contimo plan --spec` reads a file (parse_motion_spec; its messages).
MotionSpec plan_spec(const nlohmann::json& body);

struct JobStart {
  enum class Kind { workspace, calibrate, backlash, design } kind = Kind::workspace;
  std::string robot;
  WorkspaceRequest workspace;
  wire::CalibrateGoal calibrate;
  wire::BacklashGoal backlash;
  wire::DesignGoal design;  //!< one job: the whole study on one daemon (or the goal's slice)
};
//! `default_resolution(cdr)` gives the CLI's default grid when "resolution" is absent.
JobStart job_start(const nlohmann::json& body, double default_resolution);
const char* to_string(JobStart::Kind k);

}  // namespace contimo::gateway
