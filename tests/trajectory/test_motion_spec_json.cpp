// motion_spec_to_json: parse_motion_spec reads back an equal spec, for random specs of every segment kind and
// every optional field (doubles exactly), so a spec built in code plans the same after a trip over the wire.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "contimo_test/robots.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {
namespace {

void expect_equal(const MotionSpec& a, const MotionSpec& b, const std::string& json) {
  ASSERT_EQ(a.segments.size(), b.segments.size()) << json;
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const Segment &x = a.segments[i], &y = b.segments[i];
    ASSERT_EQ(x.kind, y.kind) << i << " " << json;
    ASSERT_EQ(x.start, y.start) << i << " " << json;
    ASSERT_EQ(x.end, y.end) << i << " " << json;
    ASSERT_EQ(x.centre, y.centre) << i << " " << json;
    ASSERT_EQ(x.radius, y.radius) << i << " " << json;
    ASSERT_EQ(x.start_angle, y.start_angle) << i << " " << json;
    ASSERT_EQ(x.sweep, y.sweep) << i << " " << json;
    ASSERT_EQ(x.dwell_after, y.dwell_after) << i << " " << json;
  }
  ASSERT_EQ(a.linking, b.linking) << json;
  ASSERT_EQ(a.v_max, b.v_max) << json;
  ASSERT_EQ(a.a_max, b.a_max) << json;
  ASSERT_EQ(a.d_max, b.d_max) << json;
  ASSERT_EQ(a.cycle_time, b.cycle_time) << json;
  ASSERT_EQ(a.actuator_velocity_limit, b.actuator_velocity_limit) << json;
  ASSERT_EQ(a.rotation_radius, b.rotation_radius) << json;
  ASSERT_EQ(a.seed, b.seed) << json;
  ASSERT_EQ(a.max_samples, b.max_samples) << json;
  ASSERT_EQ(a.model, b.model) << json;
  ASSERT_EQ(a.load.force, b.load.force) << json;
  ASSERT_EQ(a.load.moment, b.load.moment) << json;
  ASSERT_EQ(a.load.gravity, b.load.gravity) << json;
  ASSERT_EQ(a.load.gravity_direction, b.load.gravity_direction) << json;
}

MotionSpec random_spec(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(1e-6, 10.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 5), count(1, 6);
  auto v3 = [&] { return Vec3(u(rng), u(rng), u(rng) * 1e-3); };
  auto maybe = [&] { return unit(rng) < 0.5; };
  MotionSpec s;
  for (int n = count(rng); n > 0; --n) {
    switch (kind(rng)) {
      case 0: s.segments.push_back(line(v3(), v3())); break;
      case 1: s.segments.push_back(arc({u(rng), u(rng)}, pos(rng), u(rng) * 7, u(rng) * 20, u(rng), u(rng))); break;
      case 2: s.segments.push_back(actuator_move(v3(), v3())); break;
      case 3: for (const Segment& g : rectangle(v3(), u(rng), u(rng))) s.segments.push_back(g); break;
      case 4: for (const Segment& g : pick_and_place(v3(), v3(), pos(rng), unit(rng), unit(rng))) s.segments.push_back(g); break;
      default: s.segments.push_back(line(Vec3(1.0 / 3.0, 2.0 / 3.0, 1e-300), Vec3(-0.0, 5e-324, 1e300))); break;  // awkward doubles
    }
    if (maybe()) s.segments.back().dwell_after = unit(rng) * 3;
  }
  s.linking = maybe() ? Linking::continuous : Linking::rest_to_rest;
  s.v_max = pos(rng);
  s.a_max = pos(rng);
  if (maybe()) s.d_max = pos(rng);
  s.cycle_time = pos(rng) * 1e-2;
  if (maybe()) s.actuator_velocity_limit = Vec3(pos(rng), pos(rng), pos(rng));
  if (maybe()) s.rotation_radius = pos(rng);
  if (maybe()) s.seed = v3();
  if (maybe()) s.max_samples = 1 + static_cast<std::size_t>(unit(rng) * 1e6);
  if (maybe()) {  // a plan under a payload (the kinetostatic model's keys)
    s.model = MotionModel::kinetostatic;
    s.load.force = v3() * 100.0;
    s.load.moment = v3();
    s.load.gravity = maybe();
    if (maybe()) s.load.gravity_direction = Vec3(u(rng), u(rng), u(rng) - 2.0).normalized();
  }
  return s;
}

