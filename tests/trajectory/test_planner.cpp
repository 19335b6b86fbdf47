// Planned motions: the seeds' paths succeed and obey their limits; bad paths are refused at the right sample.
#include <gtest/gtest.h>

#include <random>

#include "contimo_test/robots.hpp"
#include "contimo/trajectory.hpp"

namespace contimo {
namespace {

constexpr double kTwoPi = 2.0 * test::kPi;

// Every property a successful trajectory must have, checked sample by sample.
void expect_valid(const RobotModel& robot, const MotionSpec& spec, const Trajectory& tr) {
  ASSERT_EQ(tr.status, Status::ok) << tr.message;
  ASSERT_FALSE(tr.samples.empty());
  const double vmax = spec.v_max, amax = spec.a_max, dmax = spec.d_max.value_or(spec.a_max);
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    const TrajectorySample& s = tr.samples[k];
    ASSERT_LE(s.v, vmax * (1 + 1e-9)) << k;
    ASSERT_LE(s.a, amax * (1 + 1e-9)) << k;
    ASSERT_GE(s.a, -dmax * (1 + 1e-9)) << k;
    if (k > 0) {
      ASSERT_GT(s.t, tr.samples[k - 1].t) << k;
      ASSERT_LE(s.t - tr.samples[k - 1].t, spec.cycle_time * (1 + 1e-9)) << k;
    }
    // FK of each sample's actuation gives its pose.
    const Solution fk = robot.fk(FkRequest{s.actuation, FkInput::actuation, s.pose});
    ASSERT_EQ(fk.status, Status::ok) << k << ": " << fk.message;
    ASSERT_LT((fk.pose - s.pose).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
  EXPECT_EQ(tr.samples.back().t, tr.duration);
  EXPECT_EQ(tr.samples.back().pose, spec.segments.back().at(1.0));  // the end pose, exactly
}

TEST(Planner, PlanarPaperCircleAt50mmPerSecond) {
  const auto robot = test::shipped("planar");
  MotionSpec spec;
  spec.segments = {arc({0.0, 0.0}, 0.05, 0.0, kTwoPi, 0.0, 0.0)};
  spec.linking = Linking::continuous;
  spec.v_max = 0.05;
  spec.a_max = 0.25;
  const Trajectory tr = plan_trajectory(*robot, spec);
  expect_valid(*robot, spec, tr);
  for (const TrajectorySample& s : tr.samples) ASSERT_NEAR(s.pose.head<2>().norm(), 0.05, 1e-9);  // on the path
  const double L = kTwoPi * 0.05;
  EXPECT_NEAR(tr.duration, L / 0.05 + 0.05 / 0.25, 1e-12);  // closed form: d/v + v/a for equal ramps
}

TEST(Planner, PlanarPaperSquareRestToRest) {
  const auto robot = test::shipped("planar");
  for (double phi : {0.0, 10 * test::kDeg, -10 * test::kDeg}) {
    MotionSpec spec;
    spec.segments = rectangle(Vec3(-0.05, -0.05, phi), 0.1, 0.1);
    spec.v_max = 0.05;
    spec.a_max = 0.25;
    const Trajectory tr = plan_trajectory(*robot, spec);
    expect_valid(*robot, spec, tr);
    EXPECT_NEAR(tr.duration, 4 * make_trapezoid(0.1, 0.05, 0.25)->duration(), 1e-12);
    for (const TrajectorySample& s : tr.samples) {
      // On one of the square's edges.
      const double ex = std::min(std::abs(s.pose.x() - 0.05), std::abs(s.pose.x() + 0.05));
      const double ey = std::min(std::abs(s.pose.y() - 0.05), std::abs(s.pose.y() + 0.05));
      ASSERT_LT(std::min(ex, ey), 1e-9);
      ASSERT_NEAR(s.pose.z(), phi, 1e-15);
    }
  }
}

TEST(Planner, CdrEvaluationCircles) {
  const auto robot = test::shipped("cdr");
  for (double d : {0.150, 0.300})
    for (double z : {-0.175, -0.225}) {
      MotionSpec spec;
      spec.segments = {line(Vec3(0, 0, z), Vec3(d / 2, 0, z)), arc({0.0, 0.0}, d / 2, 0.0, kTwoPi, z, z)};
      spec.linking = Linking::continuous;
      spec.v_max = 0.1;
      spec.a_max = 0.5;
      const Trajectory tr = plan_trajectory(*robot, spec);
      expect_valid(*robot, spec, tr);
    }
}

TEST(Planner, CdrPickAndPlaceAt0_4MetresPerSecond) {
  const auto robot = test::shipped("cdr");
  MotionSpec spec;
  spec.segments = pick_and_place(Vec3(-0.1, 0.0, -0.225), Vec3(0.1, 0.05, -0.225), 0.04, 0.2, 0.3);
  spec.v_max = 0.4;
  spec.a_max = 4.0;
  const Trajectory tr = plan_trajectory(*robot, spec);
  expect_valid(*robot, spec, tr);
  const double moving = make_trapezoid(0.04, 0.4, 4.0)->duration() * 2 +
                        make_trapezoid(std::hypot(0.2, 0.05), 0.4, 4.0)->duration();
  EXPECT_NEAR(tr.duration, moving + 0.2 + 0.3, 1e-12);
  double vpeak = 0.0;
  for (const auto& s : tr.samples) vpeak = std::max(vpeak, s.v);
  EXPECT_NEAR(vpeak, 0.4, 1e-12);  // the traverse is long enough to cruise at 0.4 m/s
}

TEST(Planner, ActuatorVelocityMatchesFiniteDifferences) {
  const auto robot = test::shipped("cdr");
  MotionSpec spec;
  spec.segments = {line(Vec3(-0.05, 0.02, -0.2), Vec3(0.06, -0.03, -0.21))};
  spec.v_max = 0.2;
  spec.a_max = 1.0;
  spec.cycle_time = 0.002;
  const Trajectory tr = plan_trajectory(*robot, spec);
  ASSERT_EQ(tr.status, Status::ok) << tr.message;
  for (std::size_t k = 1; k + 1 < tr.samples.size(); ++k) {
    const Vec3 fd = (tr.samples[k + 1].actuation - tr.samples[k - 1].actuation) / (2 * spec.cycle_time);
    // Central differences across a velocity kink are off by up to a * dt; elsewhere they agree closely.
    ASSERT_LT((fd - tr.samples[k].actuation_velocity).norm(), 1e-2 * spec.a_max * spec.cycle_time * 50) << k;
  }
}

TEST(Planner, ActuatorSpaceMoveIsSynchronised) {
  const auto robot = test::shipped("cdr");
  MotionSpec spec;
  spec.segments = {actuator_move(Vec3(0.30, 0.30, 0.30), Vec3(0.35, 0.28, 0.32))};
  spec.v_max = 0.05;
  spec.a_max = 0.5;
  const Trajectory tr = plan_trajectory(*robot, spec);
  ASSERT_EQ(tr.status, Status::ok) << tr.message;
  EXPECT_NEAR(tr.duration, make_trapezoid(0.05, 0.05, 0.5)->duration(), 1e-12);  // the largest travel sets it
  for (const auto& s : tr.samples) {
    const Vec3 u = (s.actuation - Vec3(0.30, 0.30, 0.30)) / 0.05;  // all actuators at the same fraction
    ASSERT_NEAR(u(1) / -0.4, u(0), 1e-12);
    ASSERT_LE(s.actuation_velocity.cwiseAbs().maxCoeff(), 0.05 * (1 + 1e-9));
  }
  EXPECT_LT((tr.samples.back().actuation - Vec3(0.35, 0.28, 0.32)).norm(), 1e-15);
}

TEST(Planner, LeavingTheWorkspaceIsRefusedAtTheFirstOutsideSample) {
  const auto robot = test::shipped("planar");
  MotionSpec spec;
  spec.segments = {line(Vec3(0, 0, 0), Vec3(0.2, 0, 0))};
  spec.v_max = 0.05;
  spec.a_max = 0.25;
  RobotDescription d = robot->description();
  d.solver.singularity_threshold = 0.0;  // let the boundary itself, not its approach, stop the path
  const auto loose = make_model(d);
  const Trajectory tr = plan_trajectory(*loose, spec);
  ASSERT_EQ(tr.status, Status::unreachable) << tr.message;
  EXPECT_EQ(tr.failure, CheckKind::unreachable);
  EXPECT_TRUE(tr.samples.empty());  // no partial trajectory
  ASSERT_GT(tr.failed_sample, 0);
  EXPECT_EQ(loose->ik(IkRequest{tr.failed_pose, std::nullopt}).status, Status::unreachable);
  // The sample before it was inside.
  const auto prev_t = tr.failed_time - spec.cycle_time;
  const double s_prev = make_trapezoid(0.2, 0.05, 0.25)->at(prev_t).s;
  EXPECT_NE(loose->ik(IkRequest{Vec3(s_prev, 0, 0), std::nullopt}).status, Status::unreachable);
  EXPECT_THAT(tr.message, ::testing::HasSubstr("unreachable at sample " + std::to_string(tr.failed_sample)));
}

TEST(Planner, ApproachingAParallelSingularityIsRefused) {
  // On y = 0, phi = -0.5 rad the planar robot's det A changes sign near x = -0.074 m.
  const auto robot = test::shipped("planar");
  MotionSpec spec;
  spec.segments = {line(Vec3(0, 0, -0.5), Vec3(-0.09, 0, -0.5))};
  spec.v_max = 0.05;
  spec.a_max = 0.25;
  const Trajectory tr = plan_trajectory(*robot, spec);
  ASSERT_EQ(tr.status, Status::singular) << tr.message;
  EXPECT_EQ(tr.failure, CheckKind::singular);
  const Solution at = robot->ik(IkRequest{tr.failed_pose, std::nullopt});
  EXPECT_TRUE(at.singularity.near_singular);
}

TEST(Planner, ACrossingBetweenSamplesIsCaught) {
  // With the threshold at zero and a coarse cycle no sample is flagged near-singular, yet the sign of det A
  // flips between two samples: the planner must notice.
  const auto robot = test::shipped("planar");
  RobotDescription d = robot->description();
  d.solver.singularity_threshold = 0.0;
  const auto loose = make_model(d);
  MotionSpec spec;
  spec.segments = {line(Vec3(0, 0, -0.5), Vec3(-0.09, 0, -0.5))};
  spec.v_max = 0.05;
  spec.a_max = 0.25;
  spec.cycle_time = 0.1;
  const Trajectory tr = plan_trajectory(*loose, spec);
  ASSERT_EQ(tr.status, Status::singular) << tr.message;
  EXPECT_EQ(tr.failure, CheckKind::singularity_crossing);
  EXPECT_LT(tr.failed_pose.x(), -0.07);
  EXPECT_THAT(tr.message, ::testing::HasSubstr("det A changes sign"));
}

TEST(Planner, ActuatorVelocityLimitIsEnforced) {
  const auto robot = test::shipped("cdr");
  MotionSpec spec;
  spec.segments = {line(Vec3(-0.05, 0, -0.2), Vec3(0.05, 0, -0.2))};
  spec.v_max = 0.2;
  spec.a_max = 2.0;
  spec.actuator_velocity_limit = Vec3(0.01, 0.01, 0.01);
  const Trajectory tr = plan_trajectory(*robot, spec);
  ASSERT_EQ(tr.status, Status::limit_violation) << tr.message;
  EXPECT_EQ(tr.failure, CheckKind::actuator_velocity);
}

TEST(Planner, BadSpecsAreRefusedWithAReason) {
  const auto robot = test::shipped("cdr");
  MotionSpec spec;
  EXPECT_EQ(plan_trajectory(*robot, spec).failure, CheckKind::invalid_spec);  // no segments
  spec.segments = {line(Vec3(0, 0, -0.2), Vec3(0.01, 0, -0.2))};
  spec.v_max = -1.0;
  EXPECT_EQ(plan_trajectory(*robot, spec).status, Status::invalid_request);
  spec.v_max = 0.1;
  spec.cycle_time = 0.0;
  EXPECT_EQ(plan_trajectory(*robot, spec).status, Status::invalid_request);
  spec.cycle_time = 1e-4;
  spec.segments = {line(Vec3(0, 0, -0.2), Vec3(0, 0, -0.2)), arc({0, 0}, 0.05, 0, 1e6, -0.2, -0.2)};  // huge sweep
  const Trajectory big = plan_trajectory(*robot, spec);
  EXPECT_EQ(big.status, Status::invalid_request);
  EXPECT_THAT(big.message, ::testing::HasSubstr("samples, more than the limit"));
}

TEST(Planner, RandomLinesInsideTheWorkspaceObeyEveryProperty) {
  const auto robot = test::shipped("cdr");
  std::mt19937_64 rng(test::property_seed());
  std::uniform_real_distribution<double> xy(-0.08, 0.08), z(-0.23, -0.17), v(0.02, 0.5), a(0.1, 5.0);
  const int count = std::max(1, test::property_count() / 50);
  int planned = 0;
  for (int n = 0; n < count; ++n) {
    MotionSpec spec;
    spec.segments = {line(Vec3(xy(rng), xy(rng), z(rng)), Vec3(xy(rng), xy(rng), z(rng)))};
    spec.v_max = v(rng);
    spec.a_max = a(rng);
    const Trajectory tr = plan_trajectory(*robot, spec);
    if (tr.status != Status::ok) continue;
    expect_valid(*robot, spec, tr);
    EXPECT_NEAR(tr.duration, make_trapezoid(tr.length, spec.v_max, spec.a_max)->duration(), 1e-12);
    for (const auto& s : tr.samples) {
      // On the segment: distance from the line through start and end.
      const Vec3 p0 = spec.segments[0].start, dir = (spec.segments[0].end - p0).normalized();
      ASSERT_LT(((s.pose - p0) - (s.pose - p0).dot(dir) * dir).norm(), 1e-9);
    }
    ++planned;
  }
  EXPECT_GT(planned, count / 2);
}

TEST(MotionSpec, ParsesEveryKindAndNamesBadKeys) {
  const MotionSpec s = parse_motion_spec(R"({
    "linking": "rest_to_rest", "v_max": 0.1, "a_max": 1.0, "cycle_time": 0.01,
    "segments": [
      {"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}, "dwell": 0.5},
      {"arc": {"centre": [0, 0], "radius": 0.05, "start_angle": 0, "sweep": 1.57, "from": -0.2, "to": -0.2}},
      {"circle": {"centre": [0, 0], "radius": 0.05, "third": -0.2}},
      {"rectangle": {"corner": [-0.05, -0.05, -0.2], "width": 0.1, "height": 0.1}},
      {"polyline": [[0, 0, -0.2], [0.01, 0, -0.2], [0.01, 0.01, -0.2]]},
      {"actuator": {"from": [0.3, 0.3, 0.3], "to": [0.31, 0.3, 0.3]}},
      {"pick_and_place": {"pick": [0, 0, -0.22], "place": [0.05, 0, -0.22], "lift": 0.03, "dwell_pick": 0.1}}
    ]})");
  EXPECT_EQ(s.segments.size(), 1u + 1 + 1 + 4 + 2 + 1 + 4);
  EXPECT_EQ(s.segments[0].dwell_after, 0.5);
  EXPECT_NEAR(s.segments[2].sweep, kTwoPi, 1e-15);
  try {
    parse_motion_spec(R"({"v_max": 0.1, "a_max": 1, "segments": [{"arc": {"centre": [0, 0], "sweep": 1}}]})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "spec.segments[0].arc.radius: missing key");
  }
  EXPECT_THROW(parse_motion_spec(R"({"v_max": "fast", "a_max": 1, "segments": []})"), std::invalid_argument);
}

}  // namespace
}  // namespace contimo
