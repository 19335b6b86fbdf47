#include "contimo_service/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace contimo::service {

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double rank = std::ceil(p * static_cast<double>(sorted.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}

void Metrics::record(contimo_msgs::Operation op, int32_t code, double latency_us) {
  const auto o = static_cast<std::size_t>(op);
  if (o >= counts_.size()) return;
  counts_[o][static_cast<std::size_t>(wire::code_index(code))].fetch_add(1, std::memory_order_relaxed);
  Window& w = windows_[o];
  std::lock_guard<std::mutex> lock(w.mutex);
  w.samples[w.next] = latency_us;
  w.next = (w.next + 1) % window;
  w.filled = std::min(w.filled + 1, window);
}

LatencySummary Metrics::latency(int op) const {
  const Window& w = windows_[static_cast<std::size_t>(op)];
  std::vector<double> v;
  {
    std::lock_guard<std::mutex> lock(w.mutex);
    v.assign(w.samples.begin(), w.samples.begin() + static_cast<std::ptrdiff_t>(w.filled));
  }
  std::sort(v.begin(), v.end());
  LatencySummary s;
  s.samples = v.size();
  s.p50_us = percentile(v, 0.50);
  s.p90_us = percentile(v, 0.90);
  s.p99_us = percentile(v, 0.99);
  s.max_us = v.empty() ? 0.0 : v.back();
  return s;
}

}  // namespace contimo::service
