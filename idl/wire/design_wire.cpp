// The design job's goal and result as JSON (design_wire.hpp). The goal is a peer's: every number is checked for
// type, finiteness and range, and the sweep's size is bounded before anything is allocated for it.
#include "contimo_wire/design_wire.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "json_fields.hpp"

namespace contimo::wire {
namespace {

using nlohmann::json;
using namespace json_fields;

constexpr const char* kWhat = "job_start (design)";

std::string refusal(const std::string& why) { return std::string(kWhat) + ": " + why; }

std::optional<std::string> flag(const json& j, const char* key, std::optional<bool>& out) {
  if (!j.contains(key)) return std::nullopt;
  if (!j.at(key).is_boolean()) return refusal(std::string("'") + key + "' must be true or false");
  out = j.at(key).get<bool>();
  return std::nullopt;
}

// One sweep, and how many values it has (checked before DesignSweep::values() would build them).
std::optional<std::string> sweep_of(const json& j, DesignSweep& s, double& count) {
  if (!j.is_object()) return refusal("each sweep must be an object {name, from, to, step}");
  if (auto e = unknown_keys(j, kWhat, {"name", "from", "to", "step"})) return e;
  if (auto e = text(j, "name", kWhat, true, 16, s.name)) return e;
  for (const char* key : {"from", "to", "step"})
    if (!j.contains(key)) return refusal("sweep '" + s.name + "' needs '" + key + "'");
  if (auto e = number(j, "from", kWhat, -100.0, 100.0, s.from)) return e;
  if (auto e = number(j, "to", kWhat, -100.0, 100.0, s.to)) return e;
  if (auto e = number(j, "step", kWhat, 0.0, 100.0, s.step)) return e;
  if (!(s.step > 0.0) || s.to < s.from) return refusal("sweep '" + s.name + "' needs from <= to and a positive step");
  count = std::floor((s.to - s.from) / s.step + 1e-9) + 1.0;
  return std::nullopt;
}

}  // namespace

std::optional<std::string> parse_design_goal(const std::string& text_in, DesignGoal* out) {
  std::string error;
  auto j = object_of(text_in, kWhat, error);
  if (!j) return error;
  if (auto e = unknown_keys(*j, kWhat, {"sweeps", "resolution", "phi", "interference", "structural", "box", "hold",
                                        "method", "alpha", "slice"}))
    return e;
  DesignGoal g;
  DesignStudyRequest& r = g.study;
  r.resolution = 0.0;  // absent: the robot's default, chosen by the job
  if (!j->contains("sweeps") || !j->at("sweeps").is_array() || j->at("sweeps").empty() || j->at("sweeps").size() > 2)
    return refusal("'sweeps' must be an array of one or two sweeps");
  double designs = 1.0;
  for (const json& s : j->at("sweeps")) {
    DesignSweep sweep;
    double count = 0.0;
    if (auto e = sweep_of(s, sweep, count)) return e;
    designs *= count;
    r.sweeps.push_back(sweep);
  }
  if (designs > static_cast<double>(max_designs))
    return refusal("the sweeps make more than " + std::to_string(max_designs) + " designs (use coarser steps)");
  if (j->contains("resolution") &&
      (!j->at("resolution").is_number() || j->at("resolution").get<double>() != 0.0))
    if (auto e = number(*j, "resolution", kWhat, min_design_resolution, max_design_resolution, r.resolution)) return e;
  if (auto e = number(*j, "phi", kWhat, -8.0, 8.0, r.phi)) return e;
  std::optional<bool> interference;
  if (auto e = flag(*j, "interference", interference)) return e;
  r.interference = interference.value_or(true);
  if (auto e = flag(*j, "structural", r.structural)) return e;
  if (auto e = flag(*j, "box", r.workspace_box)) return e;
  std::string hold = "tube", method = "grid";
  if (auto e = text(*j, "hold", kWhat, false, 16, hold)) return e;
  if (hold != "tube" && hold != "translator") return refusal("'hold' must be \"tube\" or \"translator\"");
  r.hold = hold == "tube" ? CdrHold::tube_length : CdrHold::translator_length;
  if (auto e = text(*j, "method", kWhat, false, 16, method)) return e;
  if (method != "grid" && method != "alpha") return refusal("'method' must be \"grid\" or \"alpha\"");
  g.alpha_shapes = method == "alpha";
  if (auto e = number(*j, "alpha", kWhat, 1e-4, 1.0, g.alpha)) return e;
  if (j->contains("slice")) {
    const json& s = j->at("slice");
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer() ||
        s[0].get<long long>() < 0 || s[1].get<long long>() < 1 ||
        s[1].get<long long>() > static_cast<long long>(max_slices) || s[0].get<long long>() >= s[1].get<long long>())
      return refusal("'slice' must be [index, count] with 0 <= index < count <= " + std::to_string(max_slices));
    r.slice_index = s[0].get<std::size_t>();
    r.slice_count = s[1].get<std::size_t>();
  }
  if (out) *out = std::move(g);
  return std::nullopt;
}

