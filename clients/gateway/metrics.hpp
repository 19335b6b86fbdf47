#pragma once
//! The gateway's own counters (HTTP requests by operation and status code, latency histograms) and the
//! Prometheus text format of /metrics, which adds the daemons' status topic as gauges and counters labelled by
//! daemon instance.

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "contimo_client/service_status.hpp"

namespace contimo::gateway {

//! Upper bounds [s] of the latency histogram buckets (+Inf is implicit).
inline constexpr std::array<double, 15> kLatencyBuckets = {0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01,
                                                           0.025,  0.05,    0.1,    0.25,  0.5,    1.0,   2.5, 10.0};

class Metrics {
 public:
  //! One HTTP request: the API operation ("ik", "job_start", ...), the HTTP status sent, and its time [s].
  void record(const std::string& operation, int http_status, double seconds);
  //! One call to the daemon made for an HTTP request, [s]: the part of that request's time spent on DDS and in
  //! the daemon, so that the gateway's own share (the HTTP request's time less this) can be told apart.
  void record_daemon_call(const std::string& operation, double seconds);
  void stream_opened();
  void stream_closed();

  //! The whole /metrics page: the gateway's metrics, then those of every daemon in `daemons` (fresh ones only;
  //! `up` lists every instance seen with 1 for fresh, 0 for stale).
  std::string prometheus(const std::vector<client::ServiceStatus>& daemons,
                         const std::vector<std::pair<std::string, bool>>& up) const;
  //! Requests by operation (all codes summed) and by code, for the page's live view.
  nlohmann::json counts_json() const;

 private:
  struct Histogram {
    std::array<uint64_t, kLatencyBuckets.size()> buckets{};  // non-cumulative; rendered cumulative
    uint64_t count = 0;
    double sum = 0.0;
    void add(double seconds);
  };
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, uint64_t> requests_;
  std::map<std::string, Histogram> latency_;
  std::map<std::string, Histogram> daemon_calls_;
  int streams_ = 0;
  uint64_t streams_total_ = 0;
};

}  // namespace contimo::gateway
