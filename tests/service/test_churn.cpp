// Churn, discovery and soak against a real contimod: one-shot `contimo` processes started at once, short-lived
// clients beside a loaded daemon, a client killed mid-job, SIGTERM under 16 clients with calls in flight, and
// contimo-load soaks with the daemon's RSS and /dev/shm watched.
// On demand: CONTIMO_CHURN_ROUNDS (default 20 rounds of 6 starts; 167 for the 1000-start trial),
// CONTIMO_CHURN_PINGS (default 60; 500 for the full churn), and the 10^6-request soak (label soak, see CMakeLists).
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <dirent.h>
#include <nlohmann/json.hpp>
#include <thread>

#include "contimo_client/client.hpp"
#include "support/daemon.hpp"
#include "support/hostile.hpp"

namespace {

using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
using test_support::client_options;
using test_support::Daemon;
using test_support::Process;
using test_support::run_command;
using test_support::wait_status;
using Status = client::ServiceStatus;

int test_domain() { return test_support::feature_domain(); }

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

std::string cli(int domain) { return std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain); }

std::size_t shm_count() {
  std::size_t n = 0;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d)) n += e->d_name[0] != '.';
    closedir(d);
  }
  return n;
}

const Vec3 cdr_target(0.075, 0.0, -0.175);

TEST(Churn, ConcurrentOneShotClientsAllGetTheirAnswer) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  const int rounds = env_int("CONTIMO_CHURN_ROUNDS", 20);
  int failures = 0;
  const auto t0 = Clock::now();
  const std::string ik = cli(domain) + " --timeout 10 ik --robot cdr --position 0.075,0,-0.175 >/dev/null 2>&1";
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::thread> starts;
    std::atomic<int> failed{0};
    for (int i = 0; i < 6; ++i)
      starts.emplace_back([&] { failed += run_command(ik).status != 0; });
    for (auto& t : starts) t.join();
    failures += failed.load();
    if (failed.load() > 0) std::printf("round %d: %d of 6 failed\n", round, failed.load());
  }
  std::printf("%d rounds of 6 concurrent one-shot ik: %d failures in %.1f s\n", rounds, failures,
              std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(daemon.running());
}

TEST(Churn, ShortLivedClientsBesideALoadedDaemonKeepBeingAccepted) {
  const int domain = test_domain();
  Daemon daemon(domain);
  client::Client status(client_options(domain));
  ASSERT_TRUE(status.wait_for_service(Ms(10000)));
  const int pings = env_int("CONTIMO_CHURN_PINGS", 60);
  const double seconds = pings <= 60 ? 20.0 : 55.0;
  const std::string report = test_support::temp_path("load.json");
  Process load({"/bin/sh", "-c",
                std::string("exec ") + LOAD_PATH + " --domain " + std::to_string(domain) +
                    " --clients 3 --requests 100000000 --warmup 200 --duration " + std::to_string(seconds) +
                    " --json >" + report});
  // Short-lived clients, 4 at a time, while the load runs.
  std::atomic<int> done{0}, failed{0};
  const std::string ping = cli(domain) + " --timeout 10 ping >/dev/null 2>&1";
  const auto t0 = Clock::now();
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&] {
      while (done.fetch_add(1) < pings) failed += run_command(ping).status != 0;
    });
  for (auto& t : workers) t.join();
  const double churn_s = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(load.wait(Ms(static_cast<int64_t>(seconds * 1000) + 20000)), 0);
  const std::string text = run_command("cat " + report).out;
  std::printf("%d short-lived pings beside contimo-load (3 clients) in %.1f s: %d failed; load: %s\n", pings,
              churn_s, failed.load(), text.substr(0, 400).c_str());
  EXPECT_EQ(failed.load(), 0);
  // Their routes went with them; a fresh client is answered.
  const auto st = wait_status(status, [](const Status& s) { return s.clients <= 2; }, Ms(10000));
  ASSERT_TRUE(st);
  EXPECT_LE(st->clients, 2) << "routes of gone clients are left";
  client::Client fresh(client_options(domain));
  ASSERT_TRUE(fresh.wait_for_service(Ms(5000)));
  EXPECT_EQ(fresh.ik("cdr", IkRequest{cdr_target, std::nullopt}).code, Code::ok);
}

