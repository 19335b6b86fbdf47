// Constrained IK in-process (this test binary is single-threaded, so Ipopt runs in one thread only).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "contimo/constrained_ik.hpp"
#include "contimo/robot_description.hpp"
#include "contimo/workspace.hpp"

namespace contimo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const RobotModel& robot(const std::string& name) {
  static std::map<std::string, std::unique_ptr<RobotModel>> models;
  auto& m = models[name];
  if (!m) m = make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
  return *m;
}

bool feasible(const RobotModel& m, const Vec3& target) {
  if (m.type() == RobotType::cdr) return cdr_position_feasible(m, target, true);
  return m.ik(IkRequest{target, std::nullopt}).status == Status::ok;
}

// Every constraint of the robot at the answer, to 1e-8 (limits, bending, passive joints, interference, closure).
void expect_all_constraints(const RobotModel& m, const ConstrainedIkResult& r) {
  const Solution& s = r.solution;
  EXPECT_LE(r.max_violation, 1e-8);
  EXPECT_LE(s.residual, 1e-8);
  if (m.type() == RobotType::cdr) {
    const CdrParams& p = m.description().cdr();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(s.actuation(i), p.q_min - 1e-8);
      EXPECT_LE(s.actuation(i), p.q_max + 1e-8);
      EXPECT_LE(s.bending_angle(i), p.max_bending + 1e-8);
    }
    EXPECT_GE(tube_clearance(m, s).minCoeff(), -1e-8);
  } else {
    const PlanarParams& p = m.description().planar();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(s.actuation(i), p.actuator.min - 1e-8);
      EXPECT_LE(s.actuation(i), p.actuator.max + 1e-8);
      EXPECT_LE(std::abs(s.bending_angle(i)), p.max_bending + 1e-8);
    }
    for (double a : s.passive_angles) {
      EXPECT_GE(a, p.passive_min - 1e-8);
      EXPECT_LE(a, p.passive_max + 1e-8);
    }
  }
}

std::vector<Vec3> interior_targets(const RobotModel& m) {
  std::vector<Vec3> out;
  for (int k = 0; k < 24; k += 3) {
    const double a = 15 * k * kDeg;
    if (m.type() == RobotType::cdr) out.emplace_back(0.075 * std::cos(a), 0.075 * std::sin(a), -0.175);
    else out.emplace_back(0.05 * std::cos(a), 0.05 * std::sin(a), 10 * kDeg);
  }
  return out;
}

class ConstrainedIkTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstrainedIkTest, InteriorTargetsGiveNewtonsAnswer) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIk solver(m);
  for (const Vec3& t : interior_targets(m)) {
    const Solution newton = m.ik(IkRequest{t, std::nullopt});
    ASSERT_EQ(newton.status, Status::ok);
    ConstrainedIkRequest r;
    r.target = t;
    r.policy = ConstrainedPolicy::always;
    const ConstrainedIkResult c = solver.solve(r);
    ASSERT_EQ(c.solution.status, Status::ok) << c.solution.message << " " << (c.ipopt ? c.ipopt->status_name : "");
    EXPECT_TRUE(c.used_ipopt());
    EXPECT_LT(c.distance, 1e-8);
    EXPECT_LT((c.solution.actuation - newton.actuation).norm(), 1e-7);
    EXPECT_LT((c.solution.pose - newton.pose).norm(), 1e-8);
    expect_all_constraints(m, c);
  }
}

TEST_P(ConstrainedIkTest, TargetsJustOutsideLandOnTheBoundary) {
  const RobotModel& m = robot(GetParam());
  const bool cdr = m.type() == RobotType::cdr;
  const Vec3 centre = cdr ? Vec3(0.0, 0.0, -0.2) : Vec3(0.0, 0.0, 0.0);
  ConstrainedIk solver(m);
  int checked = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = (45 * k + 10) * kDeg;
    const Vec3 dir = cdr ? Vec3(std::cos(a) * 0.8, std::sin(a) * 0.8, (k % 3 - 1) * 0.6).normalized()
                         : Vec3(std::cos(a), std::sin(a), 0.0);
    // The boundary along the ray, by bisection on the same feasibility test the workspace uses.
    double in = 0.0, out = 1.0;
    ASSERT_TRUE(feasible(m, centre));
    if (feasible(m, centre + out * dir)) continue;
    for (int it = 0; it < 50; ++it) (feasible(m, centre + 0.5 * (in + out) * dir) ? in : out) = 0.5 * (in + out);
    const double eps = 0.005;
    const Vec3 target = centre + (out + eps) * dir;
    ConstrainedIkRequest r;
    r.target = target;
    r.policy = ConstrainedPolicy::fallback;
    const ConstrainedIkResult c = solver.solve(r);
    ASSERT_EQ(c.solution.status, Status::nearest_feasible) << c.solution.message << " " << (c.ipopt ? c.ipopt->status_name : "");
    EXPECT_TRUE(c.used_ipopt());
    EXPECT_GT(c.distance, 0.0);
    EXPECT_LE(c.distance, eps + 1e-9) << "the ray's boundary point is a feasible pose at eps";
    EXPECT_FALSE(c.active.empty());
    EXPECT_THAT(c.solution.message, ::testing::HasSubstr("active:"));
    expect_all_constraints(m, c);
    // On the boundary: a step of 0.1 mm further towards the target leaves the workspace.
    const Vec3 toward = (target - c.solution.pose).normalized();
    EXPECT_TRUE(feasible(m, c.solution.pose - 1e-4 * toward) || c.distance < 1e-4) << "not next to the interior";
    EXPECT_FALSE(feasible(m, c.solution.pose + 1e-4 * toward));
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST_P(ConstrainedIkTest, FallbackKeepsNewtonsAnswerWhenItIsFeasible) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIkRequest r;
  r.target = interior_targets(m).front();
  const ConstrainedIkResult c = ConstrainedIk(m).solve(r);
  EXPECT_EQ(c.solution.status, Status::ok);
  EXPECT_FALSE(c.used_ipopt());
  EXPECT_TRUE(c.warm_start.empty());
}

