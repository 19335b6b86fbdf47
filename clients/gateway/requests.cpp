#include "requests.hpp"

#include <cmath>

namespace contimo::gateway {
namespace {

using nlohmann::json;

Vec3 triple(const json& body, const char* key) {
  const json& v = body.at(key);
  if (!v.is_array() || v.size() != 3) throw BadRequest(std::string(key) + ": expects an array of 3 numbers");
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) throw BadRequest(std::string(key) + "[" + std::to_string(i) + "]: not a number");
    out(i) = v[i].get<double>();
  }
  return out;
}

std::optional<Vec3> optional_triple(const json& body, const char* key) {
  if (!body.contains(key) || body.at(key).is_null()) return std::nullopt;
  return triple(body, key);
}

double number(const json& body, const char* key, double fallback) {
  if (!body.contains(key)) return fallback;
  if (!body.at(key).is_number()) throw BadRequest(std::string(key) + ": not a number");
  const double v = body.at(key).get<double>();
  if (!std::isfinite(v)) throw BadRequest(std::string(key) + ": not finite");
  return v;
}

//! Exactly one of `a` and `b` is in the body; returns which.
const char* one_of(const json& body, const char* a, const char* b, const char* what) {
  const bool has_a = body.contains(a), has_b = body.contains(b);
  if (has_a == has_b) throw BadRequest(std::string(what) + ": give exactly one of \"" + a + "\" and \"" + b + "\"");
  return has_a ? a : b;
}

//! A goal given as an object (or as its JSON text).
std::string goal_text(const json& body) {
  if (!body.contains("goal")) throw BadRequest("goal: missing");
  const json& g = body.at("goal");
  if (g.is_string()) return g.get<std::string>();
  if (!g.is_object()) throw BadRequest("goal: expects an object");
  return g.dump();
}

}  // namespace

json parse_body(const std::string& body) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::parse_error& e) {
    throw BadRequest(std::string("the body is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw BadRequest("the body must be a JSON object");
  return j;
}

std::string robot_of(const json& body) {
  if (!body.contains("robot") || !body.at("robot").is_string() || body.at("robot").get<std::string>().empty())
    throw BadRequest("robot: expects a robot name, e.g. \"cdr\" or \"planar\"");
  return body.at("robot").get<std::string>();
}

IkRequest ik_request(const json& body) {
  IkRequest r;
  r.target = triple(body, one_of(body, "position", "pose", "ik"));
  r.seed = optional_triple(body, "seed");
  return r;
}

FkRequest fk_request(const json& body) {
  FkRequest r;
  const char* key = one_of(body, "actuation", "curvature", "fk");
  r.kind = std::string(key) == "actuation" ? FkInput::actuation : FkInput::curvature;
  r.input = triple(body, key);
  r.seed = optional_triple(body, "seed");
  return r;
}

MotionSpec plan_spec(const json& body) {
  if (!body.contains("spec")) throw BadRequest("spec: missing (a motion spec, README \"Trajectories\")");
  const json& s = body.at("spec");
  if (!s.is_object() && !s.is_string()) throw BadRequest("spec: expects an object (or its JSON text)");
  try {
    return parse_motion_spec(s.is_string() ? s.get<std::string>() : s.dump());
  } catch (const std::invalid_argument& e) {
    throw BadRequest(std::string("spec: ") + e.what());
  }
}

JobStart job_start(const json& body, double default_resolution) {
  JobStart j;
  j.robot = robot_of(body);
  const std::string kind = body.value("kind", std::string("workspace"));
  if (kind == "workspace") {
    j.kind = JobStart::Kind::workspace;
    j.workspace.resolution = number(body, "resolution", default_resolution);
    j.workspace.phi = number(body, "phi", 0.0);
    if (body.contains("interference")) {
      if (!body.at("interference").is_boolean()) throw BadRequest("interference: expects true or false");
      j.workspace.interference = body.at("interference").get<bool>();
    }
    const double threads = number(body, "threads", 1.0);
    if (threads < 1 || threads > 64 || threads != std::floor(threads)) throw BadRequest("threads: expects 1..64");
    j.workspace.threads = static_cast<int>(threads);
  } else if (kind == "calibrate") {
    j.kind = JobStart::Kind::calibrate;
    if (auto e = wire::parse_calibrate_goal(goal_text(body), &j.calibrate)) throw BadRequest(*e);
  } else if (kind == "backlash") {
    j.kind = JobStart::Kind::backlash;
    if (auto e = wire::parse_backlash_goal(goal_text(body), &j.backlash)) throw BadRequest(*e);
  } else if (kind == "design") {
    j.kind = JobStart::Kind::design;
    if (auto e = wire::parse_design_goal(goal_text(body), &j.design)) throw BadRequest(*e);
  } else {
    throw BadRequest("kind: expects \"workspace\", \"calibrate\", \"backlash\" or \"design\", got \"" + kind + "\"");
  }
  return j;
}

const char* to_string(JobStart::Kind k) {
  switch (k) {
    case JobStart::Kind::workspace: return "workspace";
    case JobStart::Kind::calibrate: return "calibrate";
    case JobStart::Kind::backlash: return "backlash";
    case JobStart::Kind::design: return "design";
  }
  return "workspace";
}

}  // namespace contimo::gateway
