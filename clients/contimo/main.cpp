// contimo: the command-line tool. Solves in-process with --local, or asks the contimod daemon.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "contimo/environment.hpp"
#include "contimo/exit_status.hpp"
#include "backend.hpp"
#include "fast_exit.hpp"
#include "cmd_calibration.hpp"
#include "cmd_plan.hpp"
#include "cmd_constrained.hpp"
#include "cmd_design.hpp"
#include "cmd_workspace.hpp"
#include "contimo/backlash.hpp"
#include "format.hpp"
#include "text_util.hpp"
#ifdef CONTIMO_WITH_DDS
#include "calibration_dds.hpp"
#include "dds_backend.hpp"
#endif
#ifdef CONTIMO_WITH_KINETOSTATIC
#include "cmd_kinetostatic.hpp"
#ifdef CONTIMO_WITH_DDS
#include "kinetostatic_dds.hpp"
#endif
#endif

namespace {

using namespace contimo;

using cli::parse_triple;

struct Options {
  bool local = false, json = false;
  std::string robot, robot_file, robot_dir;
  std::string actuation, curvature, position, pose, seed;
};

void print(const Options& o, const std::string& command, const cli::Timed& r, cli::Backend& backend) {
  if (o.json) {
    // The backlash estimate (eq. 10) needs the robot file's motors: through the daemon they come with `describe`
    // (one more round trip, only for --json), so both ways print the same object.
    std::optional<Vec3> backlash;
    if (r.solution.status == Status::ok) {
      try {
        backlash = backlash_error(backend.describe(o.robot), r.solution);
      } catch (const std::exception& e) {  // the answer stands; only the estimate is missing
        std::cerr << "contimo: no backlash estimate: " << e.what() << '\n';
      }
    }
    std::cout << cli::solution_json(o.robot, command, r.solution, r.solve_time_us, backlash) << std::endl;
  }
  else
    std::cout << cli::solution_text(o.robot, command, r.solution, r.solve_time_us);
}

int run_demo(cli::Backend& backend) {
  struct Case {
    const char* robot;
    Vec3 target;
  };
  // CDR: a point of the CDR paper's circle C1; planar: a point of the planar paper's 50 mm circle at phi = 10 deg.
  const Case cases[] = {{"cdr", Vec3(0.075, 0.0, -0.175)}, {"planar", Vec3(0.05, 0.0, 0.17453292519943295)}};
  int failures = 0;
  for (const Case& c : cases) {
    std::cout << "== " << c.robot << ": inverse kinematics, then forward kinematics of its answer ==\n";
    IkRequest ik;
    ik.target = c.target;
    const cli::Timed a = backend.ik(c.robot, ik);
    std::cout << cli::solution_text(c.robot, "ik", a.solution, a.solve_time_us);
    FkRequest fk;
    fk.input = a.solution.actuation;
    const cli::Timed b = backend.fk(c.robot, fk);
    std::cout << cli::solution_text(c.robot, "fk", b.solution, b.solve_time_us);
    const double err = (b.solution.pose - c.target).norm();
    std::cout << "  round trip: FK(IK(target)) is " << err << " from the target\n\n";
    failures += a.solution.status != Status::ok || b.solution.status != Status::ok || !(err < 1e-9);
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"contimo: kinematics of parallel continuum robots (SI units: m, rad).\n"
               "Robots: 'cdr' (Continuum Delta Robot) and 'planar' (3-FbRR), or your own robot file."};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", "contimo " CONTIMO_VERSION);
  Options o;
  app.add_flag("--local", o.local, "Solve in this process instead of asking the contimod daemon");
  app.add_flag("--json", o.json, "Print one JSON object instead of lines for people");
  app.add_option("--robot", o.robot, "Robot name, e.g. cdr or planar");
  app.add_option("--robot-file", o.robot_file, "A robot description file (JSON) to use (--local)");
  app.add_option("--robot-dir", o.robot_dir, "Directory of robot files (--local; default: the shipped robots)");
#ifdef CONTIMO_WITH_DDS
  cli::DdsOptions dds;
  // CLI11's PositiveNumber and Range let NaN through (every comparison with it is false): check finiteness too.
  app.add_option("--timeout", dds.timeout_s, "Seconds to wait for the daemon (discovery and reply), 0.001..86400")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            const double t = std::strtod(v.c_str(), nullptr);
            return std::isfinite(t) && t >= 0.001 && t <= 86400.0 ? "" : "must be a number of seconds in 0.001..86400";
          },
          "SECONDS"));
  app.add_option("--domain", dds.domain, "DDS domain id of the daemon (default: $CONTIMO_DOMAIN, else $ROS_DOMAIN_ID)")
      ->capture_default_str()->check(CLI::Range(0, 232))->envname(environment::domain_variable());
  app.add_option("--profile", dds.profile, "Fast DDS XML profile (default: the loopback profile)");
  // Several daemons on one domain (service/README.md, "Several daemons as one service").
  app.add_option("--spread", dds.spread,
                 "Which daemon instance takes a call when several serve the domain: affinity (the same one for "
                 "this client), round-robin, least-queued, or unaddressed (the one started with --unaddressed yes)")
      ->capture_default_str()
      ->check(CLI::Validator([](std::string& v) { return cli::spread_error(v); }, "POLICY"));
  app.add_option("--instance", dds.instance,
                 "Ask only the daemon with this --instance-id (--spread is then ignored); status prints only it")
      ->check(CLI::Validator([](std::string& v) { return cli::instance_error(v); }, "ID"));
