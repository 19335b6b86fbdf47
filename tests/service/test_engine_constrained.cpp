// Constrained IK and workspace jobs through the Engine with a recording sink (no DDS). Constrained solves go
// to real contimo-ipopt-worker processes; this test process runs Ipopt itself only for the reference answers
// (one thread at a time, in ConstrainedIk's own lock).
#include <gtest/gtest.h>

#include "contimo/constrained_ik.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_service/engine.hpp"
#include "contimo_wire/constrained_wire.hpp"
#include "contimo_wire/job_wire.hpp"
#include "support/recording_sink.hpp"

namespace contimo::service {
namespace {

using wire::Code;
double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
using Ms = std::chrono::milliseconds;

using test_support::RecordingSink;
using Received = RecordingSink::Received;

EngineConfig config(int ipopt_workers = 1, bool faults = false) {
  EngineConfig c;
  c.workers = 1;
  c.ipopt_workers = ipopt_workers;
  c.allow_fault_injection = faults;
  return c;
}

contimo_msgs::Request constrained(uint64_t id, const std::string& robot, Vec3 target, int32_t policy,
                                  const std::string& fault = "", uint64_t deadline_ms = 0) {
  contimo_msgs::Request r;
  r.client_id("test-client");
  r.request_id(id);
  r.robot(robot);
  r.warm_start(false);
  r.deadline_ns(deadline_ms * 1000000u);
  wire::fill_ik(IkRequest{target, std::nullopt}, r);
  contimo_msgs::ConstrainedSpec c;
  c.policy(policy);
  c.fault(fault);
  r.constrained({c});
  return r;
}

Code code(const contimo_msgs::Reply& r) { return static_cast<Code>(r.status()); }

const Vec3 cdr_outside(0.4, 0.0, -0.175);  // far beyond the sliders' reach
const Vec3 cdr_inside(0.075, 0.0, -0.175);
const Vec3 planar_outside(0.2, 0.0, 0.0);

ConstrainedIkResult reference(const std::string& robot, Vec3 target, ConstrainedPolicy policy) {
  static const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  ConstrainedIkRequest q;
  q.target = target;
  q.policy = policy;
  return ConstrainedIk(*reg.find(robot)).solve(q);
}

void expect_same(const ConstrainedIkResult& got, const ConstrainedIkResult& want) {
  EXPECT_EQ(got.solution.status, want.solution.status) << got.solution.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got.solution.pose(k), want.solution.pose(k), 1e-12);
    EXPECT_NEAR(got.solution.actuation(k), want.solution.actuation(k), 1e-12);
  }
  EXPECT_NEAR(got.distance, want.distance, 1e-12);
  EXPECT_EQ(got.used_ipopt(), want.used_ipopt());
  ASSERT_EQ(got.active.size(), want.active.size());
  for (std::size_t i = 0; i < got.active.size(); ++i) EXPECT_EQ(got.active[i].name, want.active[i].name);
}

