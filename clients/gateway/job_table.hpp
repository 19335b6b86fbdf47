#pragma once
//! The jobs this gateway started (the daemon keys jobs by the DDS participant that started them, so only this
//! gateway's own may be cancelled through it): kind, robot, and where each stands, from the daemon's feedback
//! replies (every 250 ms) and from every GET /v1/jobs/{id}. Bounded: the oldest finished entries go first.

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "contimo_client/client.hpp"

namespace contimo::gateway {

class JobTable {
 public:
  static constexpr std::size_t kMaxEntries = 64;

  struct Entry {
    uint64_t job_id = 0;
    std::string kind, robot;
    client::JobInfo info;
    bool cancel_requested = false;
    double resolution = 0.0;  //!< workspace jobs
    std::chrono::system_clock::time_point started;
    uint64_t order = 0;  //!< set by started(): ids are random, this orders the list
  };

  void started(const Entry& e);
  //! A feedback or result reply's JobInfo (ignored for jobs not in the table).
  void update(const client::JobInfo& info);
  void cancel_requested(uint64_t id);
  std::optional<Entry> find(uint64_t id) const;
  //! Every entry as JSON, newest first.
  nlohmann::json json() const;

  static nlohmann::json to_json(const Entry& e);

 private:
  mutable std::mutex mutex_;
  std::map<uint64_t, Entry> entries_;
  uint64_t next_order_ = 0;
};

}  // namespace contimo::gateway
