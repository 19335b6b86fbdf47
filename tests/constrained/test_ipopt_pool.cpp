// The isolated pool: parallel solves across worker processes, and every fault the issue names injected into
// a worker (SIGSEGV, hang past the deadline, exit 0 mid-request, garbage). This process never runs Ipopt.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

#include "contimo_pool/ipopt_pool.hpp"

namespace contimo::pool {
namespace {

using namespace std::chrono_literals;

PoolConfig config(int workers, bool faults) {
  PoolConfig c;
  c.workers = workers;
  c.robot_dir = CONTIMO_SOURCE_ROBOT_DIR;
  c.allow_fault_injection = faults;
  return c;
}

struct Job {
  std::string robot;
  Vec3 target;
};
// Targets out of reach, so Ipopt really runs (fallback policy would skip it for reachable ones).
std::vector<Job> jobs() {
  std::vector<Job> out;
  for (int k = 0; k < 6; ++k) {
    out.push_back({"cdr", Vec3(0.38 + 0.01 * k, 0.02 * k, -0.175)});
    out.push_back({"planar", Vec3(0.15 + 0.01 * k, -0.01 * k, 0.1)});
  }
  return out;
}

ConstrainedIkRequest request(const Vec3& target) {
  ConstrainedIkRequest r;
  r.target = target;
  return r;
}

Clock::time_point in(std::chrono::milliseconds d) { return Clock::now() + d; }

TEST(IpoptPool, ConcurrentSolvesFromSeveralThreadsAllSucceedAndMatchSequentialOnes) {
  IpoptPool pool(config(2, false));
  const std::vector<Job> js = jobs();
  std::vector<Vec3> expected;
  for (const Job& j : js) {
    const PoolReply r = pool.solve(j.robot, request(j.target), in(5000ms));
    ASSERT_EQ(r.status, Status::ok) << r.message;
    ASSERT_EQ(r.result.solution.status, Status::nearest_feasible) << r.result.solution.message;
    expected.push_back(r.result.solution.actuation);
  }
  std::atomic<int> good{0}, total{0};
  std::vector<std::thread> clients;
  for (int t = 0; t < 4; ++t)
    clients.emplace_back([&, t] {
      for (std::size_t k = 0; k < js.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(3 * t)) % js.size();
        // A generous deadline: this test is about concurrency, not speed (under ASan a solve takes ~0.5 s and
        // each request may queue behind others); a worker that hangs still fails it (restart, not ok).
        const PoolReply r = pool.solve(js[i].robot, request(js[i].target), in(30000ms));
        ++total;
        good += r.status == Status::ok && r.result.solution.actuation == expected[i];
      }
    });
  for (std::thread& c : clients) c.join();
  EXPECT_EQ(good.load(), total.load());
  EXPECT_EQ(pool.restarts(), 0u);
}

TEST(IpoptPool, SeveralClientProcessesEachWithTheirOwnPoolSolveAtOnce) {
  std::vector<pid_t> children;
  for (int c = 0; c < 3; ++c) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int bad = 0;
      {
        IpoptPool pool(config(1, false));
        for (const Job& j : jobs()) bad += pool.solve(j.robot, request(j.target), in(10000ms)).status != Status::ok;
      }
      ::_exit(bad == 0 ? 0 : 1);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int st = 0;
    ASSERT_EQ(::waitpid(pid, &st, 0), pid);
    EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  }
}

struct Fault {
  const char* name;
  Status status;
  std::uint64_t PoolCounters::*counter;
};

class PoolFault : public ::testing::TestWithParam<Fault> {};

TEST_P(PoolFault, IsDetectedReplacedCountedAndLeavesOtherRequestsAlone) {
  const Fault f = GetParam();
  IpoptPool pool(config(2, true));
  std::atomic<bool> done{false};
  std::atomic<int> others_ok{0}, others{0};
  // Another client keeps solving on the other worker while the fault happens.
  std::thread other([&] {
    while (!done) {
      const PoolReply r = pool.solve("cdr", request(Vec3(0.4, 0.0, -0.175)), in(10000ms));
      ++others;
      others_ok += r.status == Status::ok && r.result.solution.status == Status::nearest_feasible;
    }
  });
  std::this_thread::sleep_for(20ms);
  const auto t0 = Clock::now();
  const PoolReply bad = pool.solve("cdr", request(Vec3(0.4, 0.0, -0.175)), in(400ms), f.name);
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(bad.status, f.status) << bad.message;
  if (f.status == Status::deadline_exceeded) {
    EXPECT_LT(took, 0.4 + 1.5);  // the deadline, then kill and respawn (slow on a loaded machine)
  }
  // The pool is whole again: the next requests succeed.
  for (int k = 0; k < 3; ++k) {
    const PoolReply r = pool.solve("planar", request(Vec3(0.2, 0.0, 0.0)), in(10000ms));
    EXPECT_EQ(r.status, Status::ok) << r.message;
  }
  done = true;
  other.join();
  EXPECT_EQ(others_ok.load(), others.load());
  EXPECT_GT(others.load(), 0);
  const PoolCounters c = pool.counters();
  EXPECT_EQ(c.restarts, 1u);
  EXPECT_EQ(c.*(f.counter), 1u);
  for (int pid : pool.pids()) EXPECT_GT(pid, 0);
}

INSTANTIATE_TEST_SUITE_P(Injected, PoolFault,
                         ::testing::Values(Fault{"crash", Status::internal, &PoolCounters::crashes},
                                           Fault{"exit0", Status::internal, &PoolCounters::exits},
                                           Fault{"hang", Status::deadline_exceeded, &PoolCounters::hangs},
                                           Fault{"garbage", Status::internal, &PoolCounters::bad_replies}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(IpoptPool, AWorkerKilledWhileIdleIsReplacedBeforeItsNextRequest) {
  IpoptPool pool(config(1, false));
  const int old = pool.pids().at(0);
  ::kill(old, SIGKILL);
  std::this_thread::sleep_for(50ms);
  const PoolReply r = pool.solve("cdr", request(Vec3(0.4, 0.0, -0.175)), in(10000ms));
  EXPECT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(pool.restarts(), 1u);
  EXPECT_NE(pool.pids().at(0), old);
}

TEST(IpoptPool, FaultRequestsAreIgnoredUnlessInjectionIsAllowed) {
  IpoptPool pool(config(1, false));
  const PoolReply r = pool.solve("cdr", request(Vec3(0.4, 0.0, -0.175)), in(10000ms), "crash");
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_EQ(pool.restarts(), 0u);
}

TEST(IpoptPool, UnknownRobotIsAnInvalidRequestNotAFault) {
  IpoptPool pool(config(1, false));
  const PoolReply r = pool.solve("hexapod", request(Vec3::Zero()), in(10000ms));
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.result.solution.status, Status::invalid_request);
  EXPECT_THAT(r.result.solution.message, ::testing::HasSubstr("unknown robot"));
}

TEST(IpoptPool, NoFreeWorkerBeforeTheDeadlineIsDeadlineExceeded) {
  IpoptPool pool(config(1, true));
  std::thread hog([&] { pool.solve("cdr", request(Vec3(0.4, 0, -0.175)), in(600ms), "hang"); });
  std::this_thread::sleep_for(100ms);
  const PoolReply r = pool.solve("cdr", request(Vec3(0.4, 0, -0.175)), in(200ms));
  EXPECT_EQ(r.status, Status::deadline_exceeded);
  hog.join();
}

}  // namespace
}  // namespace contimo::pool
