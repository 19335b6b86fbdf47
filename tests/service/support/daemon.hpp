#pragma once
//! contimod for the end-to-end tests: the test's own DDS domain, the daemon's command line, clients on that
//! domain and waiting until the daemon answers. Needs CONTIMOD_PATH (tests/service/CMakeLists.txt defines it).
//!
//! The e2e tests are RUN_SERIAL (tests/service/CMakeLists.txt): each starts its own daemon and client
//! processes, so concurrent tests would skew one another's timings and the /dev/shm leftovers check
//! (ServiceE2E.SigtermShutsDown...) would see another test's segments.

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "contimo_client/client.hpp"
#include "processes.hpp"

#ifndef CONTIMOD_PATH
#error "support/daemon.hpp needs CONTIMOD_PATH (the contimod executable)"
#endif

namespace contimo::test_support {

//! A DDS domain of this test process, in [first, first + count): other test runs (other build folders, CI)
//! share the machine, and a fixed domain would let their daemons answer ours. ctest runs each test in its own
//! process, so the pid picks it; each e2e executable keeps to its own range.
inline int test_domain(int first, int count) { return first + static_cast<int>(getpid() % count); }

//! 10..159: test_e2e and test_hostile. Every test of both is RUN_SERIAL, so no two daemons of this build run at
//! once; the pid spreads other builds' runs over the range.
inline int core_domain() { return test_domain(10, 150); }
//! 160..229: the feature e2e tests (constrained, churn, wire compatibility), clear of core_domain()'s range.
inline int feature_domain() { return test_domain(160, 70); }
//! 1..9: domains on which no test ever starts a daemon, for the checks that need none there (unavailable,
//! timeout, 503). A test's own feature_domain() is not that: with ctest -j, another feature test process may
//! have the same pid remainder and a daemon on it.
inline int empty_domain() { return test_domain(1, 9); }

//! Client options on `domain`. The empty profile is the default one, the loopback-only profile
//! (contimo_wire/profile.hpp): every DDS participant in the tests uses it, as the daemons do (no --profile).
inline client::ClientOptions client_options(int domain) { return client::ClientOptions{domain, "", ""}; }

//! The ASan options of the children: Fast DDS 2.9.1 frees with the wrong size in delete_datareader (the test
//! processes turn that one check off in support/asan_options.cpp; the children get it from the environment).
constexpr const char* kChildAsanOptions = "new_delete_type_mismatch=0";

//! contimod's command line on `domain` (default, loopback-only profile), then `extra` flags. Sets ASAN_OPTIONS
//! for the children first unless the environment already has it.
inline std::vector<std::string> contimod_args(int domain, const std::string& log_level,
                                              std::vector<std::string> extra = {},
                                              const char* asan_options = kChildAsanOptions) {
  setenv("ASAN_OPTIONS", asan_options, 0);
  std::vector<std::string> a = {CONTIMOD_PATH, "--domain", std::to_string(domain), "--log-level", log_level};
  a.insert(a.end(), std::make_move_iterator(extra.begin()), std::make_move_iterator(extra.end()));
  return a;
}

//! Whether the daemon on `domain` answers a client within `timeout` (the client is gone afterwards).
inline bool service_answers(int domain, client::Millis timeout) {
  client::Client probe(client_options(domain));
  return probe.wait_for_service(timeout);
}

//! contimod on a test's domain, as a child Process (killed at the end of the test if it still runs).
class Daemon : public Process {
 public:
  //! contimod_args(domain, log_level, extra, asan_options).
  explicit Daemon(int domain, std::vector<std::string> extra = {}, const std::string& log_level = "warn",
                  const char* asan_options = kChildAsanOptions)
      : Process(contimod_args(domain, log_level, std::move(extra), asan_options)), domain_(domain) {}

  int domain() const { return domain_; }
  //! Whether it answers a fresh client within `timeout` (matched and a ping answered).
  bool answers(client::Millis timeout = client::Millis(10000)) const { return service_answers(domain_, timeout); }

  struct Exit {
    int status = -1;      //!< as Process::wait: -1 if it still ran after the timeout
    double after_ms = 0;  //!< from the SIGTERM to the exit (or the timeout)
  };
  //! SIGTERM (drain, leave DDS, exit 0), then its exit within `timeout`.
  Exit stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
    const auto t0 = std::chrono::steady_clock::now();
    signal(SIGTERM);
    Exit e;
    e.status = wait(timeout);
    e.after_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return e;
  }

 private:
  int domain_;
};

}  // namespace contimo::test_support
