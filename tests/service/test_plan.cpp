// The plan operation without DDS: the engine with a recording sink, and the wire round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "contimo/robot_registry.hpp"
#include "contimo/trajectory.hpp"
#include "contimo_service/engine.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "support/recording_sink.hpp"

namespace contimo::service {
namespace {

using test_support::RecordingSink;
using wire::Code;

contimo_msgs::Request plan_request(uint64_t id, const std::string& robot, const std::string& spec) {
  contimo_msgs::Request r;
  r.client_id("plan-test");
  r.request_id(id);
  wire::fill_plan_request(robot, spec, r);
  return r;
}

//! One request through a started engine; its only reply.
contimo_msgs::Reply ask(const contimo_msgs::Request& r, EngineConfig cfg = {}) {
  RecordingSink sink;
  cfg.workers = 1;
  Engine e(cfg, sink);
  e.start();
  e.submit(contimo_msgs::Request(r), Route());
  auto replies = sink.wait(1);
  e.stop();
  EXPECT_EQ(replies.size(), 1u);
  return replies.empty() ? contimo_msgs::Reply() : replies[0];
}

Code code(const contimo_msgs::Reply& r) { return static_cast<Code>(r.status()); }

const RobotModel& shipped(const std::string& name) {
  static const RobotRegistry reg = RobotRegistry::load_directory(default_robot_dir());
  return *reg.find(name);
}

// CDR paper §4.5: pick-and-place at 0.4 m/s (the README's example).
const char* const kPickAndPlace = R"({"v_max": 0.4, "a_max": 4, "segments": [
  {"pick_and_place": {"pick": [-0.1, 0, -0.225], "place": [0.1, 0.05, -0.225], "lift": 0.04,
                      "dwell_pick": 0.2, "dwell_place": 0.2}}]})";
// README: a planar line into a parallel singularity, refused.
const char* const kSingularLine = R"({"v_max": 0.05, "a_max": 0.2,
  "segments": [{"line": {"from": [0, 0, -0.5], "to": [-0.09, 0, -0.5]}}]})";

void expect_same(const Trajectory& got, const Trajectory& want) {
  EXPECT_EQ(got.status, want.status);
  EXPECT_EQ(got.message, want.message);
  EXPECT_EQ(got.failure, want.failure);
  EXPECT_EQ(got.failed_sample, want.failed_sample);
  EXPECT_EQ(got.failed_time, want.failed_time);
  EXPECT_EQ(got.failed_pose, want.failed_pose);
  EXPECT_EQ(got.duration, want.duration);
  EXPECT_EQ(got.length, want.length);
  ASSERT_EQ(got.samples.size(), want.samples.size());
  for (std::size_t k = 0; k < want.samples.size(); ++k) {  // bit for bit: same solver, same spec
    const TrajectorySample &a = got.samples[k], &b = want.samples[k];
    ASSERT_EQ(a.t, b.t) << k;
    ASSERT_EQ(a.segment, b.segment) << k;
    ASSERT_EQ(a.s, b.s) << k;
    ASSERT_EQ(a.v, b.v) << k;
    ASSERT_EQ(a.a, b.a) << k;
    ASSERT_EQ(a.pose, b.pose) << k;
    ASSERT_EQ(a.actuation, b.actuation) << k;
    ASSERT_EQ(a.actuation_velocity, b.actuation_velocity) << k;
    ASSERT_EQ(a.bending_angle, b.bending_angle) << k;
    ASSERT_EQ(a.singularity, b.singularity) << k;
    ASSERT_EQ(a.det_a_sign, b.det_a_sign) << k;
    ASSERT_EQ(a.det_b_sign, b.det_b_sign) << k;
  }
}

TEST(PlanWire, TrajectoryRoundTripsThroughAReply) {
  const Trajectory ok = plan_trajectory(shipped("cdr"), parse_motion_spec(kPickAndPlace));
  ASSERT_EQ(ok.status, Status::ok) << ok.message;
  ASSERT_GT(ok.samples.size(), 50u);
  contimo_msgs::Reply reply;
  wire::fill_plan_reply(ok, reply);
  EXPECT_EQ(code(reply), Code::ok);
  ASSERT_EQ(reply.plan().size(), 1u);
  expect_same(wire::to_trajectory(reply), ok);

  const Trajectory bad = plan_trajectory(shipped("planar"), parse_motion_spec(kSingularLine));
  ASSERT_EQ(bad.status, Status::singular);
  contimo_msgs::Reply refused;
  wire::fill_plan_reply(bad, refused);
  EXPECT_EQ(code(refused), Code::singular);
  EXPECT_TRUE(refused.plan()[0].samples().empty());
  EXPECT_EQ(refused.plan()[0].check(), static_cast<int32_t>(CheckKind::singular));
  expect_same(wire::to_trajectory(refused), bad);
}