#endif

  auto* fk = app.add_subcommand("fk", "Forward kinematics: actuation -> pose");
  fk->add_option("--actuation", o.actuation, "a,b,c: CDR slider positions q [m]; planar tendon displacements [m]");
  fk->add_option("--curvature", o.curvature, "k1,k2,k3: planar segment curvatures [1/m]");
  fk->add_option("--seed", o.seed, "x,y,z (CDR, m) or x,y,phi (planar, m and rad): seed pose for the assembly mode");
  auto* ik = app.add_subcommand("ik", "Inverse kinematics: pose -> actuation");
  ik->add_option("--position", o.position, "x,y,z: CDR platform position [m]");
  ik->add_option("--pose", o.pose, "x,y,phi: planar platform pose [m, m, rad]");
  ik->add_option("--seed", o.seed, "a,b,c: seed actuation [m]; among several roots the nearest one is returned");
#ifdef CONTIMO_WITH_KINETOSTATIC
  cli::KinetostaticCli kin;  // --model, --load, --moment: the load-aware CDR model (cmd_kinetostatic.cpp)
  cli::add_kinetostatic_options(*ik, kin);
  cli::add_kinetostatic_options(*fk, kin);
#endif
  auto* describe = app.add_subcommand("describe", "Print the robot's parameters (SI units)");
  auto* demo = app.add_subcommand("demo", "Solve IK and FK for both shipped robots and print the results");
  for (CLI::App* sub : {fk, ik, describe, demo}) sub->fallthrough();
  cli::WorkspaceOptions workspace_options;  // workspace analysis (cmd_workspace.cpp)
  auto* workspace = cli::add_workspace_command(app, workspace_options);
  cli::DesignOptions design_options;  // design studies (cmd_design.cpp)
  auto* design = cli::add_design_command(app, design_options);
  cli::ConstrainedCliOptions constrained_options;  // ik --constrained (cmd_constrained.cpp)
  cli::add_constrained_option(*ik, constrained_options);
  cli::PlanOptions plan_options;  // plan: trajectories (cmd_plan.cpp)
  auto* plan = cli::add_plan_command(app, plan_options);
  cli::CalibrationCommands calibration;  // calibrate, calibrate-sample, evaluate, backlash (cmd_calibration.cpp)
  cli::add_calibration_commands(app, calibration);
#ifdef CONTIMO_WITH_KINETOSTATIC
  cli::add_kinetostatic_options(*plan, kin, /*shapes=*/false);  // plan under a constant payload
#endif
#ifdef CONTIMO_WITH_DDS
  auto* status = app.add_subcommand(
      "status", "Print every daemon instance's status (workers, queue, counts, latency); --json: one object, "
                "{\"instances\": [...]}");
  auto* ping = app.add_subcommand("ping", "Exit 0 when the daemon answers within --timeout (health check)");
  status->fallthrough();
  ping->fallthrough();
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return exit_status::of_parse(app, e);  // 0 for --help and --version, else 2
  }

