// End to end, real processes on loopback (one DDS domain per test): constrained IK from several client
// processes through contimod's Ipopt pool, injected worker faults seen on the status topic, workspace jobs
// with feedback and cancel, and the `contimo` CLI giving the same output with and without --local.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "contimo/robot_registry.hpp"
#include "contimo_client/client.hpp"
#include "contimo_client/raw.hpp"  // requests with an injected fault
#include "contimo_wire/job_wire.hpp"
#include "contimo_wire/wire.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using client::Code;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;

using test_support::client_options;
using test_support::Process;

int test_domain() { return test_support::feature_domain(); }

//! contimod at log level error. handle_segv=0 as well: under ASan an injected "crash" would be caught by ASan and
//! become exit 1; the pool must see the Ipopt worker die by the signal, as in a plain build.
class ConstrainedDaemon : public test_support::Daemon {
 public:
  ConstrainedDaemon(int domain, std::vector<std::string> extra)
      : Daemon(domain, std::move(extra), "error", "new_delete_type_mismatch=0:handle_segv=0") {}
};

client::Result constrained(client::Client& c, const std::string& fault, Ms deadline = Ms(1000)) {
  contimo_msgs::Request r;
  r.robot("cdr");
  wire::fill_ik(IkRequest{Vec3(0.4, 0.0, -0.175), std::nullopt}, r);
  contimo_msgs::ConstrainedSpec s;
  s.policy(contimo_msgs::IK_CONSTRAINED_ALWAYS);
  s.fault(fault);
  r.constrained({s});
  client::CallOptions o;
  o.timeout = Ms(5000);
  o.deadline = deadline;
  o.warm_start = false;
  return client::raw::send_async(c, r, o).get();
}

uint64_t restarts_on_status(client::Client& c, uint64_t at_least) {
  const auto end = Clock::now() + Ms(4000);  // the status topic is published every second
  uint64_t n = 0;
  while (Clock::now() < end) {
    auto st = c.status(Ms(1500));
    if (!st.empty()) n = st[0].ipopt_restarts;
    if (n >= at_least) break;
    std::this_thread::sleep_for(Ms(200));
  }
  return n;
}

TEST(ConstrainedE2E, ConcurrentConstrainedRequestsFromTwoClientProcessesAllSucceed) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "2"});
  client::Client probe(client_options(domain));
  ASSERT_TRUE(probe.wait_for_service(Ms(10000)));
  std::vector<std::unique_ptr<Process>> clients;
  for (int i = 0; i < 3; ++i)
    clients.push_back(std::make_unique<Process>(std::vector<std::string>{
        CONSTRAINED_CLIENT_PATH, "--domain", std::to_string(domain), "--count", "24", "--seed", std::to_string(i + 1)}));
  for (auto& c : clients) EXPECT_EQ(c->wait(Ms(60000)), 0);
  auto st = probe.status(Ms(3000));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0].ipopt_workers, 2);
  EXPECT_EQ(st[0].ipopt_restarts, 0u);
}

TEST(ConstrainedE2E, EachInjectedFaultCostsOneRequestAndTheStatusTopicCountsTheRestart) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "1", "--allow-fault-injection"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  ASSERT_EQ(constrained(c, "").code, Code::nearest_feasible);
  struct Case {
    const char* fault;
    Code want;
  } cases[] = {{"crash", Code::internal}, {"hang", Code::deadline_exceeded}, {"exit0", Code::internal}};
  uint64_t restarts = 0;
  for (const Case& k : cases) {
    const client::Result bad = constrained(c, k.fault, Ms(400));
    EXPECT_EQ(bad.code, k.want) << k.fault << ": " << bad.message;
    const client::Result next = constrained(c, "");
    EXPECT_EQ(next.code, Code::nearest_feasible) << k.fault << ": " << next.message;
    EXPECT_EQ(restarts_on_status(c, ++restarts), restarts) << k.fault;
  }
  EXPECT_TRUE(daemon.running());
  EXPECT_EQ(c.ping().code, Code::ok);
}