TEST(EngineConstrained, ThroughThePoolEqualsTheInProcessAnswerWithNearestFeasibleOnTheWire) {
  RecordingSink sink;
  Engine e(config(2), sink);
  e.start();
  e.submit(constrained(1, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS), Route());
  e.submit(constrained(2, "planar", planar_outside, contimo_msgs::IK_CONSTRAINED_FALLBACK), Route());
  auto a = sink.reply_to(1), b = sink.reply_to(2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(code(a->reply), Code::nearest_feasible) << a->reply.message();
  ASSERT_EQ(a->reply.constrained().size(), 1u);
  EXPECT_FALSE(a->reply.constrained()[0].active().empty());
  EXPECT_GT(a->reply.constrained()[0].distance(), 0.01);
  EXPECT_TRUE(a->reply.constrained()[0].used_ipopt());
  expect_same(wire::to_constrained_result(a->reply), reference("cdr", cdr_outside, ConstrainedPolicy::always));
  expect_same(wire::to_constrained_result(b->reply), reference("planar", planar_outside, ConstrainedPolicy::fallback));
  EXPECT_EQ(e.ipopt_workers(), 2);
  EXPECT_EQ(e.ipopt_restarts(), 0u);
}

TEST(EngineConstrained, FallbackOnAnInteriorTargetIsNewtonsAnswerWithoutIpopt) {
  RecordingSink sink;
  Engine e(config(1), sink);
  e.start();
  e.submit(constrained(1, "cdr", cdr_inside, contimo_msgs::IK_CONSTRAINED_FALLBACK), Route());
  auto a = sink.reply_to(1);
  ASSERT_TRUE(a);
  EXPECT_EQ(code(a->reply), Code::ok);
  const ConstrainedIkResult got = wire::to_constrained_result(a->reply);
  EXPECT_FALSE(got.used_ipopt());
  expect_same(got, reference("cdr", cdr_inside, ConstrainedPolicy::fallback));
}

TEST(EngineConstrained, WarmStartFromTheClientsPreviousAnswer) {
  RecordingSink sink;
  Engine e(config(1), sink);
  e.start();
  auto first = constrained(1, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS);
  first.warm_start(true);
  e.submit(std::move(first), Route());
  ASSERT_TRUE(sink.reply_to(1));
  auto second = constrained(2, "cdr", cdr_outside + Vec3(0.0, 0.001, 0.0), contimo_msgs::IK_CONSTRAINED_ALWAYS);
  second.warm_start(true);
  e.submit(std::move(second), Route());
  auto b = sink.reply_to(2);
  ASSERT_TRUE(b);
  EXPECT_EQ(code(b->reply), Code::nearest_feasible) << b->reply.message();
  EXPECT_EQ(b->reply.seed_source(), static_cast<int32_t>(SeedSource::client_cache));
  const ConstrainedIkResult want = reference("cdr", cdr_outside + Vec3(0.0, 0.001, 0.0), ConstrainedPolicy::always);
  EXPECT_NEAR(b->reply.constrained()[0].distance(), want.distance, 1e-6);
}

TEST(EngineConstrained, RefusedWithoutWorkersAndFaultsRefusedWithoutTheFlag) {
  RecordingSink sink;
  Engine off(config(0), sink);
  off.start();
  off.submit(constrained(1, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS), Route());
  auto a = sink.reply_to(1);
  ASSERT_TRUE(a);
  EXPECT_EQ(code(a->reply), Code::invalid_request);
  EXPECT_NE(a->reply.message().find("--ipopt-workers 0"), std::string::npos) << a->reply.message();
  Engine on(config(1, false), sink);
  on.start();
  on.submit(constrained(2, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS, "crash"), Route());
  auto b = sink.reply_to(2);
  ASSERT_TRUE(b);
  EXPECT_EQ(code(b->reply), Code::invalid_request);
  EXPECT_EQ(on.ipopt_restarts(), 0u);
  auto bad = constrained(3, "cdr", cdr_outside, 7);
  on.submit(std::move(bad), Route());
  auto c = sink.reply_to(3);
  ASSERT_TRUE(c);
  EXPECT_EQ(code(c->reply), Code::invalid_request);
}

TEST(EngineConstrained, EachFaultCostsOneRequestAndTheWorkerIsReplaced) {
  RecordingSink sink;
  Engine e(config(1, true), sink);
  e.start();
  struct Case {
    const char* fault;
    Code want;
  } cases[] = {{"crash", Code::internal}, {"hang", Code::deadline_exceeded}, {"exit0", Code::internal},
               {"garbage", Code::internal}};
  uint64_t id = 1, restarts = 0;
  for (const Case& c : cases) {
    e.submit(constrained(id, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS, c.fault, 400), Route());
    auto bad = sink.reply_to(id++);
    ASSERT_TRUE(bad) << c.fault;
    EXPECT_EQ(code(bad->reply), c.want) << c.fault << ": " << bad->reply.message();
    EXPECT_EQ(e.ipopt_restarts(), ++restarts) << c.fault;
    e.submit(constrained(id, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS), Route());
    auto good = sink.reply_to(id++);
    ASSERT_TRUE(good) << c.fault;
    EXPECT_EQ(code(good->reply), Code::nearest_feasible) << c.fault << ": " << good->reply.message();
  }
}

// A hung constrained solve holds only a constrained-lane thread: ik and ping on the solver workers go on.
TEST(EngineConstrained, AHungConstrainedSolveDoesNotStarvePingOrIk) {
  RecordingSink sink;
  Engine e(config(1, true), sink);
  e.start();
  e.submit(constrained(1, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS, "hang", 3000), Route());
  std::this_thread::sleep_for(Ms(50));  // the hang is in the worker now
  const auto t0 = Clock::now();
  contimo_msgs::Request ping;
  ping.client_id("test-client");
  ping.request_id(2);
  ping.op(contimo_msgs::OP_PING);
  e.submit(std::move(ping), Route());
  auto ik = constrained(3, "cdr", cdr_inside, contimo_msgs::IK_NEWTON);
  e.submit(std::move(ik), Route());
  auto p = sink.reply_to(2, Ms(1000)), k = sink.reply_to(3, Ms(1000));
  ASSERT_TRUE(p && k);
  EXPECT_EQ(code(p->reply), Code::ok);
  EXPECT_EQ(code(k->reply), Code::ok);
  EXPECT_LT(ms_between(t0, k->at), 500.0);
  EXPECT_FALSE(sink.reply_to(1, Ms(0)));  // still hanging
  e.stop();  // waits for the hang's deadline at most
}

// The constrained queue is bounded on its own: beyond it, overloaded at once; a queued request whose deadline
// passes behind a hung worker gets deadline_exceeded, never a late answer.
TEST(EngineConstrained, TheConstrainedQueueIsBoundedAndDeadlinesHold) {
  RecordingSink sink;
  EngineConfig c = config(1, true);
  c.constrained_queue_capacity = 1;
  Engine e(c, sink);
  e.start();
  e.submit(constrained(1, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS, "hang", 600), Route());
  std::this_thread::sleep_for(Ms(50));  // taken by the lane thread: the queue is empty again
  e.submit(constrained(2, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS, "", 300), Route());
  e.submit(constrained(3, "cdr", cdr_outside, contimo_msgs::IK_CONSTRAINED_ALWAYS), Route());
  auto over = sink.reply_to(3, Ms(200));
  ASSERT_TRUE(over);
  EXPECT_EQ(code(over->reply), Code::overloaded) << over->reply.message();
  auto hung = sink.reply_to(1), queued = sink.reply_to(2);
  ASSERT_TRUE(hung && queued);
  EXPECT_EQ(code(hung->reply), Code::deadline_exceeded);
  EXPECT_EQ(code(queued->reply), Code::deadline_exceeded) << queued->reply.message();
}

// ---- jobs ----

contimo_msgs::Request job_start(uint64_t id, const std::string& robot, double resolution) {
  contimo_msgs::Request r;
  r.client_id("test-client");
  r.request_id(id);
  r.op(contimo_msgs::OP_JOB_START);
  r.robot(robot);
  contimo_msgs::JobGoal g;
  g.kind(contimo_msgs::JOB_WORKSPACE);
  g.resolution(resolution);
  r.job({g});
  return r;
}

contimo_msgs::Request job_op(uint64_t id, contimo_msgs::Operation op, uint64_t job) {
  contimo_msgs::Request r;
  r.client_id("test-client");
  r.request_id(id);
  r.op(op);
  r.job_id(job);
  return r;
}

bool terminal_feedback(const contimo_msgs::Reply& r, uint64_t job) {
  return r.op() == contimo_msgs::OP_JOB_FEEDBACK && !r.job().empty() && r.job()[0].job_id() == job &&
         r.job()[0].state() != contimo_msgs::JOB_RUNNING;
}

TEST(EngineJobs, APlanarWorkspaceJobCompletesAndItsResultIsCollectable) {
  RecordingSink sink;
  EngineConfig c = config(0);
  Engine e(c, sink);
  e.start();
  e.submit(job_start(1, "planar", 0.004), Route());
  auto started = sink.reply_to(1);
  ASSERT_TRUE(started);
  ASSERT_EQ(code(started->reply), Code::ok) << started->reply.message();
  const uint64_t job = started->reply.job()[0].job_id();
  EXPECT_NE(job, 0u);
  ASSERT_TRUE(sink.wait_for([&](const contimo_msgs::Reply& r) { return terminal_feedback(r, job); }));
  e.submit(job_op(2, contimo_msgs::OP_JOB_RESULT, job), Route());
  auto res = sink.reply_to(2);
  ASSERT_TRUE(res);
  ASSERT_EQ(code(res->reply), Code::ok) << res->reply.message();
  ASSERT_EQ(res->reply.job()[0].state(), contimo_msgs::JOB_COMPLETED);
  ASSERT_EQ(res->reply.job()[0].workspace().size(), 1u);
  const auto w = wire::from_msg(res->reply.job()[0].workspace()[0]);
  ASSERT_TRUE(w);
  // The same cells as the analysis in this process.
  const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  WorkspaceRequest q;
  q.resolution = 0.004;
  const WorkspaceResult want = analyse_workspace(*reg.find("planar"), q);
  EXPECT_EQ(w->count, want.count);
  EXPECT_EQ(w->inside, want.inside);
  EXPECT_DOUBLE_EQ(w->measure, want.measure);
  EXPECT_EQ(e.jobs_kept(), 1);
  EXPECT_EQ(e.jobs_running(), 0);
}

// Found while writing tests/fuzz/fuzz_reply.cpp: the cell product wrapped (2^30 x 2^30 x 16 = 2^64 -> 0), so empty
// bits passed the size check and from_msg returned a 2^30 x 2^30 x 16 grid whose `inside` was empty (a client
// indexing its cells, as the CLI's workspace output does, read past it).
TEST(JobWire, ACellProductPastSixtyFourBitsIsRefused) {
  contimo_msgs::WorkspaceResultMsg m;
  m.cells({1 << 30, 1 << 30, 16});
  m.count(0);
  EXPECT_FALSE(wire::from_msg(m));
  m.cells({2147483647, 2147483647, 2147483647});
  EXPECT_FALSE(wire::from_msg(m));
  m.cells({4, 3, 2});  // still decoded: 24 cells in 3 bytes
  m.inside_bits({0x01, 0x00, 0x80});
  m.count(2);
  const auto w = wire::from_msg(m);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->inside.size(), 24u);
  EXPECT_TRUE(w->at(0, 0, 0) && w->at(3, 2, 1));
}

