#pragma once
//! Shared by test_hostile and test_churn: the daemon's status counters as the status topic shows them, waiting for
//! them (bounded), and running contimo_attacker / CLI commands with their output.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "contimo_client/client.hpp"
#include "processes.hpp"

namespace contimo::test_support {

//! The daemon's latest status sample seen by `c` (waits up to `timeout` for one).
inline std::optional<client::ServiceStatus> daemon_status(client::Client& c,
                                                                client::Millis timeout = client::Millis(3000)) {
  auto all = c.status(timeout);
  if (all.empty()) return std::nullopt;
  return all.front();
}

//! Waits (at most `timeout`) for a status sample that satisfies `pred` (the daemon publishes one a second); the
//! last sample seen either way.
inline std::optional<client::ServiceStatus> wait_status(
    client::Client& c, const std::function<bool(const client::ServiceStatus&)>& pred,
    std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::optional<client::ServiceStatus> last;
  while (std::chrono::steady_clock::now() < end) {
    if (auto st = daemon_status(c, client::Millis(1500))) {
      last = st;
      if (pred(*st)) return last;
    }
  }
  return last;
}

//! A file path of this test process under /tmp (removed first).
inline std::string temp_path(const std::string& name) {
  const std::string p = "/tmp/contimo-test-" + std::to_string(getpid()) + "-" + name;
  std::remove(p.c_str());
  return p;
}

//! Waits (bounded, 5 ms steps) until `path` exists.
inline bool wait_file(const std::string& path, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (access(path.c_str(), F_OK) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

//! The integer after "key=" in `text` (-1 if absent).
inline long long field(const std::string& text, const std::string& key) {
  const auto at = text.find(key + "=");
  if (at == std::string::npos) return -1;
  return std::stoll(text.substr(at + key.size() + 1));
}

//! The count of `status` in a "statuses=a:1,b:2" list after `key` (0 if absent).
inline long long status_count(const std::string& text, const std::string& status) {
  const auto at = text.find("statuses=");
  if (at == std::string::npos) return 0;
  const std::string list = text.substr(at + 9, text.find_first_of(" \n", at) - at - 9);
  const std::string needle = status + ":";
  for (std::size_t p = 0; p < list.size();) {
    if (list.compare(p, needle.size(), needle) == 0) return std::stoll(list.substr(p + needle.size()));
    p = list.find(',', p);
    if (p == std::string::npos) break;
    ++p;
  }
  return 0;
}

//! VmRSS of a process [kB] (0 if unreadable).
inline long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

}  // namespace contimo::test_support
