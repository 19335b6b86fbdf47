// The kinetostatic model over the service: the wire seam (round trip, validation) and the engine (fake sink).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "contimo/kinetostatic.hpp"
#include "contimo/loaded_robot_model.hpp"
#include "contimo/robot_registry.hpp"
#include "contimo_service/engine.hpp"
#include "contimo_wire/kinetostatic_wire.hpp"
#include "contimo_wire/plan_wire.hpp"
#include "support/recording_sink.hpp"

namespace contimo::service {
namespace {

using ::testing::HasSubstr;
using test_support::RecordingSink;
using wire::Code;

//! How long a test waits for the replies it expects before it fails (kinetostatic solves are the slow ones).
const RecordingSink::Ms kReplyWait(20000);

const Vec3 cdr_target(0.075, 0.0, -0.175);

Load kilogram() {
  Load l;
  l.force = Vec3(0.0, 0.0, -9.81);
  return l;
}

const KinetostaticModel& cdr_model() {
  static const KinetostaticModel m(RobotRegistry::load_directory(default_robot_dir()).find("cdr")->description());
  return m;
}

contimo_msgs::Request kin_ik(uint64_t id, const Vec3& target, const Load& load, const std::string& robot = "cdr",
                             bool shapes = false) {
  contimo_msgs::Request r;
  r.client_id("kin-client");
  r.request_id(id);
  r.robot(robot);
  r.warm_start(false);
  KinetostaticIkRequest q;
  q.target = target;
  q.load = load;
  q.sample_shapes = shapes;
  wire::fill_kinetostatic_ik(q, r);
  return r;
}

Code code(const contimo_msgs::Reply& r) { return static_cast<Code>(r.status()); }

void expect_same(const KinetostaticResult& got, const KinetostaticResult& want) {
  EXPECT_EQ(got.status, want.status);
  EXPECT_EQ(got.message, want.message);
  EXPECT_EQ(got.pose, want.pose);
  EXPECT_EQ(got.actuation, want.actuation);
  EXPECT_EQ(got.bending_angle, want.bending_angle);
  EXPECT_EQ(got.bending_plane, want.bending_plane);
  EXPECT_EQ(got.jacobian, want.jacobian);
  EXPECT_EQ(got.inverse_jacobian, want.inverse_jacobian);
  EXPECT_EQ(got.compliance, want.compliance);
  EXPECT_EQ(got.constraint_moment, want.constraint_moment);
  EXPECT_EQ(got.residual.position, want.residual.position);
  EXPECT_EQ(got.residual.tangent, want.residual.tangent);
  EXPECT_EQ(got.residual.force, want.residual.force);
  EXPECT_EQ(got.iterations, want.iterations);
  EXPECT_EQ(got.load_steps, want.load_steps);
  EXPECT_EQ(got.limit.kind, want.limit.kind);
  EXPECT_EQ(got.limit.value, want.limit.value);
  for (std::size_t i = 0; i < 3; ++i) {
    const TranslatorResult &a = got.translators[i], &b = want.translators[i];
    EXPECT_EQ(a.tip_force, b.tip_force) << i;
    EXPECT_EQ(a.tip_moment, b.tip_moment) << i;
    EXPECT_EQ(a.base_force, b.base_force) << i;
    EXPECT_EQ(a.base_moment, b.base_moment) << i;
    EXPECT_EQ(a.pj_bending, b.pj_bending) << i;
    EXPECT_EQ(a.dj_bending, b.dj_bending) << i;
    EXPECT_EQ(a.shape, b.shape) << i;
  }
}

TEST(KinetostaticWire, ResultRoundTripsThroughTheReply) {
  KinetostaticIkRequest q;
  q.target = cdr_target;
  q.load = kilogram();
  q.sample_shapes = true;
  KinetostaticResult want = cdr_model().ik(q);
  ASSERT_EQ(want.status, Status::ok) << want.message;
  ASSERT_FALSE(want.translators[0].shape.empty());
  want.seed_source = SeedSource::client_cache;
  contimo_msgs::Reply reply;
  wire::fill_reply(want, reply);
  EXPECT_EQ(reply.model(), static_cast<int32_t>(contimo_msgs::MODEL_KINETOSTATIC));
  ASSERT_EQ(reply.kinetostatic().size(), 1u);
  const KinetostaticResult got = wire::to_kinetostatic_result(reply);
  expect_same(got, want);
  EXPECT_EQ(got.seed_source, SeedSource::client_cache);
  // The common fields read as a Solution too (clients that only know constant curvature).
  const Solution s = wire::to_solution(reply);
  EXPECT_EQ(s.actuation, want.actuation);
  EXPECT_EQ(s.residual, want.residual.position);
}

TEST(KinetostaticWire, LoadRoundTripsThroughTheRequest) {
  Load l;
  l.gravity = false;
  l.gravity_direction = Vec3(0.0, 0.6, -0.8);
  l.force = Vec3(1.0, -2.0, 3.0);
  l.moment = Vec3(0.1, 0.2, 0.3);
  KinetostaticFkRequest q;
  q.actuation = Vec3(0.25, 0.4, 0.33);
  q.load = l;
  q.sample_shapes = true;
  contimo_msgs::Request r;
  r.client_id("c");
  r.robot("cdr");
  wire::fill_kinetostatic_fk(q, r);
  EXPECT_FALSE(wire::validate(r).has_value());
  const KinetostaticFkRequest back = wire::to_kinetostatic_fk(r);
  EXPECT_EQ(back.actuation, q.actuation);
  EXPECT_FALSE(back.load.gravity);
  ASSERT_TRUE(back.load.gravity_direction);
  EXPECT_EQ(*back.load.gravity_direction, *l.gravity_direction);
  EXPECT_EQ(back.load.force, l.force);
  EXPECT_EQ(back.load.moment, l.moment);
  EXPECT_TRUE(back.sample_shapes);
}

TEST(KinetostaticWire, BadLoadsAndMisusedFieldsAreRefusedWithTheReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](auto&& edit) {
    contimo_msgs::Request r = kin_ik(1, cdr_target, kilogram());
    edit(r);
    return wire::validate(r).value_or("");
  };
  EXPECT_THAT(with([&](auto& r) { r.load()[0].force()[1] = nan; }), HasSubstr("force has a NaN"));
  EXPECT_THAT(with([&](auto& r) { r.load()[0].moment()[2] = std::numeric_limits<double>::infinity(); }),
              HasSubstr("moment has a NaN"));
  EXPECT_THAT(with([](auto& r) { r.load()[0].gravity_direction({0.0, 0.0, -2.0}); }), HasSubstr("unit vector"));
  EXPECT_THAT(with([](auto& r) { r.load()[0].gravity_direction({0.0, 0.0}); }), HasSubstr("expected 0 or 3"));
  EXPECT_THAT(with([&](auto& r) { r.load()[0].gravity_direction({nan, 0.0, -1.0}); }), HasSubstr("NaN"));
  EXPECT_THAT(with([](auto& r) { r.seed({0.3, 0.3, 0.3}); }), HasSubstr("takes no seed"));
  EXPECT_THAT(with([](auto& r) { r.model(contimo_msgs::MODEL_CONSTANT_CURVATURE); }),
              HasSubstr("a load needs the kinetostatic model"));
  EXPECT_THAT(with([](auto& r) { r.model(static_cast<contimo_msgs::Model>(9)); }), HasSubstr("unknown model"));
  EXPECT_THAT(with([](auto& r) {
                r.op(contimo_msgs::OP_FK);
                r.input_kind(1);
              }),
              HasSubstr("actuation input only"));
  EXPECT_EQ(with([](auto& r) { r.load()[0].gravity_direction({0.0, 0.0, -1.0}); }), "");
  EXPECT_EQ(with([](auto& r) { r.load().clear(); }), "");  // no section: gravity only
}

TEST(KinetostaticWire, APlanRequestCarriesTheModelAndLoadIntoTheSpec) {
  const std::string text = R"({"v_max": 0.05, "a_max": 0.2, "model": "kinetostatic", "load": {"force": [0, 0, -2]},
      "segments": [{"line": {"from": [0.05, 0, -0.2], "to": [0.08, 0.02, -0.19]}}]})";
  contimo_msgs::Request r;
  r.client_id("c");
  r.robot("cdr");
  r.op(contimo_msgs::OP_PLAN);
  r.motion_spec(text);
  MotionSpec spec = parse_motion_spec(text);
  wire::apply_model(r, spec);  // a cc request: the spec's own keys stand
  EXPECT_EQ(spec.model, MotionModel::kinetostatic);
  EXPECT_EQ(spec.load.force, Vec3(0.0, 0.0, -2.0));
  r.model(contimo_msgs::MODEL_KINETOSTATIC);
  EXPECT_FALSE(wire::validate(r).has_value());
  wire::apply_model(r, spec);  // no load section: still the spec's load
  EXPECT_EQ(spec.load.force, Vec3(0.0, 0.0, -2.0));
  Load l = kilogram();
  l.gravity = false;
  wire::fill_load(l, false, r);
  EXPECT_FALSE(wire::validate(r).has_value());
  spec = parse_motion_spec(R"({"v_max": 1, "a_max": 1, "segments": [{"line": {"from": [0,0,-0.2], "to": [0,0,-0.21]}}]})");
  wire::apply_model(r, spec);
  EXPECT_EQ(spec.model, MotionModel::kinetostatic);
  EXPECT_EQ(spec.load.force, l.force);
  EXPECT_FALSE(spec.load.gravity);
}

