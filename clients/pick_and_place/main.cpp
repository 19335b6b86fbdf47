// contimo-pick-and-place: plans a list of pick-and-place jobs and prints the schedule.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "contimo/environment.hpp"
#include "contimo/exit_status.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_cli/text_input.hpp"
#include "scheduler.hpp"
#ifdef CONTIMO_WITH_DDS
#include "dds_planner.hpp"
#endif

int main(int argc, char** argv) {
  using namespace contimo;
  CLI::App app{"contimo-pick-and-place: plans pick-and-place jobs (several in flight) and prints the schedule:\n"
               "per-job start and duration, total cycle time, and every refused job with its reason. SI units."};
  std::string jobs_file = std::string(CONTIMO_PNP_EXAMPLE), robot_dir;
  std::size_t in_flight = 4;
  bool json = false, local = false, strict = false;
  int domain = 0;
  std::string profile;
  double timeout_s = 5.0;
  app.add_option("--jobs", jobs_file, "Job list (JSON; see clients/pick_and_place/README.md; - reads standard input)")->capture_default_str();
  app.add_option("--in-flight", in_flight, "Plans requested at once")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_flag("--local", local, "Plan in this process instead of asking the contimod daemon");
  app.add_option("--domain", domain, "DDS domain of the daemon (default: $CONTIMO_DOMAIN, else $ROS_DOMAIN_ID)")
      ->capture_default_str()->check(CLI::Range(0, 232))->envname(environment::domain_variable());
  app.add_option("--profile", profile, "Fast DDS XML profile (default: the loopback profile)");
  app.add_option("--timeout", timeout_s, "Seconds to wait for the daemon, and for each plan")->capture_default_str();
  app.add_option("--robot-dir", robot_dir, "Directory of robot files (default: the shipped robots)");
  app.add_flag("--json", json, "Print the schedule as one JSON object");
  app.add_flag("--strict", strict, "Exit 1 when any job is refused (default: only when all are)");
  app.set_version_flag("--version", "contimo-pick-and-place " CONTIMO_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return contimo::exit_status::of_parse(app, e);  // 0 for --help and --version, else 2
  }

  try {
    const std::string text = contimo::cli::read_text_input(jobs_file);
    pnp::JobList list;
    try {
      list = pnp::parse_jobs(text);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(contimo::cli::input_name(jobs_file) + ": " + e.what());
    }
    pnp::Schedule s;
    if (local) {
      const RobotRegistry robots = RobotRegistry::load_directory(robot_dir.empty() ? default_robot_dir() : robot_dir);
      const RobotModel* model = robots.find(list.robot);
      if (!model) throw std::runtime_error("unknown robot '" + list.robot + "'");
      // In process: each plan on its own thread (the solver is immutable and thread-safe; no Ipopt here).
      const pnp::PlanFn plan = [model](const std::string&, const MotionSpec& spec) {
        return std::async(std::launch::async, [model, spec] { return plan_trajectory(*model, spec); });
      };
      s = pnp::schedule(list, plan, in_flight);
    } else {
#ifdef CONTIMO_WITH_DDS
      if (!robot_dir.empty()) throw std::runtime_error("--robot-dir needs --local (the daemon has its own robots)");
      client::Client c(client::ClientOptions{domain, profile, ""});
      client::CallOptions call;
      call.timeout = client::Millis(static_cast<int64_t>(timeout_s * 1000.0));
      if (!c.wait_for_service(call.timeout)) {
        std::ostringstream m;
        m << "no contimod on domain " << domain << " within " << timeout_s << " s (start it, or plan in process with --local)";
        throw exit_status::ServiceUnavailable(m.str());
      }
      const client::Result d = c.describe(list.robot, call);  // an unknown robot fails once, not per job
      if (static_cast<int>(d.code) >= 100) throw exit_status::ServiceUnavailable("contimod: " + d.message);
      if (!d.ok()) throw std::runtime_error(d.message.rfind("describe: ", 0) == 0 ? d.message.substr(10) : d.message);
      s = pnp::schedule(list, pnp::dds_planner(c, call), in_flight);
#else
      std::cerr << "contimo-pick-and-place: built without the daemon client; run with --local\n";
      return 2;
#endif
    }
    std::cout << (json ? pnp::schedule_json(list, s) + "\n" : pnp::schedule_text(list, s));
    const bool failed = strict ? s.refused > 0 : s.refused == static_cast<int>(s.jobs.size());
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "contimo-pick-and-place: " << e.what() << "\n";
    return exit_status::of(e);  // 3, or 4 when the daemon is unavailable
  }
}
