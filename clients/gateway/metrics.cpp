#include "metrics.hpp"

#include <cstdio>
#include <sstream>

#include "contimo_wire/code.hpp"

namespace contimo::gateway {
namespace {

//! A label value in the text format: backslash, double quote and newline escaped.
std::string escape(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void family(std::ostringstream& o, const char* name, const char* type, const char* help) {
  o << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << '\n';
}

template <class Histograms>
void histograms(std::ostringstream& o, const char* name, const char* help, const Histograms& by_operation) {
  family(o, name, "histogram", help);
  for (const auto& [op, h] : by_operation) {
    uint64_t cumulative = 0;
    const std::string label = "operation=\"" + escape(op) + "\"";
    for (std::size_t i = 0; i < kLatencyBuckets.size(); ++i) {
      cumulative += h.buckets[i];
      o << name << "_bucket{" << label << ",le=\"" << number(kLatencyBuckets[i]) << "\"} " << cumulative << '\n';
    }
    o << name << "_bucket{" << label << ",le=\"+Inf\"} " << h.count << '\n';
    o << name << "_sum{" << label << "} " << number(h.sum) << '\n';
    o << name << "_count{" << label << "} " << h.count << '\n';
  }
}

}  // namespace

void Metrics::Histogram::add(double seconds) {
  std::size_t i = 0;
  while (i < kLatencyBuckets.size() && seconds > kLatencyBuckets[i]) ++i;
  if (i < kLatencyBuckets.size()) ++buckets[i];
  ++count;
  sum += seconds;
}

void Metrics::record(const std::string& operation, int http_status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++requests_[{operation, http_status}];
  latency_[operation].add(seconds);
}

void Metrics::record_daemon_call(const std::string& operation, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  daemon_calls_[operation].add(seconds);
}

void Metrics::stream_opened() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++streams_;
  ++streams_total_;
}

void Metrics::stream_closed() {
  std::lock_guard<std::mutex> lock(mutex_);
  --streams_;
}

nlohmann::json Metrics::counts_json() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json by_op = nlohmann::json::object();
  for (const auto& [key, n] : requests_) {
    auto& entry = by_op[key.first];
    entry["total"] = (entry.contains("total") ? entry["total"].get<uint64_t>() : 0) + n;
    entry["codes"][std::to_string(key.second)] = n;
  }
  return by_op;
}

