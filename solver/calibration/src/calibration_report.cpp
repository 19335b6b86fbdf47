// Results as JSON (calibration_report.hpp): one definition of the keys for the command line and the daemon.
#include "contimo/calibration_report.hpp"

#include <stdexcept>

namespace contimo {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json stats(const ErrorStats& s) {
  return {{"count", s.count},
          {"position_mean", s.position_mean},       {"position_max", s.position_max},
          {"position_sigma", s.position_sigma},     {"position_rms", s.position_rms},
          {"orientation_mean", s.orientation_mean}, {"orientation_max", s.orientation_max},
          {"orientation_sigma", s.orientation_sigma}, {"orientation_rms", s.orientation_rms}};
}

// The evaluation's figures also as % of l_C, as the planar paper's Table II gives them.
json stats_percent(const ErrorStats& s, double ref) {
  json j = stats(s);
  j["position_mean_percent"] = 100.0 * s.position_mean / ref;
  j["position_max_percent"] = 100.0 * s.position_max / ref;
  j["position_sigma_percent"] = 100.0 * s.position_sigma / ref;
  j["position_rms_percent"] = 100.0 * s.position_rms / ref;
  return j;
}

}  // namespace

json calibration_report(const CalibrationResult& r, const Measurements& data) {
  json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["measurements"] = data.source;
  j["sha256"] = data.sha256;
  int train = 0, test = 0;
  for (const PlanarRow& row : data.planar) (row.split == Split::train ? train : test) += 1;
  for (const CdrRow& row : data.cdr) (row.split == Split::train ? train : test) += 1;
  j["rows"] = {{"train", train}, {"test", test}};
  json fns = json::array();
  for (const FunctionFit& f : r.functions)
    fns.push_back({{"index", f.index}, {"formula", f.formula}, {"rms_test", f.rms_test}, {"rms_train", f.rms_train},
                   {"usable", f.usable}, {"note", f.note}, {"reciprocal_condition", f.reciprocal_condition},
                   {"iterations", f.iterations}, {"converged", f.converged}});
  j["functions"] = fns;
  j["selected_function"] = r.selected_function;
  json params = json::array();
  for (const ParameterEstimate& p : r.parameters)
    params.push_back({{"name", p.name}, {"value", p.value}, {"std_error", p.std_error}, {"nominal", p.nominal}});
  j["parameters"] = params;
  j["unidentifiable"] = r.unidentifiable;
  j["before"] = {{"train", stats(r.before_train)}, {"test", stats(r.before_test)}};
  j["after"] = {{"train", stats(r.after_train)}, {"test", stats(r.after_test)}};
  j["converged"] = r.converged;
  j["iterations"] = r.iterations;
  j["planar"] = r.robot == RobotType::planar;
  return j;
}

json pairs_json(const std::vector<PoseError>& pairs) {
  json a = json::array();
  for (const PoseError& p : pairs)
    a.push_back({p.measured.x(), p.measured.y(), p.measured.z(), p.predicted.x(), p.predicted.y(), p.predicted.z()});
  return a;
}

std::vector<PoseError> pairs_of(const json& j) {
  std::vector<PoseError> out;
  if (!j.is_array()) return out;
  for (const json& e : j) {
    if (!e.is_array() || e.size() != 6) continue;
    bool numbers = true;
    for (const json& x : e) numbers = numbers && x.is_number();
    if (!numbers) continue;
    PoseError p;
    p.measured = Vec3(e[0].get<double>(), e[1].get<double>(), e[2].get<double>());
    p.predicted = Vec3(e[3].get<double>(), e[4].get<double>(), e[5].get<double>());
    out.push_back(p);
  }
  return out;
}

