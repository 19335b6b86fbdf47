// contimod: the contimo motion service daemon.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <pthread.h>
#include <thread>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "contimo/environment.hpp"
#include "contimo/exit_status.hpp"
#include "dds_log.hpp"
#include "dds_service.hpp"
#include "json_log.hpp"
#include "sd_notify.hpp"

namespace {

void setup_logging(const std::string& level, const std::string& format) {
  auto logger = spdlog::stderr_color_mt("contimod");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(level));
  if (format == "json")
    spdlog::set_formatter(contimo::service::make_json_formatter());
  else
    spdlog::set_pattern("%Y-%m-%d %H:%M:%S.%e %^%l%$ contimod[%P] %v");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"contimod: the contimo motion service (IK/FK for parallel continuum robots over DDS).\n"
               "Options may also come from a TOML/INI file given with --config (same names as the flags)."};
  app.set_config("--config", "", "Configuration file (TOML or INI; keys are the long option names)");
  contimo::service::DaemonConfig c;
  std::string log_level = "info", log_format = "text";
  double deadline_ms = 1000, idle_s = 300, test_delay_us = 0, job_ttl_s = 600, job_max_s = 1800;
  int stats_s = 10;
  app.add_option("--domain", c.domain, "DDS domain id (default: $CONTIMO_DOMAIN, else $ROS_DOMAIN_ID)")
      ->capture_default_str()->check(CLI::Range(0, 232))->envname(contimo::environment::domain_variable());
  app.add_option("--profile", c.profile,
                 "Fast DDS XML profile (default: the loopback profile; 'none': Fast DDS defaults)");
  app.add_option("--robot-dir", c.engine.robot_dir, "Directory of robot files (default: the shipped robots)");
  app.add_option("--workers", c.engine.workers, "Solver threads (0: one per core)")
      ->capture_default_str()->check(CLI::Range(0, 256));
  app.add_option("--queue", c.engine.queue_capacity, "Admission queue capacity; beyond it: overloaded")
      ->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--deadline-ms", deadline_ms, "Default deadline of a request without one [ms]")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--warm-cache", c.engine.warm_cache_capacity, "Warm-start cache entries (client, robot, model)")
      ->capture_default_str();
  app.add_option("--warm-cache-idle-s", idle_s, "Drop a warm-start entry idle this long [s]")->capture_default_str();
  app.add_option("--max-plan-samples", c.engine.max_plan_samples,
                 "plan: samples per request at most (a longer motion is refused; 5000 = 0.76 MB reply)")
      ->capture_default_str()->check(CLI::Range(1, 200000));
  app.add_option("--max-clients", c.max_clients,
                 "Clients served at once (one reply writer each); beyond, the least recently used makes room")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--client-queue", c.engine.client_queue,
                 "Requests of one client waiting at most (its share of --queue); beyond: overloaded, to it only")
      ->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--client-plans", c.engine.client_heavy,
                 "Plans of one client solved at once while other clients wait (alone, it may use every worker)")
      ->capture_default_str()->check(CLI::Range(1, 256));
  app.add_flag("--require-security", c.require_security,
               "Refuse to start unless the participant has the DDS Security plugins (implied by a secure profile)");
  app.add_option("--instance-id", c.instance_id,
                 "Name on the status topic and of this daemon's request partition (default: host-pid)");
  app.add_option("--unaddressed", c.unaddressed,
                 "Also take requests that name no instance (yes/no); with several daemons, at most one: yes")
      ->capture_default_str();
  app.add_flag("--ros2", c.ros2,
               "Also publish the status as ROS 2 topic /contimo/status (DDS: rt/contimo/status) and serve ik as "
               "ROS 2 service /contimo/ik (rq/contimo/ikRequest, rr/contimo/ikReply), types of the shipped "
               "contimo/msg and contimo/srv interfaces, replies correlated as rmw_fastrtps does");
  app.add_option("--stats-s", stats_s, "Log a stats line every N seconds (0: never)")->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->capture_default_str()->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("--log-format", log_format, "text or json")->capture_default_str()
      ->check(CLI::IsMember({"text", "json"}));
  app.add_option("--ipopt-workers", c.engine.ipopt_workers,
                 "Constrained-IK worker processes (Ipopt, one solve each at a time; 0: constrained IK refused)")
      ->capture_default_str()->check(CLI::Range(0, 64));
  app.add_option("--ipopt-worker", c.engine.ipopt_worker_path,
                 "The contimo-ipopt-worker executable (default: $CONTIMO_IPOPT_WORKER, else beside contimod)");
  app.add_option("--constrained-queue", c.engine.constrained_queue_capacity,
                 "Constrained requests waiting for a worker; beyond it: overloaded")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--max-jobs", c.engine.jobs.max_running, "Jobs (workspace, calibrate, backlash, design) running at once; more: overloaded")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--job-threads", c.engine.jobs.threads, "Threads per job: a workspace job's grid rows, a design job's designs")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--job-max-s", job_max_s, "A job running longer than this fails [s]")
      ->capture_default_str()->check(CLI::Range(1.0, 86400.0));
  app.add_option("--job-ttl-s", job_ttl_s, "Keep a finished job's result this long [s]")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--jobs-kept", c.engine.jobs.max_kept, "Finished job results kept at most")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--job-max-cells", c.engine.jobs.max_cells, "Largest workspace grid of one job [cells]")
      ->capture_default_str();
  app.add_flag("--allow-fault-injection", c.engine.allow_fault_injection,
               "Tests only: let constrained requests crash, hang or kill an Ipopt worker")
      ->group("");  // hidden
  app.add_option("--test-solve-delay-us", test_delay_us, "Tests only: sleep this long in every solve")
      ->group("");  // hidden
  app.set_version_flag("--version", "contimod " CONTIMO_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return contimo::exit_status::of_parse(app, e);  // 0 for --help and --version, else 2
  }

  setup_logging(log_level, log_format);
  contimo::service::route_fastdds_log_to_spdlog();  // before the profile is loaded: its parser logs too
  c.engine.default_deadline = std::chrono::microseconds(static_cast<int64_t>(deadline_ms * 1000.0));
  c.engine.warm_cache_idle = std::chrono::milliseconds(static_cast<int64_t>(idle_s * 1000.0));
  c.engine.test_solve_delay = std::chrono::microseconds(static_cast<int64_t>(test_delay_us));
  c.stats_log_period = std::chrono::seconds(stats_s);
  c.engine.jobs.ttl = std::chrono::milliseconds(static_cast<int64_t>(job_ttl_s * 1000.0));
  c.engine.jobs.max_duration = std::chrono::milliseconds(static_cast<int64_t>(job_max_s * 1000.0));

  // Signals are taken synchronously by this thread; every other thread (DDS, workers) inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);  // reload the robot directory
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  c.engine.client_queue = std::min(c.engine.client_queue, c.engine.queue_capacity);
  std::unique_ptr<contimo::service::DdsService> service;
  try {
    service = std::make_unique<contimo::service::DdsService>(c);
    service->start();
  } catch (const std::exception& e) {
    contimo::service::finish_fastdds_log();  // the parser's reasons first
    spdlog::critical("cannot start: {}", e.what());
    return contimo::exit_status::robot;  // the robot directory (or the profile) could not be loaded
  }
  std::string robots;
  for (const auto& r : service->engine().robots()) robots += (robots.empty() ? "" : ",") + r;
  spdlog::info("started: instance={} version={} domain={} profile={} robots=[{}] workers={} queue={} "
               "deadline={}ms warm_cache={} ipopt_workers={}{} max_jobs={}{}",
               service->instance_id(), CONTIMO_VERSION, c.domain, service->profile(),
               robots, service->engine().workers(), c.engine.queue_capacity, deadline_ms,
               c.engine.warm_cache_capacity, service->engine().ipopt_workers(),
               c.engine.allow_fault_injection ? " (FAULT INJECTION ON)" : "", c.engine.jobs.max_running,
               c.ros2 ? " ros2=on" : "");
  std::cout << "contimod ready" << std::endl;  // one line for scripts that wait for start-up
  contimo::service::notify_service_manager("READY=1");  // the same moment for systemd (Type=notify)

  int sig = 0;
  for (;;) {
    sigwait(&signals, &sig);
    if (sig != SIGHUP) break;
    contimo::service::notify_service_manager("RELOADING=1");
    // On this thread, off the request path: requests keep being admitted (under the old set until the swap).
    const auto t0 = std::chrono::steady_clock::now();
    const auto reload = service->engine().reload_robots();
    std::string names;
    for (const auto& r : reload.robots) names += (names.empty() ? "" : ",") + r;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (reload.ok)
      spdlog::info("SIGHUP: robots reloaded in {:.1f} ms: robots=[{}] (reload {}){}{}", ms, names,
                   service->engine().robot_reloads(), reload.message.empty() ? "" : "; ", reload.message);
    else
      spdlog::error("SIGHUP: robot reload failed, still serving the previous robots=[{}]: {} (failed reloads: {})",
                    names, reload.message, service->engine().robot_reload_failures());
    contimo::service::notify_service_manager("READY=1");
  }
  contimo::service::notify_service_manager("STOPPING=1");
  spdlog::info("{}: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
  // SIGTERM always ends the process within 2 s. Fast DDS 2.9.1 can hang in its teardown (a reader that never
  // acknowledges: StatefulWriter::check_acked_status against delete_datareader); what is left then is only
  // entity deletion, which the process exit does as well.
  std::thread([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1900));
    spdlog::error("the DDS teardown did not finish within 1.9 s: exiting without it");
    spdlog::default_logger()->flush();
    std::_Exit(3);
  }).detach();
  const auto t0 = std::chrono::steady_clock::now();
  service->stop();
  service.reset();
  contimo::service::finish_fastdds_log();
  spdlog::info("stopped in {:.0f} ms", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
