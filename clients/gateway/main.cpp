// contimo-gateway: the HTTP face of contimod. A JSON API (the answers `contimo --json` prints), Prometheus
// metrics and a live page, for schedulers, dashboards and anything that speaks HTTP instead of DDS.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "contimo/environment.hpp"
#include "contimo/exit_status.hpp"
#include "gateway.hpp"

#ifndef CONTIMO_GATEWAY_WWW_DIR
#define CONTIMO_GATEWAY_WWW_DIR ""
#endif

namespace {

//! "HOST:PORT" (the port 0..65535; 0 picks a free one); throws CLI::ValidationError.
std::pair<std::string, int> host_port(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw CLI::ValidationError("--listen", "expects HOST:PORT, got '" + text + "'");
  const std::string port = text.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535)
    throw CLI::ValidationError("--listen", "the port must be a number in 0..65535, got '" + port + "'");
  return {text.substr(0, colon), static_cast<int>(p)};
}

//! The page's files: the source tree's www/ when this build's source is there, else the installed copy beside
//! the program (<prefix>/share/contimo/gateway/www), else none.
std::string default_www_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(CONTIMO_GATEWAY_WWW_DIR, ec)) return CONTIMO_GATEWAY_WWW_DIR;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = exe.parent_path().parent_path() / "share/contimo/gateway/www";
  return !ec && fs::is_directory(installed, ec) ? installed.string() : std::string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"contimo-gateway: an HTTP JSON API, Prometheus metrics and a live page in front of contimod.\n"
               "Answers are the JSON `contimo --json` prints; the API is under /v1 (clients/gateway/README.md)."};
  contimo::gateway::GatewayOptions o;
  std::string listen = "127.0.0.1:8080";
  o.www_dir = default_www_dir();
  if (const char* t = std::getenv("CONTIMO_GATEWAY_TOKEN")) o.token = t;
  app.add_option("--listen", listen, "HOST:PORT to serve HTTP on (port 0: any free port, printed at start)")->capture_default_str();
  app.set_version_flag("--version", "contimo-gateway " CONTIMO_VERSION);
  app.add_option("--domain", o.domain, "DDS domain id of the daemon (default: $CONTIMO_DOMAIN, else $ROS_DOMAIN_ID)")
      ->capture_default_str()->check(CLI::Range(0, 232))->envname(contimo::environment::domain_variable());
  app.add_option("--profile", o.profile, "Fast DDS XML profile (default: the loopback profile)");
  app.add_option("--token", o.token,
                 "Bearer token that /v1 and /metrics require (default: $CONTIMO_GATEWAY_TOKEN; empty: none). "
                 "The environment keeps it out of the process list");
  app.add_option("--max-body", o.max_body, "Largest request body [bytes]; longer ones get 413")
      ->capture_default_str()->check(CLI::Range(std::size_t{64}, std::size_t{16} << 20));
  app.add_option("--timeout", o.timeout_s, "Seconds to wait for each daemon answer (then 503)")
      ->capture_default_str()->check(CLI::Range(0.01, 600.0));
  app.add_option("--www", o.www_dir, "Directory of the page's files (empty: no page)")->capture_default_str();
  app.add_option("--threads", o.threads, "HTTP worker threads; each open live page holds one")
      ->capture_default_str()->check(CLI::Range(4, 1024));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return contimo::exit_status::of_parse(app, e);  // 0 for --help and --version, else 2
  }

  // SIGTERM, SIGINT and SIGHUP are taken by one thread with sigwait (blocked everywhere else, before any thread
  // starts), which stops the server: every handler returns, DDS is left in order, and the exit status is 0.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&stop_signals, s);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a page closed mid-write is an error return, not the end of the process

  try {
    const auto [host, port] = host_port(listen);
    contimo::gateway::Gateway gateway(o);
    const int bound = gateway.bind(host, port);
    std::cout << nlohmann::json{{"event", "listening"}, {"host", host}, {"port", bound}, {"domain", o.domain},
                                {"token", !o.token.empty()}}.dump()
              << std::endl;
    std::thread signals([&gateway, stop_signals] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      if (sig != 0) gateway.stop();
    });
    const bool ok = gateway.serve();
    if (signals.joinable()) {
      pthread_kill(signals.native_handle(), SIGTERM);  // serve() ended by itself: release the signal thread
      signals.join();
    }
    std::cout << nlohmann::json{{"event", "stopped"}}.dump() << std::endl;
    return ok ? 0 : 1;
  } catch (const CLI::ValidationError& e) {
    std::cerr << "contimo-gateway: " << e.what() << "\n";
    return contimo::exit_status::usage;
  } catch (const std::exception& e) {
    // It could not start (the address taken, the profile): as contimod, status 3 (README, "Exit statuses").
    std::cerr << "contimo-gateway: " << e.what() << "\n";
    return contimo::exit_status::robot;
  }
}
