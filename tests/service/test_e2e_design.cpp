// End to end, real processes on loopback (a feature domain per test): the design study as daemon jobs. A study
// by the daemon gives exactly `contimo --local`'s designs and optimum; its progress rises to the end and a cancel
// stops it at once; a bad sweep is refused at job_start with its reason, and the daemon keeps serving; with two
// daemons the study is cut into one slice each, both compute, and the merged study is still the local one.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <set>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "contimo_client/design.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using namespace contimo::test_support;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

json parse(const std::string& out) {
  json j = json::parse(out, nullptr, false);
  return j.is_discarded() ? json() : j;
}

CommandOutput cli(int domain, const std::string& args) {
  return run_command(std::string(CONTIMO_CLI_PATH) + " --domain " + std::to_string(domain) + " --timeout 30 " + args);
}

CommandOutput local(const std::string& args) { return run_command(std::string(CONTIMO_CLI_PATH) + " --local " + args); }

// The study's answer (designs, optimum) from `contimo design --json` output; null if it is not one.
json answer(const CommandOutput& o) {
  const json j = parse(o.out);
  if (!j.is_object() || !j.contains("designs")) return json();
  return json{{"designs", j["designs"]}, {"optimum", j["optimum"]}};
}

class DesignE2E : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(daemon.answers()) << "contimod did not answer on domain " << domain; }
  const int domain = feature_domain();
  Daemon daemon{domain, {"--stats-s", "0"}};
};

TEST_F(DesignE2E, TheDaemonsStudyIsTheLocalOne) {
  for (const std::string study :
       {"--robot planar design --sweep r_base=0.25:0.30:0.025 --json",
        "--robot cdr design --sweep alpha=70:80:10 --sweep L=0.05:0.06:0.01 --resolution 0.02 --structural on --box on "
        "--hold translator --json",
        "--robot planar design --sweep r_base=0.25:0.285:0.035 --method alpha --json"}) {
    const CommandOutput remote = cli(domain, study + " 2>/dev/null");
    const CommandOutput here = local(study + " 2>/dev/null");
    ASSERT_EQ(remote.status, 0) << study << "\n" << remote.out;
    ASSERT_EQ(here.status, 0) << study;
    const json a = answer(remote), b = answer(here);
    ASSERT_FALSE(a.is_null()) << remote.out;
    EXPECT_EQ(a, b) << study;
    EXPECT_FALSE(a["optimum"].is_null());
    const json j = parse(remote.out);
    ASSERT_EQ(j["slices"].size(), 1u) << remote.out;  // one daemon: one job
    EXPECT_EQ(j["slices"][0]["designs"].get<std::size_t>(), a["designs"].size());
    if (study.find("--structural on") != std::string::npos) {
      EXPECT_TRUE(j["structural"].get<bool>());
      EXPECT_TRUE(j["workspace_box"].get<bool>());
    }
  }
}

// Progress from the job's feedback rises within [0, 1]; a cancel once it has begun ends the 1681-design study
// (minutes of work) as cancelled within seconds, and the daemon has no job left running.
TEST_F(DesignE2E, ProgressRisesAndACancelStopsTheStudy) {
  client::Client c(client_options(domain));
  ASSERT_TRUE(c.wait_for_service(client::Millis(10000)));
  wire::DesignGoal goal;
  goal.study.sweeps = {{"alpha", 45 * kDeg, 85 * kDeg, 1 * kDeg}, {"L", 0.040, 0.080, 0.001}};
  goal.study.resolution = 0.01;
  std::atomic<bool> cancel{false};
  std::vector<double> seen;
  Clock::time_point cancelled_at{};
  client::CallOptions o;
  o.timeout = client::Millis(10000);
  const client::DesignOutcome out = client::run_design_job(
      c, "cdr", goal,
      [&](double fraction, double) {
        seen.push_back(fraction);
        if (fraction > 0.0 && !cancel.load()) {
          cancelled_at = Clock::now();
          cancel = true;
        }
      },
      &cancel, o);
  ASSERT_EQ(out.code, client::Code::ok) << out.message;
  ASSERT_TRUE(out.state);
  EXPECT_EQ(*out.state, client::JobState::cancelled) << out.message;
  EXPECT_FALSE(out.study);
  ASSERT_TRUE(cancel.load()) << "no progress above 0 was reported";
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - cancelled_at).count(), 10.0);
  ASSERT_GE(seen.size(), 2u);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_GE(seen[i], 0.0);
    EXPECT_LT(seen[i], 1.0);  // never finished
    if (i) {
      EXPECT_GE(seen[i], seen[i - 1]);
    }
  }
  int running = -1;
  for (int i = 0; i < 20 && running != 0; ++i) {  // the status topic: once a second
    for (const auto& s : c.status(client::Millis(1500))) running = s.jobs_running;
    if (running != 0) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  EXPECT_EQ(running, 0);
}