std::string Metrics::prometheus(const std::vector<client::ServiceStatus>& daemons,
                                const std::vector<std::pair<std::string, bool>>& up) const {
  std::ostringstream o;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    family(o, "contimo_gateway_http_requests_total", "counter", "HTTP requests answered, by API operation and HTTP status code.");
    for (const auto& [key, n] : requests_)
      o << "contimo_gateway_http_requests_total{operation=\"" << escape(key.first) << "\",code=\"" << key.second
        << "\"} " << n << '\n';
    histograms(o, "contimo_gateway_http_request_duration_seconds",
               "Time from an HTTP request's arrival to its answer (DDS round trip included), by API operation.", latency_);
    histograms(o, "contimo_gateway_daemon_call_duration_seconds",
               "Time of the gateway's calls to the daemon (DDS round trip and solve) made for HTTP requests, by API operation.",
               daemon_calls_);
    family(o, "contimo_gateway_event_streams", "gauge", "Server-sent event streams (live pages) open now.");
    o << "contimo_gateway_event_streams " << streams_ << '\n';
    family(o, "contimo_gateway_event_streams_opened_total", "counter", "Server-sent event streams opened since start.");
    o << "contimo_gateway_event_streams_opened_total " << streams_total_ << '\n';
  }

  family(o, "contimo_daemon_up", "gauge", "1 when the daemon instance published its status in the last seconds, else 0.");
  for (const auto& [id, fresh] : up) o << "contimo_daemon_up{instance=\"" << escape(id) << "\"} " << (fresh ? 1 : 0) << '\n';

  struct Gauge {
    const char* name;
    const char* type;
    const char* help;
    double (*get)(const client::ServiceStatus&);
  };
  static const Gauge gauges[] = {
      {"contimo_daemon_uptime_seconds", "gauge", "Seconds since the daemon started.", [](const client::ServiceStatus& s) { return s.uptime_s; }},
      {"contimo_daemon_workers", "gauge", "Solver worker threads.", [](const client::ServiceStatus& s) { return double(s.workers); }},
      {"contimo_daemon_queue_capacity", "gauge", "Admission queue capacity.", [](const client::ServiceStatus& s) { return double(s.queue_capacity); }},
      {"contimo_daemon_queue_depth", "gauge", "Requests waiting in the admission queue.", [](const client::ServiceStatus& s) { return double(s.queue_depth); }},
      {"contimo_daemon_in_flight", "gauge", "Requests being solved now.", [](const client::ServiceStatus& s) { return double(s.in_flight); }},
      {"contimo_daemon_ipopt_workers", "gauge", "Constrained-IK (Ipopt) worker processes.", [](const client::ServiceStatus& s) { return double(s.ipopt_workers); }},
      {"contimo_daemon_jobs_running", "gauge", "Jobs running (workspace, calibrate, backlash).", [](const client::ServiceStatus& s) { return double(s.jobs_running); }},
      {"contimo_daemon_jobs_kept", "gauge", "Finished jobs whose results are kept for collection.", [](const client::ServiceStatus& s) { return double(s.jobs_kept); }},
      {"contimo_daemon_warm_cache_entries", "gauge", "Warm-start entries held.", [](const client::ServiceStatus& s) { return double(s.warm_cache); }},
      {"contimo_daemon_clients", "gauge", "Clients with a reply route.", [](const client::ServiceStatus& s) { return double(s.clients); }},
      {"contimo_daemon_received_total", "counter", "Request samples received since start.", [](const client::ServiceStatus& s) { return double(s.received); }},
      {"contimo_daemon_ipopt_restarts_total", "counter", "Ipopt worker processes replaced since start.", [](const client::ServiceStatus& s) { return double(s.ipopt_restarts); }},
      {"contimo_daemon_unroutable_replies_total", "counter", "Replies without a route (client gone or not matched yet).", [](const client::ServiceStatus& s) { return double(s.unroutable); }},
      {"contimo_daemon_malformed_samples_total", "counter", "Samples that failed to deserialise (dropped).", [](const client::ServiceStatus& s) { return double(s.malformed); }},
      {"contimo_daemon_oversized_samples_total", "counter", "Samples over their byte limit (dropped undecoded).", [](const client::ServiceStatus& s) { return double(s.oversized); }},
      {"contimo_daemon_jobs_orphaned_total", "counter", "Jobs cancelled because their client left.", [](const client::ServiceStatus& s) { return double(s.jobs_orphaned); }},
  };
  for (const Gauge& g : gauges) {
    family(o, g.name, g.type, g.help);
    for (const auto& s : daemons) o << g.name << "{instance=\"" << escape(s.instance_id) << "\"} " << number(g.get(s)) << '\n';
  }
  family(o, "contimo_daemon_replies_total", "counter", "Replies sent since the daemon started, by operation and reply status.");
  for (const auto& s : daemons)
    for (const auto& c : s.counts)
      o << "contimo_daemon_replies_total{instance=\"" << escape(s.instance_id) << "\",operation=\"" << escape(c.op)
        << "\",status=\"" << wire::to_string(c.status) << "\"} " << c.count << '\n';
  family(o, "contimo_daemon_latency_seconds", "gauge",
         "Daemon-side time from receipt to reply over its recent window, by operation and percentile (p50, p90, p99, max).");
  for (const auto& s : daemons)
    for (const auto& l : s.latency) {
      const std::string labels = "instance=\"" + escape(s.instance_id) + "\",operation=\"" + escape(l.op) + "\",percentile=\"";
      for (const auto& [name, us] : {std::pair<const char*, double>{"p50", l.p50_us}, {"p90", l.p90_us}, {"p99", l.p99_us}, {"max", l.max_us}})
        o << "contimo_daemon_latency_seconds{" << labels << name << "\"} " << number(us * 1e-6) << '\n';
    }
  family(o, "contimo_daemon_latency_window_samples", "gauge", "Replies in the daemon's latency window, by operation.");
  for (const auto& s : daemons)
    for (const auto& l : s.latency)
      o << "contimo_daemon_latency_window_samples{instance=\"" << escape(s.instance_id) << "\",operation=\""
        << escape(l.op) << "\"} " << l.samples << '\n';
  return o.str();
}

}  // namespace contimo::gateway