// Promise 6: a client process that runs a long workspace job is SIGKILLed: within its lease (5 s) and a few seconds
// the job is cancelled (jobs_orphaned), and with --max-jobs 1 a new job can start.
TEST(Churn, AClientKilledMidJobHasItsJobCancelled) {
  const int domain = test_domain();
  // The long job: the CDR at 2 mm (156 M cells, above the default limit): 4 mm finishes within the lease since
  // the CDR's fast cell method.
  Daemon daemon(domain, {"--max-jobs", "1", "--job-max-cells", "200000000"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  const auto s0 = test_support::daemon_status(c);
  ASSERT_TRUE(s0);
  Process job({"/bin/sh", "-c",
               "exec " + cli(domain) + " --timeout 120 workspace --robot cdr --resolution 0.002 >/dev/null 2>&1"});
  ASSERT_TRUE(wait_status(c, [](const Status& s) { return s.jobs_running == 1; }, Ms(10000)));
  job.signal(SIGKILL);
  ASSERT_EQ(job.wait(Ms(5000)), 128 + SIGKILL);
  const auto t0 = Clock::now();
  const auto st = wait_status(c, [&](const Status& s) {
    return s.jobs_running == 0 && s.jobs_orphaned == s0->jobs_orphaned + 1;
  }, Ms(9000));
  ASSERT_TRUE(st);
  std::printf("job of a killed client cancelled %.1f s after the kill (lease 5 s)\n",
              std::chrono::duration<double>(Clock::now() - t0).count());
  EXPECT_EQ(st->jobs_running, 0);
  EXPECT_EQ(st->jobs_orphaned, s0->jobs_orphaned + 1);
  WorkspaceRequest w;
  w.resolution = 0.004;
  const client::Result next = c.job_start_workspace("cdr", w);
  ASSERT_EQ(next.code, Code::ok) << "a new job could not start: " << next.message;
  const auto j = client::job_of(next);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->state, client::JobState::running);
  EXPECT_EQ(c.job_cancel(j->job_id).code, Code::ok);
}

// Promise 5: SIGTERM under 16 clients with calls in flight: every call that was sent ends ok or shutting_down
// (none in timeout; a call not sent for want of a serving daemon is not one), and the daemon exits 0 within 2 s.
TEST(Churn, SigtermUnderSixteenClientsAnswersEveryCallAndExitsWithinTwoSeconds) {
  const int domain = test_domain();
  Daemon daemon(domain);
  ASSERT_TRUE(daemon.answers());
  constexpr int n = 16;
  std::vector<std::unique_ptr<client::Client>> clients;
  for (int i = 0; i < n; ++i) {
    clients.push_back(std::make_unique<client::Client>(client_options(domain)));
    ASSERT_TRUE(clients.back()->wait_for_service(Ms(10000)));
  }
  std::atomic<bool> stop{false};
  std::atomic<int> ok{0}, shutting{0}, timed_out{0}, other{0}, unsent{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i)
    threads.emplace_back([&, i] {
      client::CallOptions o;
      o.timeout = Ms(4000);
      bool seen_shutdown = false;
      for (int k = 0; k < 100000 && !seen_shutdown && !stop.load(); ++k) {
        std::vector<std::future<client::Result>> inflight;
        for (int j = 0; j < 8; ++j) inflight.push_back(clients[static_cast<std::size_t>(i)]->ik_async("cdr", IkRequest{cdr_target, std::nullopt}, o));
        for (auto& f : inflight) {
          const client::Result r = f.get();
          if (r.code == Code::ok) ++ok;
          else if (r.code == Code::shutting_down) ++shutting, seen_shutdown = true;
          else if (r.code == Code::timeout && r.message.find("not found") != std::string::npos) ++unsent, seen_shutdown = true;
          else if (r.code == Code::timeout) ++timed_out;
          else ++other;
        }
      }
    });
  ASSERT_TRUE(wait_status(*clients[0], [](const Status& s) { return s.received > 2000; }, Ms(10000)));
  const Daemon::Exit exit = daemon.stop();
  const int status = exit.status;
  const double exit_ms = exit.after_ms;
  stop.store(true);
  for (auto& t : threads) t.join();
  std::printf("SIGTERM under %d clients: exit %d after %.0f ms; calls ok %d, shutting_down %d, timeout %d, "
              "other %d, not sent (no daemon) %d\n", n, status, exit_ms, ok.load(), shutting.load(),
              timed_out.load(), other.load(), unsent.load());
  EXPECT_EQ(status, 0);
  EXPECT_LT(exit_ms, 2000.0);
  EXPECT_EQ(timed_out.load(), 0) << "a call sent before the daemon went ended in timeout";
  EXPECT_GT(ok.load(), 0);
  // Each client must have met the shutdown while calling, one way or the other: a shutting_down answer to a call
  // that reached the draining daemon, or (since clients follow instances on the status topic) no serving
  // instance for its next call, once the daemon's draining status sample came first. Which comes first is a race
  // between that sample and the requests in flight: on a quiet machine every client can learn from the sample
  // (seen: shutting_down 0, not sent 128 = all 16 clients' batches), so the test cannot ask for the answer.
  EXPECT_GT(shutting.load() + unsent.load(), 0) << "no call saw the shutdown (the test did not test it)";
}

//! contimo-load with `requests` requests from 16 clients; RSS and /dev/shm flat.
void soak(std::size_t requests, double max_seconds) {
  const int domain = test_domain();
  const std::size_t shm0 = shm_count();
  {
    Daemon daemon(domain, {"--stats-s", "0"});
    ASSERT_TRUE(daemon.answers());
    const auto out = run_command(std::string(LOAD_PATH) + " --domain " + std::to_string(domain) +
                                 " --clients 16 --requests " + std::to_string(requests) +
                                 " --warmup 500 --duration " + std::to_string(max_seconds) +
                                 " --json --daemon-pid " + std::to_string(daemon.pid()));
    ASSERT_EQ(out.status, 0) << out.out;
    const nlohmann::json j = nlohmann::json::parse(out.out);
    std::printf("soak: %s\n", out.out.substr(0, 1200).c_str());
    std::size_t done = 0;
    for (const auto& op : j.at("operations")) done += op.at("requests").get<std::size_t>();
    EXPECT_EQ(done, requests) << "the soak did not finish within " << max_seconds << " s";
    EXPECT_EQ(j.at("lost").get<uint64_t>(), 0u);
    EXPECT_EQ(j.at("misrouted").get<uint64_t>(), 0u);
    const double start = j.at("daemon_rss_kb").at("start").get<double>();
    const double end = j.at("daemon_rss_kb").at("end").get<double>();
    EXPECT_LT(end, start * 1.15) << "daemon RSS grew from " << start << " to " << end << " kB";
    EXPECT_EQ(daemon.stop().status, 0);
  }
  EXPECT_EQ(shm_count(), shm0) << "/dev/shm files left or taken";
}

TEST(Churn, SoakOfOneHundredThousandRequestsFromSixteenClientsKeepsRssAndShmFlat) { soak(100000, 50); }

// On demand (label soak; CI excludes it): 10^6 requests.
TEST(Soak, DISABLED_OneMillionRequestsFromSixteenClients) { soak(1000000, 600); }

}  // namespace
