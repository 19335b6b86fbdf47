#include "contimo_cli/json_output.hpp"

namespace contimo::cli {

using nlohmann::json;

json json_vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json json_mat(const Mat3& m) { return json::array({json_vec(m.row(0)), json_vec(m.row(1)), json_vec(m.row(2))}); }

json solution_object(const std::string& robot, const std::string& command, const Solution& s, double solve_time_us,
                     const std::optional<Vec3>& backlash) {
  json j;
  j["robot"] = robot;
  j["command"] = command;
  j["status"] = to_string(s.status);
  j["message"] = s.message;
  const bool cdr = s.robot == RobotType::cdr;
  j[cdr ? "position" : "pose"] = json_vec(s.pose);
  j["actuation"] = json_vec(s.actuation);
  j["bending_angle"] = json_vec(s.bending_angle);
  if (cdr) {
    j["bending_plane"] = json_vec(s.bending_plane);
  } else {
    j["curvature"] = json_vec(s.curvature);
    j["passive_angles"] = s.passive_angles;
  }
  j["jacobian"] = json_mat(s.jacobian);
  j["singularity"] = {{"inverse_condition_a", s.singularity.inverse_condition_a},
                      {"min_b", s.singularity.min_b},
                      {"det_a_sign", s.singularity.det_a_sign},
                      {"det_b_sign", s.singularity.det_b_sign},
                      {"near_singular", s.singularity.near_singular}};
  if (s.limit.kind != LimitKind::none)
    j["limit"] = {{"kind", to_string(s.limit.kind)}, {"chain", s.limit.chain + 1}, {"value", s.limit.value},
                  {"lower", s.limit.lower},          {"upper", s.limit.upper}};
  j["roots_per_chain"] = s.roots_per_chain;
  j["seed_source"] = to_string(s.seed_source);
  j["iterations"] = s.iterations;
  j["residual"] = s.residual;
  j["solve_time_us"] = solve_time_us;
  if (backlash) {
    j["backlash_error"] = backlash->head<2>().norm();
    j["backlash_error_pose"] = json_vec(*backlash);
  }
  return j;
}

std::string solution_json(const std::string& robot, const std::string& command, const Solution& s,
                          double solve_time_us, const std::optional<Vec3>& backlash) {
  return solution_object(robot, command, s, solve_time_us, backlash).dump();
}

json trajectory_object(const std::string& robot, const Trajectory& t) {
  json j;
  j["robot"] = robot;
  j["command"] = "plan";
  j["status"] = to_string(t.status);
  j["message"] = t.message;
  j["duration"] = t.duration;
  j["length"] = t.length;
  if (t.failure != CheckKind::none)
    j["failure"] = {{"kind", to_string(t.failure)}, {"sample", t.failed_sample}, {"time", t.failed_time},
                    {"pose", json_vec(t.failed_pose)}};
  json samples = json::array();
  for (const auto& s : t.samples)
    samples.push_back({{"t", s.t}, {"segment", s.segment}, {"s", s.s}, {"v", s.v}, {"a", s.a},
                       {"pose", json_vec(s.pose)}, {"actuation", json_vec(s.actuation)},
                       {"actuation_velocity", json_vec(s.actuation_velocity)},
                       {"bending_angle", json_vec(s.bending_angle)}, {"singularity", s.singularity}});
  j["samples"] = samples;
  return j;
}

json workspace_object(const std::string& robot, bool cdr, double resolution, const std::vector<WorkspaceResult>& results) {
  constexpr double kPaperVolumeMm3 = 9.47e7;  // CDR paper §2.2
  json report = {{"robot", robot}, {"command", "workspace"}, {"resolution_m", resolution}};
  if (results.empty()) return report;
  if (cdr) {
    json runs = json::array();
    for (const WorkspaceResult& r : results)
      runs.push_back({{"interference", r.interference}, {"cells", r.count}, {"volume_mm3", r.measure * 1e9},
                      {"ratio_to_seed", r.measure * 1e9 / kPaperVolumeMm3},
                      {"rejected_by_interference", r.rejected_by_interference}, {"elapsed_s", r.elapsed_s}});
    report["runs"] = runs;
    report["seed_volume_mm3"] = kPaperVolumeMm3;
  } else {
    const WorkspaceResult& w = results.front();
    report["phi_rad"] = w.phi;
    report["area_mm2"] = w.measure * 1e6;
    report["cells"] = w.count;
    report["boundary_points"] = w.boundary().size();
    report["elapsed_s"] = w.elapsed_s;
  }
  return report;
}

json design_object(const DesignStudyResult& r) {
  auto point = [&r](const DesignPoint& d) {
    json j = json::object();
    for (std::size_t k = 0; k < r.names.size() && k < d.values.size(); ++k) j[r.names[k]] = d.values[k];
    j[r.robot == RobotType::cdr ? "volume" : "area"] = d.measure;
    return j;
  };
  json designs = json::array();
  for (const DesignPoint& d : r.designs) designs.push_back(point(d));
  return {{"designs", std::move(designs)},
          {"optimum", r.optimum >= 0 ? point(r.designs[static_cast<std::size_t>(r.optimum)]) : json()}};
}

}  // namespace contimo::cli