// A CDR job at 2.5 mm (80 M cells, above the default limit) runs for seconds here: feedback at least once a
// second, and a cancel stops it within 100 ms. (5 mm takes about a second since the fast cell method.)
TEST(EngineJobs, FeedbackEverySecondAndCancelWithin100ms) {
  RecordingSink sink;
  EngineConfig c = config(0);
  c.jobs.max_cells = 100'000'000;
  Engine e(c, sink);
  e.start();
  e.submit(job_start(1, "cdr", 0.0025), Route());
  auto started = sink.reply_to(1);
  ASSERT_TRUE(started);
  ASSERT_EQ(code(started->reply), Code::ok) << started->reply.message();
  const uint64_t job = started->reply.job()[0].job_id();
  std::this_thread::sleep_for(Ms(2200));
  const auto t_cancel = Clock::now();
  e.submit(job_op(2, contimo_msgs::OP_JOB_CANCEL, job), Route());
  auto ack = sink.reply_to(2);
  auto end = sink.wait_for([&](const contimo_msgs::Reply& r) { return terminal_feedback(r, job); }, Ms(2000));
  ASSERT_TRUE(ack && end);
  EXPECT_EQ(code(ack->reply), Code::ok);
  EXPECT_EQ(end->reply.job()[0].state(), contimo_msgs::JOB_CANCELLED) << "completed before the cancel?";
  const double cancel_ms = ms_between(t_cancel, end->at);
  std::printf("cancel acknowledged by the final feedback after %.1f ms\n", cancel_ms);
  EXPECT_LT(cancel_ms, 100.0);
  // Feedback gaps while running: never more than a second.
  Clock::time_point last = started->at;
  int feedback = 0;
  for (const Received& r : sink.all()) {
    if (r.reply.op() != contimo_msgs::OP_JOB_FEEDBACK || r.at > t_cancel) continue;
    ++feedback;
    EXPECT_LT(std::chrono::duration<double>(r.at - last).count(), 1.0);
    last = r.at;
  }
  EXPECT_GE(feedback, 3);
  EXPECT_LT(std::chrono::duration<double>(t_cancel - last).count(), 1.0);
  e.submit(job_op(3, contimo_msgs::OP_JOB_RESULT, job), Route());
  auto res = sink.reply_to(3);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->reply.job()[0].state(), contimo_msgs::JOB_CANCELLED);
  EXPECT_TRUE(res->reply.job()[0].workspace().empty());
}