TEST_F(DesignE2E, ABadSweepIsRefusedWithItsReasonAndTheDaemonServesOn) {
  const std::pair<std::string, std::string> cases[] = {
      {"--robot cdr design --sweep beta=1:2:1", "unknown design parameter 'beta'"},
      {"--robot cdr design --sweep alpha=0:80:10", "alpha must lie in (0, pi/2)"},
      {"--robot planar design --sweep r_base=0.2:0.3:0.00001", "more than 10000"},
      {"--robot cdr design --sweep alpha=60:70:10 --resolution 0.0005", "'resolution'"},
      {"--robot cdr design --sweep L=0.05:0.06:0.01 --method alpha", "for the planar robot"},
      {"--robot cdr design --sweep L=0.05:0.06:0.01 --resolution 0.001", "cells per design"},
  };
  for (const auto& [args, why] : cases) {
    const CommandOutput o = cli(domain, args + " 2>&1");
    EXPECT_EQ(o.status, 3) << args << "\n" << o.out;
    EXPECT_NE(o.out.find(why), std::string::npos) << args << "\n" << o.out;
  }
  EXPECT_EQ(cli(domain, "ping >/dev/null").status, 0);
}

// Two daemons: one slice each (the CLI waits until both serve), both start a job, and the merged study is the
// local one; asked to wait for three, the CLI says that only two serve (exit 4).
TEST(DesignTwoDaemons, TheStudyIsCutIntoOneSliceEachAndMergedAsTheLocalOne) {
  const int domain = feature_domain();
  const std::string a = "d" + std::to_string(getpid()) + "-a", b = "d" + std::to_string(getpid()) + "-b";
  std::deque<Daemon> daemons;
  for (const std::string& id : {a, b})
    daemons.emplace_back(domain, std::vector<std::string>{"--instance-id", id, "--stats-s", "0", "--unaddressed",
                                                          id == a ? "yes" : "no"});
  client::Client probe(client_options(domain));
  ASSERT_TRUE(probe.wait_for_instances(2, client::Millis(15000)));
  const std::string study = "--robot cdr design --sweep alpha=60:80:10 --sweep L=0.05:0.07:0.01 --resolution 0.02 --json";
  // --instances 2: the CLI's own participant must discover both daemons; without it the study is cut as many
  // ways as instances publish a status within one period, which a loaded machine can make one.
  const CommandOutput remote = cli(domain, study + " --instances 2 2>/dev/null");
  ASSERT_EQ(remote.status, 0) << remote.out;
  const json j = parse(remote.out);
  ASSERT_EQ(j["slices"].size(), 2u) << remote.out;
  std::set<std::string> where;
  std::size_t designs = 0;
  for (const json& s : j["slices"]) {
    where.insert(s["instance"].get<std::string>());
    designs += s["designs"].get<std::size_t>();
  }
  EXPECT_EQ(where, (std::set<std::string>{a, b}));
  EXPECT_EQ(designs, 9u);
  EXPECT_EQ(answer(remote), answer(local(study + " 2>/dev/null")));
  const CommandOutput three = cli(domain, study + " --instances 3 2>&1");
  EXPECT_EQ(three.status, 4) << three.out;
  EXPECT_NE(three.out.find("fewer than 3 contimod instances serve after 10 s (2 do)"), std::string::npos) << three.out;
  // Each daemon's own counts: it started one design job.
  bool both = false;
  for (int i = 0; i < 12 && !both; ++i) {
    int started = 0;
    for (const auto& s : probe.status(client::Millis(1500)))
      for (const auto& c : s.counts)
        if (c.op == "job_start" && c.status == client::Code::ok && c.count >= 1) ++started;
    both = started == 2;
    if (!both) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  EXPECT_TRUE(both) << "not every daemon counted a job_start";
}

}  // namespace
