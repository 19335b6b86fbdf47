#pragma once
//! What the daemon publishes on its status topic every second (Client::status), as contimo types: counters,
//! queue, workers and latency, field for field the IDL's ServiceStatus (idl/contimo.idl says what each means).
//! Times in seconds (`_s`) or microseconds (`_us`, as the daemon measures them).

#include <cstdint>
#include <string>
#include <vector>

#include "contimo_wire/code.hpp"

namespace contimo::client {

//! Replies sent for one operation with one status, since the daemon started.
struct OpCount {
  std::string op;  //!< "ik", "fk", "ping", ... (wire::to_string of the operation)
  wire::Code status = wire::Code::ok;
  uint64_t count = 0;
};

//! The daemon-side time from receipt to reply of one operation, over a recent window.
struct OpLatency {
  std::string op;
  uint64_t samples = 0;  //!< in the window
  double p50_us = 0.0;
  double p90_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

struct ServiceStatus {
  std::string instance_id;  //!< one per daemon process
  std::string version;
  double uptime_s = 0.0;
  std::vector<std::string> robots;
  int32_t workers = 0;
  int32_t queue_capacity = 0;
  int32_t queue_depth = 0;
  int32_t in_flight = 0;
  uint64_t received = 0;
  std::vector<OpCount> counts;
  std::vector<OpLatency> latency;
  bool shutting_down = false;
  int32_t ipopt_workers = 0;    //!< constrained IK worker processes
  uint64_t ipopt_restarts = 0;  //!< workers replaced (crash, hang, exit, bad reply) since start
  int32_t jobs_running = 0;
  int32_t jobs_kept = 0;        //!< finished jobs whose results are kept for collection
  uint64_t warm_cache = 0;      //!< warm-start entries held
  int32_t clients = 0;          //!< clients with a reply route
  uint64_t unroutable = 0;      //!< replies without a route (client gone or not matched yet)
  uint64_t refused_clients = 0;  //!< reply readers that got no route (per-participant limit)
  uint64_t evicted_clients = 0;  //!< routes closed to make room (least recently used)
  uint64_t spoofed = 0;          //!< replies not sent: the request claimed another participant's client id
  uint64_t withheld = 0;         //!< replies not sent: another participant reads the client's reply topic
  uint64_t malformed = 0;        //!< samples that failed to deserialise (dropped)
  uint64_t oversized = 0;        //!< samples over their byte limit (dropped undecoded)
  uint64_t jobs_orphaned = 0;    //!< jobs cancelled because their client left
};

}  // namespace contimo::client
