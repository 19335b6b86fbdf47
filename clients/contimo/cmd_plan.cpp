#include "cmd_plan.hpp"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "contimo_cli/text_input.hpp"
#include "svg_plot.hpp"
#include "text_util.hpp"

namespace contimo::cli {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t n) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw CLI::ValidationError(option, "'" + item + "' is not a number");
    }
  }
  if (out.size() != n) throw CLI::ValidationError(option, "expects " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return out;
}

std::pair<Vec3, Vec3> two_poses(const std::string& option, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw CLI::ValidationError(option, "expects FROM:TO, each x,y,z (or x,y,phi)");
  const auto a = numbers(option, text.substr(0, colon), 3), b = numbers(option, text.substr(colon + 1), 3);
  return {Vec3(a[0], a[1], a[2]), Vec3(b[0], b[1], b[2])};
}

MotionSpec build_spec(const PlanOptions& o) {
  MotionSpec spec;
  if (!o.spec_file.empty()) {
    const std::string text = cli::read_text_input(o.spec_file);
    try {
      spec = parse_motion_spec(text);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(cli::input_name(o.spec_file) + ": " + e.what());
    }
  }
  for (const std::string& l : o.lines) {
    const auto [from, to] = two_poses("--line", l);
    spec.segments.push_back(line(from, to));
  }
  if (!o.circle.empty()) {
    const auto c = numbers("--circle", o.circle, 3);
    spec.segments.push_back(arc({c[0], c[1]}, c[2], 0.0, kTwoPi, o.third, o.third));
    if (o.linking.empty()) spec.linking = Linking::continuous;  // the planar paper's circle runs at constant speed
  }
  if (!o.pick_and_place.empty()) {
    const auto [pick, place] = two_poses("--pick-and-place", o.pick_and_place);
    for (const Segment& s : contimo::pick_and_place(pick, place, o.lift, o.dwell, o.dwell)) spec.segments.push_back(s);
  }
  if (spec.segments.empty()) throw CLI::ValidationError("plan", "give --spec FILE or at least one of --line, --circle, --pick-and-place");
  if (o.linking == "continuous") spec.linking = Linking::continuous;
  if (o.linking == "rest_to_rest") spec.linking = Linking::rest_to_rest;
  if (o.v_max) spec.v_max = *o.v_max;
  if (o.a_max) spec.a_max = *o.a_max;
  if (o.d_max) spec.d_max = *o.d_max;
  if (o.cycle) spec.cycle_time = *o.cycle;
  if (o.kinetostatic_load) {
    spec.model = MotionModel::kinetostatic;
    spec.load = *o.kinetostatic_load;
  }
  return spec;
}

void print_json(const std::string& robot, const Trajectory& t) { std::cout << trajectory_object(robot, t).dump() << std::endl; }

void print_csv(const Trajectory& t) {
  std::cout << "t,segment,s,v,a,pose0,pose1,pose2,q1,q2,q3,dq1,dq2,dq3,theta1,theta2,theta3,singularity\n";
  std::cout.precision(10);
  for (const auto& s : t.samples) {
    std::cout << s.t << "," << s.segment << "," << s.s << "," << s.v << "," << s.a;
    for (const Vec3* v : {&s.pose, &s.actuation, &s.actuation_velocity, &s.bending_angle})
      for (int i = 0; i < 3; ++i) std::cout << "," << (*v)(i);
    std::cout << "," << s.singularity << "\n";
  }
}

void print_text(const std::string& robot, const MotionSpec& spec, const Trajectory& t) {
  std::cout << robot << " plan: " << to_string(t.status) << "\n";
  if (!t.message.empty()) std::cout << "  " << t.message << "\n";
  std::cout << "  " << spec.segments.size() << (spec.segments.size() == 1 ? " segment, " : " segments, ")
            << (spec.linking == Linking::continuous ? "continuous" : "rest-to-rest") << ", length " << t.length
            << " m, duration " << t.duration << " s";
  if (t.status != Status::ok) {
    std::cout << "\n";
    return;
  }
  double vq = 0.0, sing = 1e300;
  for (const auto& s : t.samples) {
    vq = std::max(vq, s.actuation_velocity.cwiseAbs().maxCoeff());
    sing = std::min(sing, s.singularity);
  }
  std::cout << ", " << t.samples.size() << " samples every " << spec.cycle_time << " s\n"
            << "  peak actuator speed " << vq << " per s, smallest singularity measure " << sing << "\n";
}

}  // namespace

MotionSpec plan_spec(const PlanOptions& o) { return build_spec(o); }

CLI::App* add_plan_command(CLI::App& app, PlanOptions& o) {
  auto* plan = app.add_subcommand("plan", "Plan a checked trajectory (trapezoidal profiles, 20 ms samples)");
  plan->add_option("--spec", o.spec_file, "Motion spec file (JSON; format in the README; - reads standard input)");
  plan->add_option("--line", o.lines, "FROM:TO, each x,y,z (cdr, m) or x,y,phi (planar); repeat for a polyline");
  plan->add_option("--circle", o.circle, "cx,cy,r: a full circle [m] at --third");
  plan->add_option("--third", o.third, "Third coordinate of --circle: cdr z [m], planar phi [rad]")->capture_default_str();
  plan->add_option("--pick-and-place", o.pick_and_place, "PICK:PLACE, each x,y,z [m] (cdr; lifts along +z)");
  plan->add_option("--lift", o.lift, "Lift height of --pick-and-place [m]")->capture_default_str();
  plan->add_option("--dwell", o.dwell, "Dwell at pick and at place [s]")->capture_default_str();
  plan->add_option("--v-max", o.v_max, "Path speed limit [m/s] (spec default 0.05)");
  plan->add_option("--a-max", o.a_max, "Path acceleration limit [m/s^2] (spec default 0.2)");
  plan->add_option("--d-max", o.d_max, "Path deceleration limit [m/s^2] (default: --a-max)");
  plan->add_option("--cycle", o.cycle, "Sampling period [s] (default 0.020)");
  plan->add_option("--linking", o.linking, "rest_to_rest or continuous")->check(CLI::IsMember({"rest_to_rest", "continuous"}));
  plan->add_flag("--csv", o.csv, "Print the samples as CSV");
  plan->add_option("--plot", o.plot_file, "Write an SVG picture of the path, position, velocity and acceleration");
  plan->fallthrough();
  return plan;
}

int run_plan(Backend& backend, const std::string& robot, const PlanOptions& o, bool json) {
  const MotionSpec spec = build_spec(o);
  const Trajectory t = backend.plan(robot, spec);
  if (json) print_json(robot, t);
  else if (o.csv) print_csv(t);
  else print_text(robot, spec, t);
  if (!o.plot_file.empty()) {
    std::ofstream out(o.plot_file);
    if (!out) throw std::runtime_error(o.plot_file + ": cannot be written");
    out << trajectory_svg(robot + " trajectory", spec, t);
    if (!json && !o.csv) std::cout << "  plot written to " << o.plot_file << "\n";
  }
  return t.status == Status::ok ? 0 : 1;
}

}  // namespace contimo::cli