TEST_P(ConstrainedIkTest, WarmStartFromThePreviousSolutionNeedsFewerIterations) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIk solver(m);
  const bool cdr = m.type() == RobotType::cdr;
  ConstrainedIkRequest r;
  r.target = cdr ? Vec3(0.40, 0.0, -0.175) : Vec3(0.2, 0.0, 0.0);
  r.policy = ConstrainedPolicy::always;
  const ConstrainedIkResult first = solver.solve(r);
  ASSERT_EQ(first.solution.status, Status::nearest_feasible) << first.solution.message;
  r.target += cdr ? Vec3(0.002, 0.001, 0.0) : Vec3(0.002, 0.001, 0.0);
  const ConstrainedIkResult cold = solver.solve(r);
  r.warm_start = first.warm_start;
  r.seed = first.solution.actuation;
  const ConstrainedIkResult warm = solver.solve(r);
  ASSERT_EQ(warm.solution.status, Status::nearest_feasible);
  EXPECT_NEAR(warm.distance, cold.distance, 1e-7);
  ASSERT_TRUE(warm.ipopt && cold.ipopt);  // nearest_feasible answers come from Ipopt
  EXPECT_LT(warm.ipopt->iterations, cold.ipopt->iterations);
  EXPECT_TRUE(warm.ipopt->warm_started);
  EXPECT_FALSE(cold.ipopt->warm_started);
}

// A reachable target with policy always: Newton's configuration is the start, and a warm start from the answer to
// a target beyond reach is left out; the answer is the cold one, bit for bit.
TEST_P(ConstrainedIkTest, AWarmStartFarFromTheTargetIsNotUsed) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIk solver(m);
  ConstrainedIkRequest r;
  r.target = m.type() == RobotType::cdr ? Vec3(0.40, 0.0, -0.175) : Vec3(0.2, 0.0, 0.0);
  r.policy = ConstrainedPolicy::always;
  const ConstrainedIkResult far = solver.solve(r);
  ASSERT_FALSE(far.warm_start.empty());
  for (const Vec3& target : interior_targets(m)) {
    ConstrainedIkRequest q;
    q.target = target;
    q.policy = ConstrainedPolicy::always;
    const ConstrainedIkResult cold = solver.solve(q);
    q.warm_start = far.warm_start;
    const ConstrainedIkResult warm = solver.solve(q);
    ASSERT_TRUE(cold.ipopt && warm.ipopt);
    EXPECT_FALSE(warm.ipopt->warm_started) << target.transpose();
    EXPECT_EQ(warm.solution.actuation, cold.solution.actuation) << target.transpose();
    EXPECT_EQ(warm.ipopt->iterations, cold.ipopt->iterations) << target.transpose();
  }
}

TEST_P(ConstrainedIkTest, SameRequestSameAnswer) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIkRequest r;
  r.target = m.type() == RobotType::cdr ? Vec3(0.3, 0.2, -0.1) : Vec3(0.15, -0.1, 0.2);
  r.policy = ConstrainedPolicy::always;
  const ConstrainedIkResult a = ConstrainedIk(m).solve(r), b = ConstrainedIk(m).solve(r);
  EXPECT_EQ(a.solution.actuation, b.solution.actuation);
  ASSERT_TRUE(a.ipopt && b.ipopt);  // policy always
  EXPECT_EQ(a.ipopt->iterations, b.ipopt->iterations);
}

TEST_P(ConstrainedIkTest, BadInputIsRejectedBeforeIpoptRuns) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIkRequest r;
  r.target = Vec3(std::nan(""), 0.0, 0.0);
  const ConstrainedIkResult c = ConstrainedIk(m).solve(r);
  EXPECT_EQ(c.solution.status, Status::invalid_request);
  EXPECT_FALSE(c.used_ipopt());
}

TEST_P(ConstrainedIkTest, MinimumSingularityMeasureIsKept) {
  const RobotModel& m = robot(GetParam());
  ConstrainedIkRequest r;
  r.target = interior_targets(m).front();
  r.policy = ConstrainedPolicy::always;
  const double free_measure = m.ik(IkRequest{r.target, std::nullopt}).singularity.min_b;
  r.options.min_singularity = std::min(0.95, free_measure + 0.1);  // above what the target itself offers
  const ConstrainedIkResult c = ConstrainedIk(m).solve(r);
  ASSERT_THAT(c.solution.status, ::testing::AnyOf(Status::nearest_feasible, Status::ok)) << c.solution.message;
  EXPECT_GE(c.solution.singularity.min_b, r.options.min_singularity - 1e-6);
  EXPECT_GT(c.distance, 0.0);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, ConstrainedIkTest, ::testing::Values("cdr", "planar"));

}  // namespace
}  // namespace contimo