TEST(KinetostaticEngine, IkOverTheEngineEqualsTheInProcessModel) {
  RecordingSink sink(kReplyWait);
  Engine e(EngineConfig{}, sink);
  e.start();
  e.submit(kin_ik(1, cdr_target, kilogram(), "cdr", true), Route());
  auto replies = sink.wait(1);
  ASSERT_EQ(replies.size(), 1u);
  ASSERT_EQ(code(replies[0]), Code::ok) << replies[0].message();
  EXPECT_EQ(replies[0].model(), static_cast<int32_t>(contimo_msgs::MODEL_KINETOSTATIC));
  KinetostaticIkRequest q;
  q.target = cdr_target;
  q.load = kilogram();
  q.sample_shapes = true;
  const KinetostaticResult want = cdr_model().ik(q);
  const KinetostaticResult got = wire::to_kinetostatic_result(replies[0]);
  expect_same(got, want);
  EXPECT_EQ(got.seed_source, SeedSource::default_seed);
  EXPECT_GT(replies[0].solve_time_us(), 0.0);
  // The load matters: the constant-curvature answer for the same target is a different actuation.
  const Solution cc = RobotRegistry::load_directory(default_robot_dir()).find("cdr")->ik(IkRequest{cdr_target, {}});
  EXPECT_GT((cc.actuation - got.actuation).norm(), 1e-4);
}

