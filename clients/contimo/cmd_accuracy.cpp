// `contimo evaluate` (ISO 9283 pose accuracy and repeatability, path accuracy) and `contimo backlash` (eq. 10).
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "backend.hpp"
#include "calib_svg.hpp"
#include "cmd_calibration.hpp"
#include "cmd_plan.hpp"
#include "contimo/backlash.hpp"
#include "contimo/calibration_report.hpp"
#include "contimo/evaluation.hpp"
#include "stop_signal.hpp"
#include "text_util.hpp"

namespace contimo::cli {
namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string mm(double v, double ref) { return fmt("%8.3f mm", v * 1e3) + fmt(" (%5.2f %%)", 100.0 * v / ref); }
std::string deg(double v) { return fmt("%8.3f deg", v * kDeg); }
double num(const json& j, const char* key) { return j.at(key).get<double>(); }

void print_stats(const json& s, double ref) {
  std::cout << "    position     mean " << mm(num(s, "position_mean"), ref) << "  max " << mm(num(s, "position_max"), ref) << "\n"
            << "                 sigma" << mm(num(s, "position_sigma"), ref) << "  RMS " << mm(num(s, "position_rms"), ref) << "\n"
            << "    orientation  mean " << deg(num(s, "orientation_mean")) << "           max " << deg(num(s, "orientation_max")) << "\n"
            << "                 sigma" << deg(num(s, "orientation_sigma")) << "           RMS " << deg(num(s, "orientation_rms")) << "\n";
}

// The evaluation in this process, as the daemon's evaluate request answers it (service/core/handlers/evaluate.cpp).
json evaluate_here(const CalibrationCommands& c, const RobotDescription& d, const std::string& text, double ref) {
  const std::string layout = evaluation_layout(text);
  if (layout == "pose") {
    const std::vector<PoseRow> rows = parse_pose_rows(text, c.measurements);
    std::vector<PoseError> pairs;
    for (const PoseRow& r : rows) pairs.push_back({r.commanded, r.measured});
    return {{"report", pose_evaluation_report(evaluate_poses(rows, ref))}, {"pairs", pairs_json(pairs)}};
  }
  if (layout == "path") {
    if (c.plan.empty()) throw CLI::ValidationError("--plan", "path rows (t,x,y,phi) need --plan SPEC, the motion they followed");
    PlanOptions po;
    po.spec_file = c.plan;
    const auto model = make_model(d);
    const Trajectory plan = plan_trajectory(*model, plan_spec(po));
    const PathEvaluation e = evaluate_path(parse_path_rows(text, c.measurements), plan, ref);
    return {{"report", path_evaluation_report(e, plan)}, {"pairs", pairs_json(e.pairs)}};
  }
  throw MeasurementError(c.measurements + ":1:1: the header has neither 'target' (pose rows: target,x_cmd,y_cmd,phi_cmd,x,y,phi) "
                         "nor 't' (path rows: t,x,y,phi)");
}

int print_evaluation(const CalibrationCommands& c, const RobotChoice& choice, const std::string& robot, const json& result) {
  const json& e = result.at("report");
  const double ref = num(e, "reference_length");
  const bool pose = e.at("layout") == "pose";
  if (!c.plot.empty())
    write_text(c.plot, error_vectors_svg(robot + (pose ? " pose accuracy (" : " path accuracy (") + c.measurements + ")",
                                         {{pose ? "commanded -> measured" : "planned -> measured", pairs_of(result.at("pairs"))}}));
  if (choice.json) {
    json j = {{"robot", robot}, {"command", "evaluate"}};
    j.update(e);
    std::cout << j.dump() << std::endl;
    return 0;
  }
  if (pose) {
    const json& iso = e.at("iso9283");
    const json& rep = e.at("repeatability");
    std::cout << robot << " evaluate: " << e.at("targets").get<int>() << " targets, " << e.at("measurements").get<int>()
              << " measured poses (" << c.measurements << "); percentages of l_C = " << ref * 1e3 << " mm\n"
              << "  ISO 9283 pose accuracy AP      worst " << mm(num(iso, "ap_position_max"), ref) << ", mean " << mm(num(iso, "ap_position_mean"), ref) << "\n"
              << "                                 worst " << deg(num(iso, "ap_orientation_max")) << ", mean " << deg(num(iso, "ap_orientation_mean")) << "\n"
              << "  ISO 9283 repeatability RP      worst " << mm(num(iso, "rp_position_max"), ref) << " (l + 3 S_l), "
              << deg(num(iso, "rp_orientation_max")) << " (3 S_phi)\n"
              << "  repeatability (2 sigma)        " << mm(num(rep, "position"), ref) << ", " << deg(num(rep, "orientation")) << "\n"
              << "  accuracy (measured - commanded, every pose)\n";
    print_stats(e.at("accuracy"), ref);
  } else {
    std::cout << robot << " evaluate: " << e.at("compared").get<int>() << " measured path poses against "
              << e.at("samples").get<int>() << " planned samples (" << c.plan << ", " << num(e, "duration") << " s)\n  path accuracy\n";
    print_stats(e.at("accuracy"), ref);
    if (e.at("after_plan_end").get<int>())
      std::cout << "  " << e.at("after_plan_end").get<int>() << " rows after the plan's end were compared with its last sample\n";
  }
  if (!c.plot.empty()) std::cout << "  plot written to " << c.plot << "\n";
  return 0;
}

std::string svg_beside(const std::string& csv) {
  const auto dot = csv.rfind('.'), slash = csv.rfind('/');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (ext ? csv.substr(0, dot) : csv) + ".svg";
}

}  // namespace

