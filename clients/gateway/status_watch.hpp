#pragma once
//! The daemons' status topic, read by one thread of its own: the latest sample of every daemon instance, when it
//! came, and a sequence number the event streams wait on (a page gets each new status once, at most a second
//! after the daemon published it).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "contimo_client/client.hpp"

namespace contimo::gateway {

class StatusWatch {
 public:
  using Clock = std::chrono::steady_clock;
  //! A daemon is fresh while its last status is younger than this (it publishes every second).
  static constexpr std::chrono::milliseconds kFresh{3000};

  explicit StatusWatch(client::Client& client);
  ~StatusWatch();
  StatusWatch(const StatusWatch&) = delete;
  StatusWatch& operator=(const StatusWatch&) = delete;

  //! The fresh daemons' latest status, by instance id.
  std::vector<client::ServiceStatus> fresh() const;
  //! Every instance seen (forgotten a minute after its last status) and whether it is fresh.
  std::vector<std::pair<std::string, bool>> seen() const;
  //! Whether some fresh daemon is not shutting down.
  bool ready() const;
  //! Seconds since the last status of any daemon; negative when none was ever seen.
  double last_status_age_s() const;
  //! The sequence number of the latest status (0: none yet).
  uint64_t sequence() const;
  //! Waits until the sequence passes `after` or `timeout` passes (or stop()); returns the sequence then.
  uint64_t wait_newer(uint64_t after, std::chrono::milliseconds timeout) const;
  //! Ends the thread and wakes every waiter.
  void stop();
  bool stopped() const { return stop_.load(); }

 private:
  void run();
  struct Entry {
    client::ServiceStatus status;
    Clock::time_point at;
  };
  client::Client& client_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, Entry> latest_;
  Clock::time_point last_at_{};
  uint64_t sequence_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace contimo::gateway