TEST(KinetostaticEngine, WarmStartFromTheClientCacheConvergesInFewerIterations) {
  RecordingSink sink(kReplyWait);
  EngineConfig cfg;
  cfg.workers = 1;  // in order: the second request sees the first one's cache entry
  Engine e(cfg, sink);
  e.start();
  const Vec3 next = cdr_target + Vec3(0.002, 0.003, -0.001);
  auto first = kin_ik(1, cdr_target, kilogram());
  first.warm_start(true);
  e.submit(std::move(first), Route());
  auto second = kin_ik(2, next, kilogram());
  second.warm_start(true);
  e.submit(std::move(second), Route());
  auto cold = kin_ik(3, next, kilogram());  // warm start off: the cc seed
  e.submit(std::move(cold), Route());
  auto other = kin_ik(4, next, kilogram());  // another client: no cache entry
  other.warm_start(true);
  other.client_id("someone-else");
  e.submit(std::move(other), Route());
  auto all = sink.wait(4);
  ASSERT_EQ(all.size(), 4u);
  std::map<uint64_t, KinetostaticResult> by_id;
  for (const auto& r : all) {
    ASSERT_EQ(code(r), Code::ok) << r.request_id() << " " << r.message();
    by_id[r.request_id()] = wire::to_kinetostatic_result(r);
  }
  EXPECT_EQ(by_id[1].seed_source, SeedSource::default_seed);
  EXPECT_EQ(by_id[2].seed_source, SeedSource::client_cache);
  EXPECT_EQ(by_id[3].seed_source, SeedSource::default_seed);
  EXPECT_EQ(by_id[4].seed_source, SeedSource::default_seed);
  EXPECT_LT(by_id[2].iterations, by_id[3].iterations);
  EXPECT_LT((by_id[2].actuation - by_id[3].actuation).norm(), 1e-9);  // the same equilibrium either way
  EXPECT_EQ(by_id[3].actuation, by_id[4].actuation);
  // A constant-curvature request of the same client has its own entry (the key carries the model).
  contimo_msgs::Request cc;
  cc.client_id("kin-client");
  cc.request_id(5);
  cc.robot("cdr");
  cc.warm_start(true);
  wire::fill_ik(IkRequest{next, std::nullopt}, cc);
  e.submit(std::move(cc), Route());
  all = sink.wait(5);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(wire::to_solution(all[4]).seed_source, SeedSource::default_seed);
}