int run_evaluate(const CalibrationCommands& c, const RobotChoice& choice) {
  const std::string text = read_text_file(c.measurements);
  if (!choice.local) {
    const std::string robot = remote_robot(choice);
    if (c.plan.empty() && evaluation_layout(text) == "path")  // the usage error --local gives, before any round trip
      throw CLI::ValidationError("--plan", "path rows (t,x,y,phi) need --plan SPEC, the motion they followed");
    const std::string spec = c.plan.empty() ? "" : read_text_file(c.plan);
    return print_evaluation(c, choice, robot, choice.remote()->evaluate(robot, text, c.measurements, spec));
  }
  const RobotDescription d = chosen_robot(choice);
  if (d.type != RobotType::planar)
    throw CLI::ValidationError("evaluate", "pose and path rows are planar poses (x, y, phi); robot '" + d.name + "' is a CDR");
  const double ref = d.planar().mean(&PlanarChain::segment_length);
  return print_evaluation(c, choice, d.name, evaluate_here(c, d, text, ref));
}

int run_backlash(const CalibrationCommands& c, const RobotChoice& choice) {
  BacklashOptions o;
  o.phi = c.phi;
  o.resolution = c.resolution;
  if (c.steps_per_revolution || !c.min_steps.empty()) {
    if (!c.steps_per_revolution || c.min_steps.empty())
      throw CLI::ValidationError("backlash", "--steps-per-rev and --min-steps go together");
    const Vec3 n = parse_triple("--min-steps", c.min_steps);
    MotorParams m;
    m.steps_per_revolution = *c.steps_per_revolution;
    for (int i = 0; i < 3; ++i) m.min_detectable_steps[static_cast<std::size_t>(i)] = static_cast<int>(n(i));
    o.motor = m;
  }
  std::string robot;
  BacklashMap map;
  if (choice.local) {
    const RobotDescription d = chosen_robot(choice);
    robot = d.name;
    const auto model = make_model(d);
    std::atomic<bool>& stop = stop_requested();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      map = backlash_map(*model, o, [&](double f) {
        progress_line(f, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        return !stop.load();
      });
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("backlash", e.what());
    }
    if (stop.load()) map.cells.clear();
  } else {
    robot = remote_robot(choice);
    const json j = choice.remote()->backlash(robot, o, progress_line, &stop_requested());
    if (!j.is_null()) map = backlash_map_of(j);
  }
  if (stop_requested().load()) {
    std::cerr << "\ncontimo: backlash cancelled\n";
    return 130;
  }
  end_progress_line();
  write_text(c.out, backlash_csv(map));
  const std::string svg = svg_beside(c.out);
  write_text(svg, backlash_svg(robot + " backlash error (eq. 10)", map));
  const BacklashCell* worst = map.worst >= 0 ? &map.cells[static_cast<std::size_t>(map.worst)] : nullptr;
  if (choice.json) {
    json j = {{"robot", robot}, {"command", "backlash"}, {"out", c.out}, {"svg", svg}};
    j.update(backlash_summary(map));
    std::cout << j.dump() << std::endl;
    return 0;
  }
  std::cout << robot << " backlash: " << map.cells.size() << " reachable cells at phi = " << map.phi << " rad, every "
            << map.resolution * 1e3 << " mm\n  dq = 2 pi r_act n_S / n_spr = " << row(map.displacement * 1e6, "%.2f")
            << " um per chain\n";
  if (worst)
    std::cout << "  largest position error " << fmt("%.3f", worst->position * 1e3) << " mm at (" << fmt("%.1f", worst->x * 1e3)
              << ", " << fmt("%.1f", worst->y * 1e3) << ") mm\n";
  std::cout << "  map written to " << c.out << " and " << svg << "\n";
  return 0;
}

}  // namespace contimo::cli
