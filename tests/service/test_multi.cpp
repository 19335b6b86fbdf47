// Several contimod instances as one service on one private domain (loopback): every request is answered once by
// the instance the client chose, the load spreads, a killed instance costs only calls whose deadline passed
// before the client noticed, a drained one costs none, and a client that names no instance still gets one
// answer from the one daemon that takes unaddressed requests.

#include <gtest/gtest.h>

#include <csignal>
#include <deque>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "contimo_client/client.hpp"
#include "support/daemon.hpp"

namespace {

using namespace contimo;
using namespace contimo::test_support;
using Clock = std::chrono::steady_clock;
using client::Millis;

//! Instance ids unique to this test process, so another run's daemons on a shared domain cannot be taken for ours.
std::string instance_name(char which) { return "t" + std::to_string(getpid()) + "-" + which; }

//! Three daemons; only the first takes requests that name no instance. --workers 1 each: the machine has 2 cores.
struct Three {
  int domain = feature_domain();
  std::vector<std::string> ids{instance_name('a'), instance_name('b'), instance_name('c')};
  std::deque<Daemon> daemons;
  Three() {
    for (std::size_t i = 0; i < ids.size(); ++i)
      daemons.emplace_back(domain, std::vector<std::string>{"--instance-id", ids[i], "--workers", "1",
                                                            "--unaddressed", i == 0 ? "yes" : "no", "--stats-s", "0"});
  }
};

client::ClientOptions spreading(int domain, client::Spread s) {
  client::ClientOptions o = client_options(domain);
  o.spread = s;
  return o;
}

struct Outcome {
  Clock::time_point sent;
  client::Result result;
};

//! `count` ik calls, at most `window` outstanding, each with `timeout`; `during(i)` runs before the i-th call.
template <class F>
std::vector<Outcome> ik_load(client::Client& c, int count, int window, Millis timeout, F during) {
  std::vector<Outcome> out(count);
  std::deque<std::pair<int, std::future<client::Result>>> flying;
  client::CallOptions o;
  o.timeout = timeout;
  for (int i = 0; i < count; ++i) {
    during(i);
    if (static_cast<int>(flying.size()) >= window) {
      out[flying.front().first].result = flying.front().second.get();
      flying.pop_front();
    }
    out[i].sent = Clock::now();
    flying.emplace_back(i, c.ik_async("cdr", {Vec3(0.075, 0.002 * (i % 7), -0.175), std::nullopt}, o));
  }
  for (auto& [i, f] : flying) out[i].result = f.get();
  return out;
}

std::map<std::string, int> per_instance(const std::vector<Outcome>& out) {
  std::map<std::string, int> n;
  for (const Outcome& o : out)
    if (o.result.ok()) ++n[o.result.instance];
  return n;
}

TEST(MultiInstance, EachRequestIsAnsweredOnceAndTheLoadSpreads) {
  Three s;
  client::Client c(spreading(s.domain, client::Spread::round_robin));
  ASSERT_TRUE(c.wait_for_instances(3, Millis(15000)));
  const int n = 600;
  const auto out = ik_load(c, n, 6, Millis(3000), [](int) {});
  const auto counts = per_instance(out);
  int ok = 0;
  for (const auto& [id, k] : counts) ok += k;
  EXPECT_EQ(ok, n);
  ASSERT_EQ(counts.size(), 3u);
  for (const std::string& id : s.ids) {
    ASSERT_TRUE(counts.count(id)) << id;
    EXPECT_NEAR(counts.at(id), n / 3.0, 0.2 * n / 3.0) << id;
  }
  const client::Counters k = c.counters();
  EXPECT_EQ(k.lost, 0u);
  EXPECT_EQ(k.late, 0u);
  EXPECT_EQ(k.misrouted, 0u);  // a second answer to any call would count here
  EXPECT_EQ(k.replies, static_cast<uint64_t>(n));
  // Each instance solved what it answered, no more: the daemons' own ik counts (status topic) sum to n.
  std::this_thread::sleep_for(Millis(1200));  // the next status period
  uint64_t solved = 0;
  for (const client::ServiceStatus& st : c.status(Millis(3000)))
    for (const client::OpCount& oc : st.counts)
      if (oc.op == "ik") solved += oc.count;
  EXPECT_EQ(solved, static_cast<uint64_t>(n));

  // Affinity: one client stays on one instance; a client that names none reaches the one unaddressed daemon.
  client::Client sticky(spreading(s.domain, client::Spread::affinity));
  ASSERT_TRUE(sticky.wait_for_instances(3, Millis(10000)));
  EXPECT_EQ(per_instance(ik_load(sticky, 60, 4, Millis(3000), [](int) {})).size(), 1u);
  client::Client old(spreading(s.domain, client::Spread::unaddressed));
  ASSERT_TRUE(old.wait_for_service(Millis(10000)));
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(old.ping().ok());
  EXPECT_EQ(old.counters().misrouted, 0u);
  EXPECT_EQ(old.counters().late, 0u);
}

TEST(MultiInstance, AKilledInstanceCostsOnlyCallsPastTheirDeadline) {
  Three s;
  client::Client c(spreading(s.domain, client::Spread::round_robin));
  ASSERT_TRUE(c.wait_for_instances(3, Millis(15000)));
  Clock::time_point killed{};
  const int n = 1500;
  const auto out = ik_load(c, n, 4, Millis(800), [&](int i) {
    if (i == n / 4) {
      s.daemons[1].signal(SIGKILL);
      killed = Clock::now();
    }
    if (i > n / 4) std::this_thread::sleep_for(std::chrono::microseconds(2500));  // spans the failover window
  });
  ASSERT_GT(Clock::now() - killed, std::chrono::seconds(3)) << "the run ended before the failover window";
  int failed = 0, after = 0;
  for (const Outcome& o : out) {
    if (o.result.ok()) continue;
    ++failed;
    EXPECT_EQ(o.result.code, client::Code::timeout) << o.result.message;
    EXPECT_EQ(o.result.instance, s.ids[1]);  // only calls sent to the killed one
    EXPECT_GT(o.sent, killed - Millis(50));
    if (o.sent > killed + Millis(3000)) ++after;
  }
  EXPECT_EQ(after, 0) << "calls failed after the client stopped choosing the killed instance";
  EXPECT_LT(failed, n / 3);
  EXPECT_EQ(c.counters().misrouted, 0u);
}

TEST(MultiInstance, ADrainedInstanceLosesNoCall) {
  Three s;
  client::Client c(spreading(s.domain, client::Spread::round_robin));
  ASSERT_TRUE(c.wait_for_instances(3, Millis(15000)));
  const int n = 900;
  const auto out = ik_load(c, n, 6, Millis(3000), [&](int i) {
    if (i == n / 3) s.daemons[2].signal(SIGTERM);
  });
  for (const Outcome& o : out) EXPECT_TRUE(o.result.ok()) << to_string(o.result.code) << ": " << o.result.message;
  EXPECT_EQ(s.daemons[2].wait(Millis(5000)), 0);
  const client::Counters k = c.counters();
  EXPECT_EQ(k.lost, 0u);
  EXPECT_EQ(k.misrouted, 0u);
  EXPECT_EQ(k.replies, static_cast<uint64_t>(n));
  std::printf("drain: %llu calls re-sent to another instance\n", static_cast<unsigned long long>(k.resent));
}

}  // namespace
