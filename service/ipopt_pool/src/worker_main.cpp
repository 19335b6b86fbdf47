// contimo-ipopt-worker: one process, one Ipopt at a time. Reads length-prefixed JSON requests on stdin and
// writes one reply per request on stdout; exits at end of input. Started and supervised by IpoptPool.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "contimo/ipopt_process.hpp"
#include "contimo/robot_registry.hpp"
#include "protocol.hpp"

using namespace contimo;

int main(int argc, char** argv) {
  std::string robot_dir;
  bool allow_faults = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--robot-dir" && i + 1 < argc) robot_dir = argv[++i];
    else if (a == "--allow-fault-injection") allow_faults = true;
    else if (a == "--version") {
      std::cout << "contimo-ipopt-worker " CONTIMO_VERSION "\n";
      return 0;
    } else {
      std::cerr << "usage: contimo-ipopt-worker [--robot-dir DIR] [--allow-fault-injection]\n";
      return 2;
    }
  }
  contimo::constrained::configure_ipopt_process();  // Ipopt's timing clock, malloc thresholds: see the header
  // Keep the protocol channel private: anything a library prints to stdout must not corrupt the frames.
  const int in = ::dup(0), out = ::dup(1);
  ::dup2(2, 1);
  if (const int devnull = ::open("/dev/null", O_RDONLY); devnull >= 0) ::dup2(devnull, 0);
  RobotRegistry registry;
  try {
    registry = RobotRegistry::load_directory(robot_dir.empty() ? default_robot_dir() : robot_dir);
  } catch (const std::exception& e) {
    std::cerr << "contimo-ipopt-worker: " << e.what() << "\n";
    return 3;
  }
  std::map<std::string, std::unique_ptr<ConstrainedIk>> solvers;
  if (!pool::protocol::write_frame(out, pool::protocol::encode_ready())) return 4;
  std::string body;
  while (pool::protocol::read_frame(in, body, std::nullopt) == pool::protocol::Read::frame) {
    std::string robot, fault;
    ConstrainedIkResult result;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const ConstrainedIkRequest req = pool::protocol::decode_request(body, robot, fault);
      if (allow_faults && !fault.empty()) {
        if (fault == "crash") std::raise(SIGSEGV);
        if (fault == "hang") for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        if (fault == "exit0") ::_exit(0);
        if (fault == "garbage") {
          pool::protocol::write_frame(out, "{not json");
          continue;
        }
      }
      const RobotModel* m = registry.find(robot);
      if (!m) {
        result.solution.status = Status::invalid_request;
        result.solution.message = "unknown robot '" + robot + "'";
      } else {
        auto& s = solvers[robot];
        if (!s) s = std::make_unique<ConstrainedIk>(*m);
        result = s->solve(req);
      }
    } catch (const std::exception& e) {
      result = ConstrainedIkResult{};
      result.solution.status = Status::invalid_request;
      result.solution.message = std::string("malformed request: ") + e.what();
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (!pool::protocol::write_frame(out, pool::protocol::encode_result(result, us))) return 5;
  }
  return 0;
}