// One KinetostaticModel per robot serves every worker (it is immutable): concurrent solves give the same bits as
// sequential in-process ones (a TSan build of this test checks the sharing too).
TEST(KinetostaticEngine, WorkersShareOneModelAndAgreeWithSequentialSolves) {
  RecordingSink sink(kReplyWait);
  EngineConfig cfg;
  cfg.workers = 4;
  Engine e(cfg, sink);
  e.start();
  std::vector<Vec3> targets;
  for (int k = 0; k < 24; ++k)
    targets.push_back(Vec3(0.075 * std::cos(0.26 * k), 0.075 * std::sin(0.26 * k), -0.175 - 0.002 * (k % 5)));
  for (std::size_t k = 0; k < targets.size(); ++k) e.submit(kin_ik(k, targets[k], kilogram()), Route());
  const auto all = sink.wait(targets.size());
  ASSERT_EQ(all.size(), targets.size());
  for (const auto& r : all) {
    KinetostaticIkRequest q;
    q.target = targets[r.request_id()];
    q.load = kilogram();
    const KinetostaticResult want = cdr_model().ik(q);
    ASSERT_EQ(code(r), want.status) << r.request_id() << " " << r.message();
    EXPECT_EQ(wire::to_kinetostatic_result(r).actuation, want.actuation) << r.request_id();
  }
}

TEST(KinetostaticEngine, PlanarAndBadLoadsAreInvalidRequestsAndTheEngineKeepsServing) {
  RecordingSink sink(kReplyWait);
  Engine e(EngineConfig{}, sink);
  e.start();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.submit(kin_ik(1, Vec3(0.0, 0.0, 0.0), Load{}, "planar"), Route());
  Load bad = kilogram();
  bad.force(0) = nan;
  e.submit(kin_ik(2, cdr_target, bad), Route());
  Load tilted = kilogram();
  tilted.gravity_direction = Vec3(0.0, 0.0, -9.81);  // not a unit vector
  e.submit(kin_ik(3, cdr_target, tilted), Route());
  auto far = kin_ik(4, cdr_target, kilogram());
  far.input({nan, 0.0, -0.2});
  e.submit(std::move(far), Route());
  auto all = sink.wait(4);
  ASSERT_EQ(all.size(), 4u);
  std::map<uint64_t, contimo_msgs::Reply> by_id;
  for (const auto& r : all) by_id[r.request_id()] = r;
  for (uint64_t id = 1; id <= 4; ++id) EXPECT_EQ(code(by_id[id]), Code::invalid_request) << id;
  EXPECT_THAT(by_id[1].message(), HasSubstr("CDR only"));
  EXPECT_THAT(by_id[2].message(), HasSubstr("force has a NaN"));
  EXPECT_THAT(by_id[3].message(), HasSubstr("unit vector"));
  EXPECT_THAT(by_id[4].message(), HasSubstr("NaN"));
  e.submit(kin_ik(5, cdr_target, kilogram()), Route());  // still serving
  all = sink.wait(5);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(code(all.back()), Code::ok) << all.back().message();
}