// The coarsest-resolution hint of a refused grid is itself accepted (it was once just too fine), for both robots.
TEST(EngineJobs, TheResolutionHintOfATooFineGridIsAccepted) {
  RecordingSink sink;
  EngineConfig c = config(0);
  c.jobs.max_cells = 200000;
  Engine e(c, sink);
  e.start();
  uint64_t id = 1;
  for (const char* robot : {"cdr", "planar"}) {
    e.submit(job_start(id, robot, 0.0005), Route());
    auto fine = sink.reply_to(id++);
    ASSERT_TRUE(fine);
    ASSERT_EQ(code(fine->reply), Code::invalid_request);
    const std::string m = fine->reply.message();
    const auto at = m.find("at least ");
    ASSERT_NE(at, std::string::npos) << m;
    const double hint = std::stod(m.substr(at + 9));
    e.submit(job_start(id, robot, hint), Route());
    auto hinted = sink.reply_to(id++);
    ASSERT_TRUE(hinted);
    ASSERT_EQ(code(hinted->reply), Code::ok) << robot << " at the hinted " << hint << " m: " << hinted->reply.message();
    const uint64_t job = hinted->reply.job()[0].job_id();
    e.submit(job_op(id++, contimo_msgs::OP_JOB_CANCEL, job), Route());
    ASSERT_TRUE(sink.wait_for([&](const contimo_msgs::Reply& r) { return terminal_feedback(r, job); }));
  }
}

