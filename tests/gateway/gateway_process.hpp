#pragma once
//! contimo-gateway for the tests: a child process on a test's DDS domain, listening on a port it picks itself
//! (--listen 127.0.0.1:0), which the test reads from the gateway's first stdout line. Needs CONTIMO_GATEWAY_PATH.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/processes.hpp"

namespace contimo::test_support {

class Gateway {
 public:
  //! `env` (e.g. "CONTIMO_GATEWAY_TOKEN=secret") goes before the command; `extra` flags after it.
  Gateway(int domain, const std::string& tag, std::vector<std::string> extra = {}, const std::string& env = "")
      : out_("/tmp/contimo-gateway-test-" + std::to_string(getpid()) + "-" + tag + ".out") {
    std::remove(out_.c_str());
    std::string command = "exec " + (env.empty() ? "" : "env " + env + " ") + std::string(CONTIMO_GATEWAY_PATH) +
                          " --listen 127.0.0.1:0 --domain " + std::to_string(domain);
    for (const auto& e : extra) command += " " + e;
    command += " > " + out_;
    process_ = std::make_unique<Process>(std::vector<std::string>{"/bin/sh", "-c", command});
  }
  ~Gateway() { std::remove(out_.c_str()); }

  //! The port from the "listening" line, waiting up to `timeout`; 0 if it never came.
  int port(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    if (port_) return port_;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end && process_->running()) {
      std::ifstream in(out_);
      std::string line;
      if (std::getline(in, line) && !line.empty()) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_object() && j.value("event", "") == "listening") return port_ = j.value("port", 0);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  //! A keep-alive HTTP client of it.
  std::unique_ptr<httplib::Client> http() {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port());
    c->set_read_timeout(30, 0);
    c->set_keep_alive(true);
    c->set_tcp_nodelay(true);  // as HTTP clients do (curl, Python's): no Nagle wait between headers and body
    return c;
  }
  //! Until GET /readyz is 200 (a daemon's status seen) or `timeout`.
  bool ready(std::chrono::milliseconds timeout = std::chrono::milliseconds(15000)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    auto c = http();
    while (std::chrono::steady_clock::now() < end) {
      if (auto r = c->Get("/readyz"); r && r->status == 200) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
  Process& process() { return *process_; }
  std::string output() const {
    std::ifstream in(out_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  std::string out_;
  std::unique_ptr<Process> process_;
  int port_ = 0;
};

}  // namespace contimo::test_support
