// The live side: /v1/status (`contimo status --json` of every daemon), /healthz (the gateway runs), /readyz (a
// daemon publishes its status and is not shutting down), /metrics (Prometheus text) and /v1/events (server-sent
// events for the page: a daemon status, the gateway's counters and the jobs, at least once a second).
#include "contimo_cli/status_json.hpp"
#include "gateway.hpp"
// After every other header: <resolv.h>, which it includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace contimo::gateway {

using nlohmann::json;

namespace {
double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

Answer Gateway::status(const httplib::Request&) {
  if (auto a = unavailable()) return *a;
  json daemons = json::array();
  for (const auto& s : watch_.fresh()) daemons.push_back(cli::status_json(s));
  return {200, json{{"daemons", daemons}}};
}

Answer Gateway::healthz(const httplib::Request&) { return {200, json{{"status", "ok"}}}; }

Answer Gateway::readyz(const httplib::Request&) {
  if (auto a = unavailable()) return *a;
  return {200, json{{"status", "ready"}, {"daemons", watch_.fresh().size()}}};
}

void Gateway::metrics(const httplib::Request&, httplib::Response& res) {
  const auto t0 = std::chrono::steady_clock::now();
  res.set_content(metrics_.prometheus(watch_.fresh(), watch_.seen()), "text/plain; version=0.0.4; charset=utf-8");
  metrics_.record("metrics", 200, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

json Gateway::live_json() const {
  json daemons = json::array();
  for (const auto& s : watch_.fresh()) daemons.push_back(cli::status_json(s));
  return {{"time", unix_now()},     {"ready", watch_.ready()},   {"daemons", daemons},
          {"gateway", metrics_.counts_json()}, {"jobs", jobs_.json()}, {"domain", options_.domain}};
}

void Gateway::events(const httplib::Request&, httplib::Response& res) {
  metrics_.stream_opened();
  metrics_.record("events", 200, 0.0);
  res.set_header("Cache-Control", "no-cache");
  res.set_header("X-Accel-Buffering", "no");
  auto last = std::make_shared<uint64_t>(0);
  res.set_chunked_content_provider(
      "text/event-stream",
      [this, last](std::size_t, httplib::DataSink& sink) {
        if (watch_.stopped()) return false;
        // The first event at once; then each new status (the daemon publishes every second), or after a second
        // without one, so the page always hears within a second (and sees a daemon that went away).
        if (*last != 0 || watch_.sequence() == 0) *last = watch_.wait_newer(*last, std::chrono::milliseconds(1000));
        else *last = watch_.sequence();
        if (watch_.stopped()) return false;
        try {
          const std::string event = "data: " + live_json().dump() + "\n\n";
          return sink.write(event.data(), event.size());
        } catch (const std::exception&) {  // nothing thrown here may reach the server thread: end this stream
          return false;
        }
      },
      [this](bool) { metrics_.stream_closed(); });
}

}  // namespace contimo::gateway
