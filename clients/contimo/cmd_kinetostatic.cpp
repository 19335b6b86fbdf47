#include "cmd_kinetostatic.hpp"
#include "contimo/exit_status.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "contimo/kinetostatic.hpp"
#include "contimo/robot_registry.hpp"
#include "text_util.hpp"

namespace contimo::cli {
namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / 3.14159265358979323846;


RobotDescription find_robot(const KinetostaticRun& run) {
  if (!run.robot_file.empty()) {
    RobotDescription d = load_robot_file(run.robot_file);
    if (run.robot.empty() || run.robot == d.name) return d;
  }
  const RobotRegistry registry = RobotRegistry::load_directory(run.robot_dir.empty() ? default_robot_dir() : run.robot_dir);
  if (const RobotModel* m = registry.find(run.robot)) return m->description();
  std::string known;
  for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown robot '" + run.robot + "' (known: " + known + ")");
}

//! In process: one model per run (the CLI solves once).
class LocalKinetostatic final : public KinetostaticBackend {
 public:
  explicit LocalKinetostatic(const KinetostaticRun& run) : run_(run) {}
  RobotDescription describe(const std::string&) override { return find_robot(run_); }
  KinetostaticTimed ik(const RobotDescription& d, const KinetostaticIkRequest& r) override {
    const KinetostaticModel model(d);
    const auto t0 = std::chrono::steady_clock::now();
    KinetostaticResult s = model.ik(r);
    return {std::move(s), since(t0)};
  }
  KinetostaticTimed fk(const RobotDescription& d, const KinetostaticFkRequest& r) override {
    const KinetostaticModel model(d);
    const auto t0 = std::chrono::steady_clock::now();
    KinetostaticResult s = model.fk(r);
    return {std::move(s), since(t0)};
  }

 private:
  static double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  const KinetostaticRun& run_;
};

std::string to_json(const std::string& robot, const std::string& command, const Load& load,
                    const KinetostaticResult& s, double us) {
  json j;
  j["robot"] = robot;
  j["command"] = command;
  j["model"] = "kinetostatic";
  j["status"] = to_string(s.status);
  j["message"] = s.message;
  j["position"] = json_vec(s.pose);
  j["actuation"] = json_vec(s.actuation);
  j["bending_angle"] = json_vec(s.bending_angle);
  j["bending_plane"] = json_vec(s.bending_plane);
  j["jacobian"] = json_mat(s.jacobian);
  j["inverse_jacobian"] = json_mat(s.inverse_jacobian);
  j["compliance"] = json_mat(s.compliance);
  if (s.limit.kind != LimitKind::none)
    j["limit"] = {{"kind", to_string(s.limit.kind)}, {"chain", s.limit.chain + 1}, {"value", s.limit.value},
                  {"lower", s.limit.lower},          {"upper", s.limit.upper}};
  j["load"] = {{"force", json_vec(load.force)}, {"moment", json_vec(load.moment)}, {"gravity", load.gravity}};
  json tips = json::array(), reactions = json::array(), shapes = json::array();
  for (const TranslatorResult& t : s.translators) {
    tips.push_back({{"force", json_vec(t.tip_force)}, {"moment", json_vec(t.tip_moment)}});
    reactions.push_back(json_vec(t.base_moment));
    json shape = json::array();
    for (const Vec3& p : t.shape) shape.push_back(json_vec(p));
    shapes.push_back(shape);
  }
  j["tip_wrench"] = tips;
  j["reaction_moments"] = reactions;
  j["constraint_moment"] = json_vec(s.constraint_moment);
  if (!s.translators[0].shape.empty()) j["shapes"] = shapes;
  j["equilibrium_residual"] = {{"position", s.residual.position}, {"tangent", s.residual.tangent}, {"force", s.residual.force}};
  j["residual"] = s.residual.position;
  j["seed_source"] = to_string(s.seed_source);
  j["iterations"] = s.iterations;
  j["load_steps"] = s.load_steps;
  j["solve_time_us"] = us;
  return j.dump();
}


std::string to_text(const std::string& robot, const std::string& command, const KinetostaticResult& s, double us) {
  std::ostringstream o;
  o << robot << " " << command << " (kinetostatic): " << to_string(s.status) << "\n";
  if (!s.message.empty()) o << "  " << s.message << "\n";
  if (s.status == Status::invalid_request) return o.str();
  o << "  position        " << row(s.pose, "%10.6f") << "  m\n";
  o << "  actuation q     " << row(s.actuation, "%10.6f") << "  m\n";
  o << "  bending angle   " << row(s.bending_angle, "%10.4f", kDeg) << "  deg\n";
  o << "  bending plane   " << row(s.bending_plane, "%10.4f", kDeg) << "  deg\n";
  for (std::size_t i = 0; i < 3; ++i)
    o << "  tip force " << i + 1 << "     " << row(s.translators[i].tip_force, "%10.4f") << "  N\n";
  o << "  equilibrium     position " << fmt("%.2e", s.residual.position) << " m, tangent "
    << fmt("%.2e", s.residual.tangent) << " rad, force " << fmt("%.2e", s.residual.force) << " N\n";
  o << "  solver          " << s.iterations << " iterations, " << s.load_steps
    << (s.load_steps == 1 ? " load step" : " load steps") << ", seed " << to_string(s.seed_source) << ", " << fmt("%.1f", us) << " us\n";
  return o.str();
}

}  // namespace