TEST(ConstrainedE2E, WorkspaceJobFeedbackCancelAndResultOverDds) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "0", "--job-max-cells", "100000000"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  // Completed: planar, coarse, through the library's whole-job helper.
  WorkspaceRequest planar;
  planar.resolution = 0.004;
  int progress_calls = 0;
  client::JobOutcome done = client::run_workspace_job(c, "planar", planar, [&](double, double) { ++progress_calls; },
                                                      nullptr);
  ASSERT_EQ(done.code, Code::ok) << done.message;
  ASSERT_EQ(done.state, client::JobState::completed);
  ASSERT_TRUE(done.workspace);
  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  const WorkspaceResult want = analyse_workspace(*reg.find("planar"), planar);
  EXPECT_EQ(done.workspace->inside, want.inside);
  EXPECT_GT(progress_calls, 0);
  // Collectable again later by id, from another client.
  client::Client other(client_options(domain));
  ASSERT_TRUE(other.wait_for_service(Ms(10000)));
  const client::Result again = other.job_result(done.job_id);
  ASSERT_EQ(again.code, Code::ok) << again.message;
  ASSERT_TRUE(client::workspace_of(again));
  EXPECT_EQ(client::workspace_of(again)->count, want.count);
  EXPECT_EQ(other.job_result(done.job_id ^ 0x5a5a).code, Code::invalid_request);

  // Cancelled: CDR at 2.5 mm (80 M cells: the daemon's limit is raised for it) runs for seconds. Feedback gaps and the cancel's latency measured here.
  std::mutex m;
  std::vector<std::pair<Clock::time_point, client::JobInfo>> fb;
  c.on_feedback([&](const client::JobInfo& j) {
    std::lock_guard<std::mutex> lock(m);
    fb.emplace_back(Clock::now(), j);
  });
  WorkspaceRequest cdr;
  cdr.resolution = 0.0025;
  const client::Result start = c.job_start_workspace("cdr", cdr);
  ASSERT_EQ(start.code, Code::ok) << start.message;
  const uint64_t id = client::job_of(start)->job_id;
  const auto t_start = Clock::now();
  std::this_thread::sleep_for(Ms(2500));
  const auto t_cancel = Clock::now();
  ASSERT_EQ(c.job_cancel(id).code, Code::ok);
  std::optional<Clock::time_point> t_end;
  client::JobState end_state = client::JobState::running;  // set with t_end
  while (!t_end && Clock::now() - t_cancel < Ms(2000)) {
    std::this_thread::sleep_for(Ms(1));
    std::lock_guard<std::mutex> lock(m);
    for (const auto& [t, j] : fb)
      if (j.job_id == id && j.state != client::JobState::running) {
        t_end = t;
        end_state = j.state;
      }
  }
  c.on_feedback({});
  ASSERT_TRUE(t_end);
  EXPECT_EQ(end_state, client::JobState::cancelled);
  const double cancel_ms = std::chrono::duration<double, std::milli>(*t_end - t_cancel).count();
  std::printf("over DDS: cancel sent -> final feedback 'cancelled' in %.1f ms\n", cancel_ms);
  EXPECT_LT(cancel_ms, 100.0);
  Clock::time_point last = t_start;
  int running = 0;
  for (const auto& [t, j] : fb) {
    if (j.job_id != id || t > t_cancel) continue;
    ++running;
    EXPECT_LT(std::chrono::duration<double>(t - last).count(), 1.0);
    last = t;
  }
  EXPECT_GE(running, 3);
  auto st = c.status(Ms(3000));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0].ipopt_workers, 0);
}

//! A command's stdout (its exit status is not compared here).
std::string run(const std::string& cmd) { return test_support::run_command(cmd).out; }

// Times differ between runs; everything else must match.
nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* k : {"solve_time_us", "elapsed_s"}) j.erase(k);
    for (auto& [k, v] : j.items()) v = without_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_times(v);
  }
  return j;
}