TEST(EngineJobs, LimitsUnknownAndExpiredIds) {
  RecordingSink sink;
  EngineConfig c = config(0);
  c.jobs.ttl = Ms(200);
  c.jobs.max_running = 1;
  Engine e(c, sink);
  e.start();
  // Too fine a grid: refused at once with the coarsest resolution that would do.
  e.submit(job_start(1, "cdr", 0.0005), Route());
  auto fine = sink.reply_to(1);
  ASSERT_TRUE(fine);
  EXPECT_EQ(code(fine->reply), Code::invalid_request);
  EXPECT_NE(fine->reply.message().find("cells"), std::string::npos) << fine->reply.message();
  // One running at a time.
  e.submit(job_start(2, "cdr", 0.005), Route());
  e.submit(job_start(3, "cdr", 0.005), Route());
  auto a = sink.reply_to(2), b = sink.reply_to(3);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(code(a->reply), Code::ok);
  EXPECT_EQ(code(b->reply), Code::overloaded) << b->reply.message();
  const uint64_t job = a->reply.job()[0].job_id();
  e.submit(job_op(4, contimo_msgs::OP_JOB_CANCEL, job), Route());
  ASSERT_TRUE(sink.wait_for([&](const contimo_msgs::Reply& r) { return terminal_feedback(r, job); }));
  // Unknown id.
  e.submit(job_op(5, contimo_msgs::OP_JOB_RESULT, job ^ 1), Route());
  auto unknown = sink.reply_to(5);
  ASSERT_TRUE(unknown);
  EXPECT_EQ(code(unknown->reply), Code::invalid_request);
  // Kept, then expired after the TTL.
  e.submit(job_op(6, contimo_msgs::OP_JOB_RESULT, job), Route());
  auto kept = sink.reply_to(6);
  ASSERT_TRUE(kept);
  EXPECT_EQ(code(kept->reply), Code::ok);
  std::this_thread::sleep_for(Ms(300));
  e.expire_caches();
  EXPECT_EQ(e.jobs_kept(), 0);
  e.submit(job_op(7, contimo_msgs::OP_JOB_RESULT, job), Route());
  auto expired = sink.reply_to(7);
  ASSERT_TRUE(expired);
  EXPECT_EQ(code(expired->reply), Code::invalid_request);
  EXPECT_NE(expired->reply.message().find("unknown or expired"), std::string::npos);
  // Bad goals.
  auto bad = job_start(8, "cdr", std::numeric_limits<double>::quiet_NaN());
  e.submit(std::move(bad), Route());
  auto nan = sink.reply_to(8);
  ASSERT_TRUE(nan);
  EXPECT_EQ(code(nan->reply), Code::invalid_request);
}

TEST(EngineJobs, StopCancelsARunningJob) {
  RecordingSink sink;
  Engine e(config(0), sink);
  e.start();
  e.submit(job_start(1, "cdr", 0.005), Route());
  auto started = sink.reply_to(1);
  ASSERT_TRUE(started && code(started->reply) == Code::ok);
  const uint64_t job = started->reply.job()[0].job_id();
  const auto t0 = Clock::now();
  e.stop();
  EXPECT_LT(ms_between(t0, Clock::now()), 1000.0);
  auto end = sink.wait_for([&](const contimo_msgs::Reply& r) { return terminal_feedback(r, job); }, Ms(0));
  ASSERT_TRUE(end);
  EXPECT_EQ(end->reply.job()[0].state(), contimo_msgs::JOB_CANCELLED);
}

}  // namespace
}  // namespace contimo::service