TEST(PlanWire, AReplyWithoutAPlanSectionKeepsItsMessage) {
  contimo_msgs::Reply r;
  r.status(static_cast<int32_t>(Code::overloaded));
  r.message("the request queue is full");
  const Trajectory t = wire::to_trajectory(r);
  EXPECT_EQ(t.status, Status::invalid_request);  // a service status is no solver status
  EXPECT_EQ(t.message, "the request queue is full");
  EXPECT_TRUE(t.samples.empty());
  EXPECT_EQ(t.failure, CheckKind::none);
}

TEST(EnginePlan, AnOkPlanMatchesTheInProcessPlannerSampleForSample) {
  const contimo_msgs::Reply reply = ask(plan_request(3, "cdr", kPickAndPlace));
  ASSERT_EQ(code(reply), Code::ok) << reply.message();
  EXPECT_EQ(reply.request_id(), 3u);
  EXPECT_EQ(reply.op(), contimo_msgs::OP_PLAN);
  EXPECT_GT(reply.solve_time_us(), 0.0);
  expect_same(wire::to_trajectory(reply), plan_trajectory(shipped("cdr"), parse_motion_spec(kPickAndPlace)));
}

TEST(EnginePlan, AnInvalidSpecIsRefusedWithTheParsersMessage) {
  contimo_msgs::Reply r = ask(plan_request(1, "cdr", R"({"v_max": 0.1, "segments": []})"));
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_EQ(r.message(), "plan: spec.a_max: missing key");
  EXPECT_TRUE(r.plan().empty());
  r = ask(plan_request(2, "cdr", "{not json"));
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_THAT(r.message(), ::testing::StartsWith("plan: (spec): not valid JSON"));
  r = ask(plan_request(3, "cdr", R"({"v_max": 0.1, "a_max": 1, "segments": [{"arc": {"centre": [0, 0], "sweep": 1}}]})"));
  EXPECT_EQ(r.message(), "plan: spec.segments[0].arc.radius: missing key");
  r = ask(plan_request(4, "cdr", ""));  // validate(): before any queue
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_THAT(r.message(), ::testing::HasSubstr("motion_spec is empty"));
  r = ask(plan_request(5, "cdr", std::string(wire::max_motion_spec_length + 1, ' ')));
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_THAT(r.message(), ::testing::HasSubstr("more than 65536"));
  r = ask(plan_request(6, "scara", kPickAndPlace));
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_THAT(r.message(), ::testing::StartsWith("plan: unknown robot 'scara'"));
  // A spec the parser takes but the planner refuses: invalid_request from the planner, plan section present.
  r = ask(plan_request(7, "cdr", R"({"v_max": -1, "a_max": 1, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.01, 0, -0.2]}}]})"));
  EXPECT_EQ(code(r), Code::invalid_request);
  ASSERT_EQ(r.plan().size(), 1u);
  EXPECT_EQ(r.plan()[0].check(), static_cast<int32_t>(CheckKind::invalid_spec));
}

TEST(EnginePlan, ARefusedPathGivesTheStatusCheckAndSample) {
  const Trajectory want = plan_trajectory(shipped("planar"), parse_motion_spec(kSingularLine));
  ASSERT_EQ(want.failure, CheckKind::singular);
  ASSERT_GT(want.failed_sample, 0);
  const contimo_msgs::Reply r = ask(plan_request(1, "planar", kSingularLine));
  EXPECT_EQ(code(r), Code::singular);
  ASSERT_EQ(r.plan().size(), 1u);
  EXPECT_EQ(r.plan()[0].check(), static_cast<int32_t>(CheckKind::singular));
  EXPECT_EQ(r.plan()[0].failed_sample(), want.failed_sample);
  EXPECT_TRUE(r.plan()[0].samples().empty());  // no partial trajectory
  EXPECT_THAT(r.message(), ::testing::HasSubstr("singular at sample " + std::to_string(want.failed_sample)));

  // Out of the workspace: unreachable at the first outside sample.
  const char* low = R"({"v_max": 0.4, "a_max": 4, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0, 0, -0.6]}}]})";
  const Trajectory w2 = plan_trajectory(shipped("cdr"), parse_motion_spec(low));
  const contimo_msgs::Reply r2 = ask(plan_request(2, "cdr", low));
  EXPECT_EQ(code(r2), w2.status);
  EXPECT_NE(code(r2), Code::ok);
  expect_same(wire::to_trajectory(r2), w2);
}

