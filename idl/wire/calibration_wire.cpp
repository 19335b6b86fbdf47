// The calibrate/backlash goals and the evaluate input as JSON in Request.motion_spec (calibration_wire.hpp).
// Every number is checked for type, finiteness and range here, before the daemon allocates anything for it:
// a peer's JSON must not reach the solver with a NaN, a 10^9-cell grid or a 2^31 step count.
#include "contimo_wire/calibration_wire.hpp"
#include "contimo_wire/calibration_validate.hpp"
#include "contimo_wire/design_wire.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "contimo_wire/wire.hpp"
#include "json_fields.hpp"

namespace contimo::wire {
static_assert(max_goal_length == max_motion_spec_length, "a goal is a motion_spec");
namespace {

using nlohmann::json;
using namespace json_fields;

// The CSV rides in the motion spec: "measurements" and "source" as calibrate and evaluate share them.
std::optional<std::string> data_keys(const json& j, const char* what, std::string& csv, std::string& source) {
  if (auto e = text(j, "measurements", what, true, max_motion_spec_length, csv)) return e;
  if (auto e = text(j, "source", what, false, max_source_name_length, source)) return e;
  if (source.empty()) source = "measurements";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> parse_calibrate_goal(const std::string& s, CalibrateGoal* out) {
  const char* what = "job_start (calibrate)";
  std::string error;
  auto j = object_of(s, what, error);
  if (!j) return error;
  if (auto e = unknown_keys(*j, what, {"measurements", "source", "function", "orientation_weight"})) return e;
  CalibrateGoal g;
  if (auto e = data_keys(*j, what, g.measurements, g.source)) return e;
  double f = 0.0;
  if (auto e = number(*j, "function", what, 0.0, 13.0, f)) return e;
  if (f != std::floor(f)) return std::string(what) + ": 'function' must be 0 (auto) or an index 1..13";
  g.function = static_cast<int>(f);
  if (auto e = number(*j, "orientation_weight", what, 0.0, 1e3, g.orientation_weight)) return e;
  if (out) *out = std::move(g);
  return std::nullopt;
}

std::optional<std::string> parse_backlash_goal(const std::string& s, BacklashGoal* out) {
  const char* what = "job_start (backlash)";
  std::string error;
  auto j = object_of(s, what, error);
  if (!j) return error;
  if (auto e = unknown_keys(*j, what, {"phi", "resolution", "motor"})) return e;
  BacklashGoal g;
  if (auto e = number(*j, "phi", what, -8.0, 8.0, g.phi)) return e;
  if (auto e = number(*j, "resolution", what, min_backlash_resolution, max_backlash_resolution, g.resolution)) return e;
  if (j->contains("motor")) {
    const json& m = j->at("motor");
    if (!m.is_object()) return std::string(what) + ": 'motor' must be an object";
    if (auto e = unknown_keys(m, what, {"steps_per_revolution", "min_detectable_steps"})) return e;
    MotorParams p;
    double n = 0.0;
    if (!m.contains("steps_per_revolution") || !m.contains("min_detectable_steps"))
      return std::string(what) + ": 'motor' needs steps_per_revolution and min_detectable_steps";
    if (auto e = number(m, "steps_per_revolution", what, 1.0, max_motor_steps, n)) return e;
    if (n != std::floor(n)) return std::string(what) + ": 'steps_per_revolution' must be an integer";
    p.steps_per_revolution = static_cast<int>(n);
    const json& steps = m.at("min_detectable_steps");
    if (!steps.is_array() || steps.size() != 3) return std::string(what) + ": 'min_detectable_steps' must be 3 integers";
    for (std::size_t i = 0; i < 3; ++i) {
      const json& v = steps[i];
      if (!v.is_number()) return std::string(what) + ": 'min_detectable_steps' must be 3 integers";
      const double x = v.get<double>();
      if (!std::isfinite(x) || x < 0 || x > max_motor_steps || x != std::floor(x))
        return std::string(what) + ": 'min_detectable_steps' must be integers in [0, " + std::to_string(max_motor_steps) + "]";
      p.min_detectable_steps[i] = static_cast<int>(x);
    }
    g.motor = p;
  }
  if (out) *out = std::move(g);
  return std::nullopt;
}

std::optional<std::string> parse_evaluate_input(const std::string& s, EvaluateInput* out) {
  const char* what = "evaluate";
  std::string error;
  auto j = object_of(s, what, error);
  if (!j) return error;
  if (auto e = unknown_keys(*j, what, {"measurements", "source", "plan"})) return e;
  EvaluateInput in;
  if (auto e = data_keys(*j, what, in.measurements, in.source)) return e;
  if (auto e = text(*j, "plan", what, false, max_motion_spec_length, in.plan)) return e;
  if (out) *out = std::move(in);
  return std::nullopt;
}

std::string calibrate_goal_json(const CalibrateGoal& g) {
  return json{{"measurements", g.measurements}, {"source", g.source}, {"function", g.function},
              {"orientation_weight", g.orientation_weight}}
      .dump();
}

std::string backlash_goal_json(const BacklashGoal& g) {
  json j = {{"phi", g.phi}, {"resolution", g.resolution}};
  if (g.motor)
    j["motor"] = {{"steps_per_revolution", g.motor->steps_per_revolution},
                  {"min_detectable_steps", g.motor->min_detectable_steps}};
  return j.dump();
}

std::string evaluate_input_json(const EvaluateInput& in) {
  json j = {{"measurements", in.measurements}, {"source", in.source}};
  if (!in.plan.empty()) j["plan"] = in.plan;
  return j.dump();
}

namespace {
std::optional<std::string> spec_size(const contimo_msgs::Request& r, const char* what) {
  if (r.motion_spec().empty()) return std::string(what) + ": the goal (JSON in motion_spec) is missing";
  if (r.motion_spec().size() > max_motion_spec_length)
    return std::string(what) + ": the goal is " + std::to_string(r.motion_spec().size()) + " bytes, more than " +
           std::to_string(max_motion_spec_length) + " (the measurements travel inline: use a smaller file, or --local)";
  return std::nullopt;
}
}  // namespace

std::optional<std::string> validate_json_goal(const contimo_msgs::Request& r) {
  const int32_t kind = r.job()[0].kind();
  if (auto e = spec_size(r, "job_start")) return e;
  if (kind == contimo_msgs::JOB_CALIBRATE) return parse_calibrate_goal(r.motion_spec());
  if (kind == contimo_msgs::JOB_DESIGN) return parse_design_goal(r.motion_spec());  // design_wire.cpp
  return parse_backlash_goal(r.motion_spec());
}

std::optional<std::string> validate_evaluate(const contimo_msgs::Request& r) {
  if (auto e = spec_size(r, "evaluate")) return e;
  return parse_evaluate_input(r.motion_spec());
}

}  // namespace contimo::wire