TEST(MotionSpecJson, RandomSpecsRoundTripExactly) {
  std::mt19937_64 rng(test::property_seed());
  const int count = test::property_count();
  for (int n = 0; n < count; ++n) {
    const MotionSpec spec = random_spec(rng);
    const std::string json = motion_spec_to_json(spec);
    expect_equal(parse_motion_spec(json), spec, json);
    if (HasFatalFailure()) return;
  }
}

TEST(MotionSpecJson, AParsedFileRoundTripsAndPlansTheSame) {
  const MotionSpec parsed = parse_motion_spec(R"({
    // the README's kinds, with comments
    "linking": "rest_to_rest", "v_max": 0.4, "a_max": 4, "d_max": 3, "cycle_time": 0.01,
    "segments": [
      {"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}, "dwell": 0.1},
      {"arc": {"centre": [0, 0], "radius": 0.05, "start_angle": 0, "sweep": 1.5707963267948966, "from": -0.2, "to": -0.21}},
      {"line": {"from": [0, 0.05, -0.21], "to": [0, 0, -0.22]}},
      {"pick_and_place": {"pick": [0, 0, -0.22], "place": [0.05, 0, -0.22], "lift": 0.03, "dwell_pick": 0.1}}
    ]})");
  const MotionSpec back = parse_motion_spec(motion_spec_to_json(parsed));
  expect_equal(back, parsed, motion_spec_to_json(parsed));
  const auto cdr = test::shipped("cdr");
  const Trajectory a = plan_trajectory(*cdr, parsed), b = plan_trajectory(*cdr, back);
  ASSERT_EQ(a.status, Status::ok) << a.message;
  ASSERT_GT(a.samples.size(), 100u);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  for (std::size_t k = 0; k < a.samples.size(); ++k) ASSERT_EQ(a.samples[k].actuation, b.samples[k].actuation) << k;
}

TEST(MotionSpecJson, NonFiniteValuesAreRefusedNotWrittenAsNull) {
  MotionSpec s;
  s.segments = {line(Vec3(0, 0, -0.2), Vec3(0.01, 0, -0.2))};
  s.v_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(motion_spec_to_json(s), std::invalid_argument);
  s.v_max = 0.1;
  s.segments[0].end.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(motion_spec_to_json(s), std::invalid_argument);
}

// Found by tests/fuzz (fuzz_motion_spec): nlohmann throws out_of_range, not parse_error, for a number a double
// cannot hold; it escaped parse_motion_spec's documented std::invalid_argument (the CLI's catch missed it).
TEST(MotionSpecJson, ANumberPastADoubleIsInvalidArgument) {
  for (const char* text : {R"({"v_max": 1e400, "a_max": 1, "segments": [{"line": {"from": [0, 0, 0], "to": [0, 0, 0]}}]})",
                           R"({"v_max": 0.1, "a_max": 1, "segments": [{"line": {"from": [-1e3085, 0, 0], "to": [0, 0, 0]}}]})"}) {
    try {
      parse_motion_spec(text);
      ADD_FAILURE() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    }
  }
}

TEST(MotionSpecJson, MaxSamplesMustBeAPositiveInteger) {
  const std::string base = R"({"v_max": 0.1, "a_max": 1, "segments": [{"line": {"from": [0, 0, 0], "to": [0, 0, 0]}}], "max_samples": )";
  EXPECT_EQ(parse_motion_spec(base + "7}").max_samples, 7u);
  for (const char* bad : {"0}", "-3}", "2.5}", "\"many\"}"}) {
    try {
      parse_motion_spec(base + bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "spec.max_samples: expected a positive integer") << bad;
    }
  }
}

}  // namespace
}  // namespace contimo