TEST(EnginePlan, TheDaemonCapsSamplesPerReply) {
  EngineConfig cfg;
  cfg.max_plan_samples = 100;
  // 2 s at 20 ms: 101 samples, one over the cap; the same at 25 ms: 81, accepted.
  const std::string over = R"({"v_max": 0.01, "a_max": 100, "cycle_time": 0.02,
      "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.02, 0, -0.2]}}]})";
  const contimo_msgs::Reply r = ask(plan_request(1, "cdr", over), cfg);
  EXPECT_EQ(code(r), Code::invalid_request);
  EXPECT_THAT(r.message(), ::testing::HasSubstr("more than the limit of 100"));
  const std::string under = R"({"v_max": 0.01, "a_max": 100, "cycle_time": 0.025,
      "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.02, 0, -0.2]}}]})";
  const contimo_msgs::Reply ok = ask(plan_request(2, "cdr", under), cfg);
  ASSERT_EQ(code(ok), Code::ok) << ok.message();
  EXPECT_LE(ok.plan()[0].samples().size(), 100u);
  // A spec asking for more than the daemon allows gets the daemon's cap, not its own.
  const std::string asks_more = R"({"v_max": 0.01, "a_max": 100, "max_samples": 1000000,
      "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.02, 0, -0.2]}}]})";
  EXPECT_THAT(ask(plan_request(3, "cdr", asks_more), cfg).message(), ::testing::HasSubstr("more than the limit of 100"));
}

// Hostile specs within the 64 KiB bound: each is refused with a reason, fast, and the engine keeps serving.
TEST(EnginePlan, HostileSpecsAreRefusedQuicklyAndTheEngineKeepsServing) {
  RecordingSink sink;
  EngineConfig cfg;
  cfg.workers = 1;
  Engine e(cfg, sink);
  e.start();
  const std::size_t half = wire::max_motion_spec_length / 2;
  std::string many_points = R"({"v_max": 0.4, "a_max": 4, "segments": [{"polyline": [)";
  while (many_points.size() + 40 < wire::max_motion_spec_length) many_points += "[0, 0, -0.2], [0.001, 0, -0.2], ";
  many_points += "[0, 0, -0.2]]}]}";
  const std::vector<std::string> specs = {
      std::string(half, '[') + std::string(half, ']'),  // deep nesting: the parser is not recursive
      std::string(wire::max_motion_spec_length, '{'),
      R"({"v_max": 0.4, "a_max": 4, "segments": [{"circle": {"centre": [0, 0], "radius": 0.05, "third": -0.2, "turns": 1e300}}]})",
      R"({"v_max": 1e-300, "a_max": 4, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}}]})",
      R"({"v_max": 0.4, "a_max": 4, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}, "dwell": 1e308}]})",
      many_points,  // thousands of segments
  };
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < specs.size(); ++i) e.submit(plan_request(i + 1, "cdr", specs[i]), Route());
  e.submit(plan_request(100, "cdr", kPickAndPlace), Route());
  const auto replies = sink.wait(specs.size() + 1);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  ASSERT_EQ(replies.size(), specs.size() + 1);
  for (const auto& r : replies) {
    if (r.request_id() == 100) {
      EXPECT_EQ(code(r), Code::ok) << r.message();
    } else if (r.request_id() == 6) {  // a long zig-zag: planned or refused, but answered
      EXPECT_TRUE(code(r) == Code::ok || code(r) == Code::invalid_request) << r.message();
    } else {
      EXPECT_EQ(code(r), Code::invalid_request) << r.request_id();
      EXPECT_FALSE(r.message().empty());
    }
  }
}

TEST(EnginePlan, APlanPastItsDeadlineIsNeverALateSuccess) {
  EngineConfig cfg;
  cfg.test_solve_delay = std::chrono::milliseconds(30);
  contimo_msgs::Request req = plan_request(1, "cdr", kPickAndPlace);
  req.deadline_ns(5'000'000);  // 5 ms, less than the solve
  const contimo_msgs::Reply r = ask(req, cfg);
  EXPECT_EQ(code(r), Code::deadline_exceeded);
  EXPECT_TRUE(r.plan().empty());
}

TEST(EnginePlan, ATenSecondMotionAt20msFitsOneReplyWithinTheDefaultDeadline) {
  // Just over 10 s of circles at 20 ms (over 500 samples), the brief's bound for one reply.
  const std::string spec = R"({"linking": "continuous", "v_max": 0.05, "a_max": 0.25,
      "segments": [{"circle": {"centre": [0, 0], "radius": 0.05, "third": 0, "turns": 1.6}}]})";
  const Trajectory want = plan_trajectory(shipped("planar"), parse_motion_spec(spec));
  ASSERT_EQ(want.status, Status::ok) << want.message;
  ASSERT_GE(want.samples.size(), 500u);
  const contimo_msgs::Reply r = ask(plan_request(1, "planar", spec));
  ASSERT_EQ(code(r), Code::ok) << r.message();
  expect_same(wire::to_trajectory(r), want);
  EXPECT_LT(contimo_msgs::Reply::getCdrSerializedSize(r), wire::plan_reply_size(want.samples.size()) + 4096);
}

}  // namespace
}  // namespace contimo::service
