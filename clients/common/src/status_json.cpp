#include "contimo_cli/status_json.hpp"

namespace contimo::cli {

nlohmann::json status_json(const client::ServiceStatus& s) {
  nlohmann::json j;
  j["instance_id"] = s.instance_id;
  j["version"] = s.version;
  j["uptime_s"] = s.uptime_s;
  j["robots"] = s.robots;
  j["workers"] = s.workers;
  j["queue_capacity"] = s.queue_capacity;
  j["queue_depth"] = s.queue_depth;
  j["in_flight"] = s.in_flight;
  j["received"] = s.received;
  j["shutting_down"] = s.shutting_down;
  j["ipopt_workers"] = s.ipopt_workers;
  j["ipopt_restarts"] = s.ipopt_restarts;
  j["jobs_running"] = s.jobs_running;
  j["jobs_kept"] = s.jobs_kept;
  j["warm_cache"] = s.warm_cache;
  j["clients"] = s.clients;
  j["unroutable"] = s.unroutable;
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& c : s.counts) counts[c.op][wire::to_string(c.status)] = c.count;
  j["counts"] = counts;
  nlohmann::json lat = nlohmann::json::object();
  for (const auto& l : s.latency)
    lat[l.op] = {{"samples", l.samples}, {"p50_us", l.p50_us}, {"p90_us", l.p90_us},
                 {"p99_us", l.p99_us},   {"max_us", l.max_us}};
  j["latency_us"] = lat;
  return j;
}

}  // namespace contimo::cli
