// The IDL types the client receives -> the client's own types (raw.hpp): status samples and job sections.
#include "contimo_client/raw.hpp"

namespace contimo::client::raw {

ServiceStatus to_service_status(const contimo_msgs::ServiceStatus& s) {
  ServiceStatus o;
  o.instance_id = s.instance_id();
  o.version = s.version();
  o.uptime_s = s.uptime_s();
  o.robots = s.robots();
  o.workers = s.workers();
  o.queue_capacity = s.queue_capacity();
  o.queue_depth = s.queue_depth();
  o.in_flight = s.in_flight();
  o.received = s.received();
  for (const auto& c : s.counts()) o.counts.push_back({c.op(), static_cast<Code>(c.status()), c.count()});
  for (const auto& l : s.latency())
    o.latency.push_back({l.op(), l.samples(), l.p50_us(), l.p90_us(), l.p99_us(), l.max_us()});
  o.shutting_down = s.shutting_down();
  o.ipopt_workers = s.ipopt_workers();
  o.ipopt_restarts = s.ipopt_restarts();
  o.jobs_running = s.jobs_running();
  o.jobs_kept = s.jobs_kept();
  o.warm_cache = s.warm_cache();
  o.clients = s.clients();
  o.unroutable = s.unroutable();
  o.refused_clients = s.refused_clients();
  o.evicted_clients = s.evicted_clients();
  o.spoofed = s.spoofed();
  o.withheld = s.withheld();
  o.malformed = s.malformed();
  o.oversized = s.oversized();
  o.jobs_orphaned = s.jobs_orphaned();
  return o;
}

JobInfo to_job_info(const contimo_msgs::JobReply& j) {
  return {j.job_id(), static_cast<JobState>(j.state()), j.progress(), j.elapsed_s()};
}

}  // namespace contimo::client::raw
