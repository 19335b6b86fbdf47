// HTTP ik round trip through contimo-gateway (keep-alive) against the DDS ik round trip of the client library,
// in the same run: a private contimod and gateway (child processes), the same CDR targets, sequential calls,
// alternating blocks of each kind so both see the same machine load. Prints both distributions and the ratio.
// Then the daemon's ik round trip over DDS without, with 50 open page streams (/v1/events), and without again.
//   contimo_gateway_bench [--requests N] [--streams S]   (default 4000 of each in blocks of 250; 50 streams)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "support/daemon.hpp"
// After the headers that include Eigen: httplib.h brings <resolv.h>, whose _res macro breaks Eigen.
#include "gateway_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Stats {
  double p50, p90, p99, mean;
};

Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double v : us) sum += v;
  auto at = [&](double q) { return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))]; };
  return {at(0.5), at(0.9), at(0.99), sum / static_cast<double>(us.size())};
}

double since_us(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  int requests = 4000, streams = 50;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--requests") == 0) requests = std::max(250, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--streams") == 0) streams = std::max(0, std::min(60, std::atoi(argv[i + 1])));
  }
  const int domain = contimo::test_support::feature_domain();
  contimo::test_support::Daemon daemon(domain);
  if (!daemon.answers()) return std::fprintf(stderr, "contimod did not answer\n"), 1;
  contimo::test_support::Gateway gateway(domain, "bench");
  if (gateway.port() <= 0 || !gateway.ready()) return std::fprintf(stderr, "contimo-gateway did not start\n"), 1;

  contimo::client::Client dds(contimo::test_support::client_options(domain));
  if (!dds.wait_for_service(contimo::client::Millis(10000))) return 1;
  contimo::client::CallOptions call;
  call.warm_start = false;  // as the gateway asks
  auto http = gateway.http();

  // Points of the CDR paper's circle C1 (radius 75 mm at z = -0.175 m), one per call.
  auto target = [](int k) {
    const double a = 0.01 * k;
    return contimo::Vec3(0.075 * std::cos(a), 0.075 * std::sin(a), -0.175);
  };
  std::vector<double> over_dds, over_http;
  int failed = 0;
  for (int k = 0; k < 200; ++k) {  // warm-up of both paths (connections, caches)
    dds.ik("cdr", {target(k), std::nullopt}, call);
    http->Post("/v1/ik", "{\"robot\":\"cdr\",\"position\":[0.075,0,-0.175]}", "application/json");
  }
  const int block = 250;
  for (int done = 0; done < requests; done += block) {
    for (int k = done; k < done + block; ++k) {
      const auto t0 = Clock::now();
      const auto r = dds.ik("cdr", {target(k), std::nullopt}, call);
      over_dds.push_back(since_us(t0));
      failed += !r.ok();
    }
    for (int k = done; k < done + block; ++k) {
      const contimo::Vec3 p = target(k);
      char body[160];
      std::snprintf(body, sizeof body, "{\"robot\":\"cdr\",\"position\":[%.17g,%.17g,%.17g]}", p.x(), p.y(), p.z());
      const auto t0 = Clock::now();
      const auto r = http->Post("/v1/ik", body, "application/json");
      over_http.push_back(since_us(t0));
      failed += !r || r->status != 200;
    }
  }
  // The HTTP hop alone: as many requests the gateway answers without the daemon (/healthz).
  std::vector<double> hop;
  for (int k = 0; k < requests; ++k) {
    const auto t0 = Clock::now();
    const auto r = http->Get("/healthz");
    hop.push_back(since_us(t0));
    failed += !r || r->status != 200;
  }
  const Stats d = stats(over_dds), h = stats(over_http), o = stats(hop);
  std::printf("ik round trip, %d sequential calls each, CDR circle C1 targets, one client, keep-alive HTTP\n", requests);
  std::printf("  DDS  (client library)   p50 %7.1f us  p90 %7.1f us  p99 %7.1f us  mean %7.1f us\n", d.p50, d.p90, d.p99, d.mean);
  std::printf("  HTTP (contimo-gateway)  p50 %7.1f us  p90 %7.1f us  p99 %7.1f us  mean %7.1f us\n", h.p50, h.p90, h.p99, h.mean);
  std::printf("  HTTP hop alone (healthz) p50 %7.1f us  p90 %7.1f us  p99 %7.1f us  mean %7.1f us\n", o.p50, o.p90, o.p99, o.mean);
  std::printf("  ratio HTTP / DDS        p50 %.2f  mean %.2f  (failed calls: %d)\n", h.p50 / d.p50, h.mean / d.mean, failed);
  // The gateway's own view, from its histograms: its ik handler (parse, daemon call, JSON) and, inside it, the
  // daemon call alone (the same DDS round trip as the client library's above, made from the gateway).
  if (auto m = http->Get("/metrics"); m && m->status == 200) {
    auto mean_us = [&](const std::string& name) {
      auto value = [&](const std::string& series) {
        const std::string key = series + "{operation=\"ik\"} ";
        const auto at = m->body.find(key);
        return at == std::string::npos ? 0.0 : std::atof(m->body.c_str() + at + key.size());
      };
      const double n = value(name + "_count");
      return n > 0 ? 1e6 * value(name + "_sum") / n : 0.0;
    };
    std::printf("  in the gateway (means, warm-up included): ik handler %.1f us, of which the daemon call %.1f us\n",
                mean_us("contimo_gateway_http_request_duration_seconds"), mean_us("contimo_gateway_daemon_call_duration_seconds"));
  }

  // The page streams' cost to the daemon's other clients: DDS ik p50 without, with `streams` open, without.
  auto dds_block = [&](double seconds) {  // as many calls as fit: each block sees several pushes
    std::vector<double> us;
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    for (int k = 0; Clock::now() < end; ++k) {
      const auto t0 = Clock::now();
      failed += !dds.ik("cdr", {target(k), std::nullopt}, call).ok();
      us.push_back(since_us(t0));
    }
    return stats(us).p50;
  };
  const double before = dds_block(4.0);
  std::atomic<bool> stop{false};
  std::atomic<int> events{0};
  std::vector<std::thread> pages;
  for (int i = 0; i < streams; ++i)
    pages.emplace_back([&] {
      httplib::Client c("127.0.0.1", gateway.port());
      c.set_read_timeout(5, 0);
      c.Get("/v1/events", [&](const char*, size_t) {
        ++events;
        return !stop.load();
      });
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // every stream open and pushed to
  const int events_before = events.load();
  const double with = dds_block(4.0);
  const int pushed = events.load() - events_before;
  stop = true;
  for (auto& t : pages) t.join();
  const double after = dds_block(4.0);
  std::printf("DDS ik p50 over 4 s: %.1f us without page streams, %.1f us with %d open (%d chunks pushed meanwhile), "
              "%.1f us without again: %+.1f %% against the mean of the two without\n",
              before, with, streams, pushed, after, 100.0 * (with / (0.5 * (before + after)) - 1.0));
  return failed == 0 ? 0 : 1;
}