json pose_evaluation_report(const PoseEvaluation& e) {
  const double ref = e.reference_length;
  json targets = json::array();
  for (const TargetFigures& t : e.targets)
    targets.push_back({{"target", t.target}, {"measurements", t.measurements}, {"ap_position", t.ap_position},
                       {"ap_orientation", t.ap_orientation}, {"rp_position", t.rp_position},
                       {"rp_orientation", t.rp_orientation}});
  return {{"layout", "pose"}, {"measurements", e.measurements}, {"targets", e.targets.size()},
          {"reference_length", ref},
          {"iso9283", {{"ap_position_max", e.ap_position_max}, {"ap_position_mean", e.ap_position_mean},
                       {"ap_orientation_max", e.ap_orientation_max}, {"ap_orientation_mean", e.ap_orientation_mean},
                       {"rp_position_max", e.rp_position_max}, {"rp_orientation_max", e.rp_orientation_max},
                       {"ap_position_max_percent", 100.0 * e.ap_position_max / ref},
                       {"rp_position_max_percent", 100.0 * e.rp_position_max / ref}, {"targets", targets}}},
          {"repeatability", {{"position", e.repeatability_position}, {"orientation", e.repeatability_orientation},
                             {"position_percent", 100.0 * e.repeatability_position / ref}}},
          {"accuracy", stats_percent(e.accuracy, ref)}};
}

json path_evaluation_report(const PathEvaluation& e, const Trajectory& plan) {
  return {{"layout", "path"}, {"reference_length", e.reference_length}, {"samples", plan.samples.size()},
          {"duration", plan.duration}, {"compared", e.pairs.size()}, {"after_plan_end", e.outside},
          {"accuracy", stats_percent(e.accuracy, e.reference_length)}};
}

json backlash_map_json(const BacklashMap& m) {
  json cells = json::array();
  for (const BacklashCell& c : m.cells)
    cells.push_back({c.x, c.y, c.error.x(), c.error.y(), c.error.z(), c.position, c.near_singular ? 1 : 0});
  return {{"phi", m.phi}, {"resolution", m.resolution}, {"displacement", vec(m.displacement)}, {"worst", m.worst},
          {"x0", m.x0}, {"y0", m.y0}, {"nx", m.nx}, {"ny", m.ny}, {"cells", cells}};
}

BacklashMap backlash_map_of(const json& j) {
  try {
    BacklashMap m;
    m.phi = j.at("phi").get<double>();
    m.resolution = j.at("resolution").get<double>();
    const auto d = j.at("displacement").get<std::vector<double>>();
    if (d.size() != 3) throw std::invalid_argument("displacement");
    m.displacement = Vec3(d[0], d[1], d[2]);
    m.worst = j.at("worst").get<int>();
    m.x0 = j.at("x0").get<double>();
    m.y0 = j.at("y0").get<double>();
    m.nx = j.at("nx").get<int>();
    m.ny = j.at("ny").get<int>();
    for (const json& c : j.at("cells")) {
      const auto v = c.get<std::vector<double>>();
      if (v.size() != 7) throw std::invalid_argument("a cell");
      BacklashCell cell;
      cell.x = v[0];
      cell.y = v[1];
      cell.error = Vec3(v[2], v[3], v[4]);
      cell.position = v[5];
      cell.near_singular = v[6] != 0.0;
      m.cells.push_back(cell);
    }
    if (m.worst < -1 || m.worst >= static_cast<int>(m.cells.size())) throw std::invalid_argument("worst");
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("a malformed backlash map: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("a malformed backlash map: ") + e.what());
  }
}

json backlash_summary(const BacklashMap& m) {
  json j = {{"phi", m.phi}, {"resolution", m.resolution}, {"cells", m.cells.size()}, {"displacement", vec(m.displacement)}};
  if (m.worst >= 0) {
    const BacklashCell& w = m.cells[static_cast<std::size_t>(m.worst)];
    j["max"] = {{"x", w.x}, {"y", w.y}, {"position_error", w.position}, {"error", vec(w.error)}};
  }
  return j;
}

}  // namespace contimo
