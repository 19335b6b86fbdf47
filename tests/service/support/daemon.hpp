#pragma once
//! contimod for the end-to-end tests: the test's own DDS domain, the daemon's command line, clients on that
//! domain and waiting until the daemon answers. Needs CONTIMOD_PATH (tests/service/CMakeLists.txt defines it).
//!
//! The e2e tests are RUN_SERIAL (tests/service/CMakeLists.txt): each starts its own daemon and client
//! processes, so concurrent tests would skew one another's timings and the /dev/shm leftovers check
//! (ServiceE2E.SigtermShutsDown...) would see another test's segments.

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

//! Client options on `domain`. The empty profile is the default one, the loopback-only profile
//! (contimo_wire/profile.hpp): every DDS participant in the tests uses it, as the daemons do (no --profile).
inline client::ClientOptions client_options(int domain) { return client::ClientOptions{domain, "", ""}; }

//! The ASan options of the children: Fast DDS 2.9.1 frees with the wrong size in delete_datareader (the test
//! processes turn that one check off in __asan_default_options; the children get it from the environment).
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

}  // namespace contimo::test_support