std::string design_goal_json(const DesignGoal& g) {
  const DesignStudyRequest& r = g.study;
  json j = {{"phi", r.phi},
            {"interference", r.interference},
            {"hold", r.hold == CdrHold::tube_length ? "tube" : "translator"},
            {"method", g.alpha_shapes ? "alpha" : "grid"},
            {"alpha", g.alpha},
            {"slice", {r.slice_index, r.slice_count}}};
  if (r.resolution != 0.0) j["resolution"] = r.resolution;
  if (r.structural) j["structural"] = *r.structural;
  if (r.workspace_box) j["box"] = *r.workspace_box;
  j["sweeps"] = json::array();
  for (const DesignSweep& s : r.sweeps) j["sweeps"].push_back({{"name", s.name}, {"from", s.from}, {"to", s.to}, {"step", s.step}});
  return j.dump();
}

std::string design_result_json(const DesignStudyResult& r) {
  json designs = json::array();
  for (const DesignPoint& d : r.designs) {
    json p = {{"index", d.index}, {"values", d.values}, {"measure", d.measure}, {"cells", d.cells},
              {"rejected_by_interference", d.rejected_by_interference}, {"status", static_cast<int>(d.status)},
              {"message", d.message}};
    if (!d.boundary.empty()) {
      json b = json::array();
      for (const Eigen::Vector2d& v : d.boundary) b.push_back({v.x(), v.y()});
      p["boundary"] = std::move(b);
    }
    designs.push_back(std::move(p));
  }
  // dump() with replacement: a solver message is ASCII, but a robot file's name need not be UTF-8.
  return json{{"robot", to_string(r.robot)}, {"names", r.names}, {"elapsed_s", r.elapsed_s}, {"designs", designs}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::optional<DesignStudyResult> design_result_of(const std::string& text_in, std::string& problem) {
  const json j = json::parse(text_in, nullptr, false);
  try {
    if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("not a JSON object");
    DesignStudyResult r;
    const std::string robot = j.at("robot").get<std::string>();
    if (robot != "cdr" && robot != "planar") throw std::invalid_argument("unknown robot type '" + robot + "'");
    r.robot = robot == "cdr" ? RobotType::cdr : RobotType::planar;
    r.names = j.at("names").get<std::vector<std::string>>();
    r.elapsed_s = j.at("elapsed_s").get<double>();
    for (const json& p : j.at("designs")) {
      DesignPoint d;
      d.index = p.at("index").get<std::size_t>();
      d.values = p.at("values").get<std::vector<double>>();
      if (d.values.size() != r.names.size()) throw std::invalid_argument("a design's values do not match the names");
      d.measure = p.at("measure").get<double>();
      d.cells = p.at("cells").get<std::size_t>();
      d.rejected_by_interference = p.at("rejected_by_interference").get<std::size_t>();
      const int status = p.at("status").get<int>();
      if (!is_solver_status(static_cast<Status>(status))) throw std::invalid_argument("a design's status is unknown");
      d.status = static_cast<Status>(status);
      d.message = p.at("message").get<std::string>();
      if (p.contains("boundary"))
        for (const json& b : p.at("boundary")) {
          if (!b.is_array() || b.size() != 2) throw std::invalid_argument("a boundary point is not [x, y]");
          d.boundary.emplace_back(b[0].get<double>(), b[1].get<double>());
        }
      r.designs.push_back(std::move(d));
    }
    r.optimum = design_optimum(r.designs);
    r.status = Status::ok;
    return r;
  } catch (const std::exception& e) {  // nlohmann's type and key errors, and ours
    problem = std::string("the design result is malformed: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace contimo::wire