TEST(ConstrainedE2E, TheCliPrintsTheSameWithAndWithoutLocal) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "1"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  const std::string cli = std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) + " --timeout 10 ";
  for (const std::string args : {"ik --robot cdr --position 0.4,0,-0.175 --constrained always --json",
                                 "ik --robot planar --pose 0.2,0,0 --constrained fallback --json",
                                 "workspace --robot planar --resolution 0.004 --json 2>/dev/null"}) {
    const std::string remote = run(cli + args), local = run(cli + "--local " + args);
    ASSERT_FALSE(remote.empty()) << args;
    const auto r = nlohmann::json::parse(remote, nullptr, false), l = nlohmann::json::parse(local, nullptr, false);
    ASSERT_FALSE(r.is_discarded()) << remote;
    EXPECT_EQ(without_times(r), without_times(l)) << args << "\nremote: " << remote << "\nlocal:  " << local;
  }
}

// contimo-load's constrained measurement: each request solved in the load tool first, then by the daemon, with the
// same warm start on both sides; every daemon answer must be bit-equal to its in-process twin (the ratio itself is
// a benchmark figure, README "Benchmarks", not checked here).
TEST(ConstrainedE2E, TheLoadToolsInProcessTwinGivesTheDaemonsAnswers) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "2"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  for (const char* robot : {"cdr", "planar"}) {
    const auto out = test_support::run_command(std::string(LOAD_PATH) + " --domain " + std::to_string(domain) +
                                               " --robot " + robot + " --clients 1 --mix constrained=1,ping=1" +
                                               " --in-process --warmup 3 --requests 24 --duration 30 --json");
    ASSERT_EQ(out.status, 0) << out.out;
    const nlohmann::json j = nlohmann::json::parse(out.out);
    const nlohmann::json& op = j.at("operations").at("constrained");
    EXPECT_GT(op.at("requests").get<int>(), 0) << out.out;
    EXPECT_EQ(op.at("differ_from_in_process").get<int>(), 0) << out.out;
    EXPECT_GT(op.at("in_process_p50_us").get<double>(), 0.0) << out.out;
    EXPECT_TRUE(op.contains("p50_vs_in_process")) << out.out;
    EXPECT_EQ(j.at("lost").get<int>(), 0);
  }
  // Several clients cannot share one in-process Ipopt: a usage error, not a run.
  EXPECT_EQ(test_support::run_command(std::string(LOAD_PATH) + " --domain " + std::to_string(domain) +
                                      " --clients 2 --mix constrained=1 --in-process --requests 2 2>&1").status, 2);
}

// Ctrl-C on `contimo workspace` (daemon mode) cancels the daemon's job and exits 130.
TEST(ConstrainedE2E, CtrlCOnTheCliCancelsTheDaemonsJob) {
  const int domain = test_domain();
  ConstrainedDaemon daemon(domain, {"--ipopt-workers", "0", "--job-max-cells", "100000000"});
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(Ms(10000)));
  Process cli({"/bin/sh", "-c",
               "exec " + std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) +
                   " workspace --robot cdr --resolution 0.0025 >/dev/null 2>&1"});
  auto jobs_running = [&] {
    auto st = c.status(Ms(1500));
    return st.empty() ? -1 : st[0].jobs_running;
  };
  const auto end = Clock::now() + Ms(8000);
  while (jobs_running() != 1 && Clock::now() < end) std::this_thread::sleep_for(Ms(100));
  ASSERT_EQ(jobs_running(), 1) << "the CLI's job never showed on the status topic";
  cli.signal(SIGINT);
  EXPECT_EQ(cli.wait(Ms(3000)), 130);
  const auto end2 = Clock::now() + Ms(3000);
  while (jobs_running() != 0 && Clock::now() < end2) std::this_thread::sleep_for(Ms(100));
  EXPECT_EQ(jobs_running(), 0);
  auto st = c.status(Ms(1500));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0].jobs_kept, 1);
  bool cancel_counted = false;
  for (const auto& k : st[0].counts) cancel_counted = cancel_counted || (k.op == "job_cancel" && k.count == 1);
  EXPECT_TRUE(cancel_counted);
}

}  // namespace