Load KinetostaticCli::to_load() const {
  Load l;
  l.gravity = !no_gravity;
  if (!load.empty()) l.force = parse_triple("--load", load);
  if (!moment.empty()) l.moment = parse_triple("--moment", moment);
  if (!gravity_direction.empty()) l.gravity_direction = parse_triple("--gravity-direction", gravity_direction);
  return l;
}

void add_kinetostatic_options(CLI::App& c, KinetostaticCli& k, bool shapes) {
  c.add_option("--model", k.model, "cc (constant curvature, default) or kinetostatic (CDR under load)")
      ->check(CLI::IsMember({"cc", "kinetostatic"}));
  c.add_option("--load", k.load, "fx,fy,fz: external force on the platform [N] (kinetostatic)");
  c.add_option("--moment", k.moment, "mx,my,mz: external moment on the platform [N m] (kinetostatic)");
  c.add_option("--gravity-direction", k.gravity_direction, "gx,gy,gz: direction of gravity (kinetostatic; default: robot file)");
  c.add_flag("--no-gravity", k.no_gravity, "Leave out the robot's own weight (kinetostatic)");
  if (shapes) c.add_flag("--shapes", k.shapes, "Print each translator's sampled centreline (kinetostatic, JSON)");
}

int run_if_kinetostatic(const KinetostaticCli& k, const KinetostaticRun& run) {
  const std::string command = run.inverse ? "ik" : "fk";
  if (!k.wanted()) {
    if (!k.names_load() && !k.shapes) return -1;
    std::cerr << "contimo: --load, --moment, --gravity-direction, --no-gravity and --shapes need --model kinetostatic\n";
    return 2;
  }
  try {
    if (run.robot.empty() && run.robot_file.empty()) throw CLI::RequiredError("--robot");
    std::unique_ptr<KinetostaticBackend> backend;
    if (run.local) {
      backend = std::make_unique<LocalKinetostatic>(run);
    } else {
      if (!run.remote) {
        std::cerr << "contimo: the daemon client is not available in this build; run with --local\n";
        return 2;
      }
      if (!run.robot_file.empty()) throw CLI::ValidationError("--robot-file", "needs --local");
      backend = run.remote();
    }
    const Load load = k.to_load();
    const RobotDescription d = backend->describe(run.robot);
    if (d.type != RobotType::cdr) {  // the model's own invalid_request says why (the daemon's in the same words)
      KinetostaticIkRequest r;
      r.load = load;
      const KinetostaticResult s = backend->ik(d, r).result;
      std::cout << (run.json ? to_json(d.name, command, load, s, 0.0) + "\n" : to_text(d.name, command, s, 0.0));
      return 1;
    }
    if (run.point.empty())
      throw CLI::ValidationError(command, run.inverse ? "--model kinetostatic needs --position x,y,z"
                                                      : "--model kinetostatic needs --actuation q1,q2,q3");
    KinetostaticTimed t;
    if (run.inverse) {
      KinetostaticIkRequest r;
      r.target = parse_triple("--position", run.point);
      r.load = load;
      r.sample_shapes = k.shapes;
      t = backend->ik(d, r);
    } else {
      KinetostaticFkRequest r;
      r.actuation = parse_triple("--actuation", run.point);
      r.load = load;
      r.sample_shapes = k.shapes;
      t = backend->fk(d, r);
    }
    const KinetostaticResult& s = t.result;
    std::cout << (run.json ? to_json(d.name, command, load, s, t.solve_time_us) + "\n"
                           : to_text(d.name, command, s, t.solve_time_us));
    return s.status == Status::ok ? 0 : 1;
  } catch (const CLI::Error& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return exit_status::of(e);  // 4 when the daemon is unavailable
  }
}

}  // namespace contimo::cli