// plan with the kinetostatic model: by the spec's keys or by Request.model/Request.load (which win), the daemon
// answers what plan_loaded_trajectory answers in-process, sample for sample.
TEST(KinetostaticEngine, APlanUnderAPayloadEqualsTheInProcessLoadedPlanner) {
  const std::string cc_text = R"({"v_max": 0.05, "a_max": 0.2,
      "segments": [{"line": {"from": [0.05, 0, -0.2], "to": [0.08, 0.02, -0.19]}}]})";
  const std::string loaded_text = R"({"v_max": 0.05, "a_max": 0.2, "model": "kinetostatic",
      "load": {"force": [0, 0, -9.81]}, "segments": [{"line": {"from": [0.05, 0, -0.2], "to": [0.08, 0.02, -0.19]}}]})";
  RecordingSink sink(kReplyWait);
  EngineConfig cfg;
  cfg.workers = 1;
  Engine e(cfg, sink);
  e.start();
  auto plan = [](uint64_t id, const std::string& robot, const std::string& text) {
    contimo_msgs::Request r;
    r.client_id("kin-client");
    r.request_id(id);
    wire::fill_plan_request(robot, text, r);
    return r;
  };
  e.submit(plan(1, "cdr", loaded_text), Route());  // the spec's keys
  contimo_msgs::Request by_request = plan(2, "cdr", cc_text);
  wire::fill_load(kilogram(), false, by_request);  // Request.model and Request.load
  e.submit(std::move(by_request), Route());
  e.submit(plan(3, "cdr", cc_text), Route());  // constant curvature: the unloaded plan
  e.submit(plan(4, "planar", R"({"v_max": 0.05, "a_max": 0.2, "model": "kinetostatic",
      "segments": [{"line": {"from": [0, 0, 0], "to": [0.01, 0, 0]}}]})"), Route());
  auto all = sink.wait(4);
  ASSERT_EQ(all.size(), 4u);
  std::map<uint64_t, contimo_msgs::Reply> by_id;
  for (const auto& r : all) by_id[r.request_id()] = r;

  const Trajectory want = plan_loaded_trajectory(cdr_model(), parse_motion_spec(loaded_text));
  ASSERT_EQ(want.status, Status::ok) << want.message;
  ASSERT_GT(want.samples.size(), 10u);
  for (uint64_t id : {1, 2}) {
    ASSERT_EQ(code(by_id[id]), Code::ok) << id << " " << by_id[id].message();
    const Trajectory got = wire::to_trajectory(by_id[id]);
    ASSERT_EQ(got.samples.size(), want.samples.size()) << id;
    for (std::size_t k = 0; k < want.samples.size(); ++k) {
      ASSERT_EQ(got.samples[k].pose, want.samples[k].pose) << id << " " << k;
      ASSERT_EQ(got.samples[k].actuation, want.samples[k].actuation) << id << " " << k;
      ASSERT_EQ(got.samples[k].singularity, want.samples[k].singularity) << id << " " << k;
    }
  }
  // The payload shows: the unloaded plan drives the same path with other actuator positions.
  ASSERT_EQ(code(by_id[3]), Code::ok) << by_id[3].message();
  const Trajectory unloaded = wire::to_trajectory(by_id[3]);
  ASSERT_EQ(unloaded.samples.size(), want.samples.size());
  EXPECT_GT((unloaded.samples[0].actuation - want.samples[0].actuation).norm(), 1e-4);
  // A planar robot has no kinetostatic model: refused with the planner's reason, not an internal error.
  EXPECT_EQ(code(by_id[4]), Code::invalid_request);
  EXPECT_THAT(by_id[4].message(), HasSubstr("CDR only"));
}

}  // namespace
}  // namespace contimo::service