#ifdef CONTIMO_WITH_KINETOSTATIC
  if (ik->parsed() || fk->parsed()) {
    cli::KinetostaticRun run{o.local, o.json, ik->parsed(), o.robot, o.robot_file, o.robot_dir,
                             ik->parsed() ? o.position : o.actuation, {}};
#ifdef CONTIMO_WITH_DDS
    run.remote = [&dds] { return cli::make_dds_kinetostatic_backend(dds); };
#endif
    if (const int rc = cli::run_if_kinetostatic(kin, run); rc >= 0) return rc;
  }
  if (plan->parsed()) {
    if (!kin.wanted() && kin.names_load()) {
      std::cerr << "contimo: --load, --moment, --gravity-direction and --no-gravity need --model kinetostatic\n";
      return 2;
    }
    try {
      if (kin.wanted()) {
        const Load l = kin.to_load();
        plan_options.kinetostatic_load = MotionLoad{l.gravity, l.gravity_direction, l.force, l.moment};
      }
    } catch (const CLI::Error& e) {
      std::cerr << "contimo: " << e.what() << "\n";
      return 2;
    }
  }
#endif

  if (calibration.parsed()) {
    // calibrate-sample always runs here (it only writes a file); the rest asks the daemon unless --local.
    cli::RobotChoice choice{o.robot, o.robot_file, o.robot_dir, o.json, o.local || calibration.sample->parsed(), {}};
#ifdef CONTIMO_WITH_DDS
    choice.remote = [&dds] { return cli::make_dds_calibration(dds); };
#endif
    return cli::run_calibration_command(calibration, choice);
  }

  std::unique_ptr<cli::Backend> backend;
  try {
#ifdef CONTIMO_WITH_DDS
    if (status->parsed()) return cli::run_status(dds, o.json);
    if (ping->parsed()) return cli::run_ping(dds, o.json);
    if (!o.local) {
      if (!o.robot_file.empty()) throw CLI::ValidationError("--robot-file", "needs --local");
      backend = cli::make_dds_backend(dds);
    } else {
      backend = cli::make_local_backend(o.robot_dir, o.robot_file);
    }
#else
    if (!o.local) {
      std::cerr << "contimo: the daemon client is not available in this build; run with --local\n";
      return 2;
    }
    backend = cli::make_local_backend(o.robot_dir, o.robot_file);
#endif
  } catch (const std::exception& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return exit_status::of(e);  // 4 when the daemon is unavailable
  }

  try {
    if (demo->parsed()) return run_demo(*backend);
    if (workspace->parsed()) return cli::run_workspace(*backend, o.robot, workspace_options, o.json, o.local);
    if (design->parsed()) return cli::run_design(*backend, o.robot, design_options, o.json, o.local);
    if (plan->parsed()) {
      if (o.robot.empty()) throw CLI::RequiredError("--robot");
      return cli::run_plan(*backend, o.robot, plan_options, o.json);
    }
    if (o.robot.empty() && o.robot_file.empty()) throw CLI::RequiredError("--robot");
    if (describe->parsed()) {
      const RobotDescription d = backend->describe(o.robot);
      if (o.robot.empty()) o.robot = d.name;
      std::cout << (o.json ? describe_json(d, -1) + "\n" : cli::description_text(d));
      return 0;
    }
    if (o.robot.empty()) o.robot = backend->describe(o.robot).name;
    std::optional<Vec3> seed;
    if (!o.seed.empty()) seed = parse_triple("--seed", o.seed);
    cli::Timed r;
    std::string command;
    if (fk->parsed()) {
      command = "fk";
      if (o.actuation.empty() == o.curvature.empty())
        throw CLI::ValidationError("fk", "give exactly one of --actuation and --curvature");
      FkRequest req;
      req.kind = o.curvature.empty() ? FkInput::actuation : FkInput::curvature;
      req.input = o.curvature.empty() ? parse_triple("--actuation", o.actuation) : parse_triple("--curvature", o.curvature);
      req.seed = seed;
      r = backend->fk(o.robot, req);
    } else {
      command = "ik";
      if (o.position.empty() == o.pose.empty())
        throw CLI::ValidationError("ik", "give exactly one of --position (cdr) and --pose (planar)");
      IkRequest req;
      req.target = o.position.empty() ? parse_triple("--pose", o.pose) : parse_triple("--position", o.position);
      req.seed = seed;
      if (constrained_options.enabled())
        return cli::run_constrained_ik(*backend, o.robot, req, constrained_options, o.json, o.local);
      r = backend->ik(o.robot, req);
    }
    print(o, command, r, *backend);
    return r.solution.status == Status::ok ? 0 : 1;
  } catch (const CLI::Error& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "contimo: " << e.what() << "\n";
    return exit_status::of(e);  // 4 when the daemon is unavailable
  }
}

// run() has destroyed every DDS entity of this process when it returns.
int main(int argc, char** argv) { contimo::cli::fast_exit(run(argc, argv)); }
