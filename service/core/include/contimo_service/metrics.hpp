#pragma once
//! Counters per operation and status, and latency percentiles over a recent window.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "contimo_wire/wire.hpp"

namespace contimo::service {

struct LatencySummary {
  uint64_t samples = 0;
  double p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;
};

//! Percentile (0..1) of a sorted vector by nearest rank; 0 when empty.
double percentile(const std::vector<double>& sorted, double p);

class Metrics {
 public:
  static constexpr std::size_t window = 4096;  //!< latency samples kept per operation

  void record(contimo_msgs::Operation op, int32_t code, double latency_us);
  void received() { received_.fetch_add(1, std::memory_order_relaxed); }

  uint64_t count(int op, int code_index) const {
    return counts_[static_cast<std::size_t>(op)][static_cast<std::size_t>(code_index)].load(std::memory_order_relaxed);
  }
  uint64_t received_count() const { return received_.load(std::memory_order_relaxed); }
  LatencySummary latency(int op) const;

 private:
  struct Window {
    mutable std::mutex mutex;
    std::array<double, window> samples{};
    std::size_t next = 0, filled = 0;
  };
  std::array<std::array<std::atomic<uint64_t>, wire::code_count>, wire::operation_count> counts_{};
  std::array<Window, wire::operation_count> windows_;
  std::atomic<uint64_t> received_{0};
};

}  // namespace contimo::service
