// Planar 3-FbRR: the planar paper's evaluation paths, working modes, actuator maps, passive joints.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "actuator_map.hpp"
#include "planar_model.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

class Planar : public ::testing::Test {
 protected:
  std::unique_ptr<RobotModel> model = test::shipped("planar");
  Solution ik(const Vec3& pose) const { return model->ik(IkRequest{pose, std::nullopt}); }
};

TEST_F(Planar, PaperEvaluationCircleAndSquareAreSolvableWithinLimits) {
  // Planar paper §III-C: circle of radius 50 mm about the centre, square of 100 mm side; phi 0 and +-10 deg.
  for (double phi : {0.0, 10 * test::kDeg, -10 * test::kDeg}) {
    for (int k = 0; k < 24; ++k) {
      const double a = 15.0 * k * test::kDeg;
      const Vec3 pose(0.05 * std::cos(a), 0.05 * std::sin(a), phi);
      const Solution s = ik(pose);
      EXPECT_EQ(s.status, Status::ok) << pose.transpose() << ": " << s.message;
    }
    for (int k = 0; k <= 10; ++k) {
      const double t = -0.05 + 0.01 * k;
      for (const Vec3& pose : {Vec3(t, -0.05, phi), Vec3(0.05, t, phi), Vec3(-t, 0.05, phi), Vec3(-0.05, -t, phi)}) {
        const Solution s = ik(pose);
        EXPECT_EQ(s.status, Status::ok) << pose.transpose() << ": " << s.message;
      }
    }
  }
}

TEST_F(Planar, HomePoseIsSymmetric) {
  const Solution s = ik(Vec3::Zero());
  ASSERT_EQ(s.status, Status::ok);
  for (int i = 1; i < 3; ++i) {
    EXPECT_NEAR(s.bending_angle(i), s.bending_angle(0), 1e-12);
    EXPECT_NEAR(s.passive_angles[static_cast<std::size_t>(i)], s.passive_angles[0], 1e-12);
    EXPECT_NEAR(s.passive_angles[static_cast<std::size_t>(3 + i)], s.passive_angles[3], 1e-12);
  }
  // One working mode within +-90 deg bending; the full scan finds the second one beyond it.
  EXPECT_EQ(s.roots_per_chain, (std::array<int, 3>{1, 1, 1}));
  const auto& planar = dynamic_cast<const PlanarModel&>(*model);
  std::array<double, PlanarModel::kMaxRoots> thetas;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(planar.chain_roots(i, planar.joint_p(i, Vec3::Zero()), thetas), 2);
}

TEST_F(Planar, SeedSelectsTheWorkingModeNearestToIt) {
  const auto& planar = dynamic_cast<const PlanarModel&>(*model);
  const Vec3 pose(0.01, 0.02, 0.05);
  std::array<double, PlanarModel::kMaxRoots> thetas;
  const int n = planar.chain_roots(0, planar.joint_p(0, pose), thetas);
  ASSERT_EQ(n, 2);
  const Solution base = ik(pose);
  ASSERT_EQ(base.status, Status::ok);
  // The default is the least bent root; a seed near the other root's actuation picks that one if it is feasible.
  const double other = std::abs(thetas[0] - base.bending_angle(0)) > 1e-9 ? thetas[0] : thetas[1];
  Vec3 seed = base.actuation;
  planar.actuator(0).displacement(other / model->description().planar().chains[0].segment_length, seed(0));
  const Solution s = model->ik(IkRequest{pose, seed});
  if (s.status == Status::ok && std::abs(other) <= model->description().planar().max_bending) {
    EXPECT_NEAR(s.bending_angle(0), other, 1e-9);
  }
  EXPECT_NEAR(std::abs(base.bending_angle(0)), std::min(std::abs(thetas[0]), std::abs(thetas[1])), 1e-9);
}

TEST_F(Planar, CurvatureAndActuationInputsAgree) {
  const Solution i = ik(Vec3(0.03, -0.02, 0.1));
  ASSERT_EQ(i.status, Status::ok);
  const Vec3 dl = i.actuation;
  const Solution a = model->fk(FkRequest{dl, FkInput::actuation, std::nullopt});
  const Solution b = model->fk(FkRequest{a.curvature, FkInput::curvature, std::nullopt});
  ASSERT_EQ(a.status, Status::ok) << a.message;
  ASSERT_EQ(b.status, Status::ok) << b.message;
  EXPECT_LT((a.pose - b.pose).norm(), 1e-12);
  EXPECT_LT((a.actuation - b.actuation).norm(), 1e-15);
  EXPECT_NEAR(a.curvature(0), dl(0) / (0.010 * 0.125), 1e-9);  // planar paper eq. (1): kappa = dl / (a l_C)
}

TEST_F(Planar, RegressionMapInvertsAndDrivesTheModel) {
  RobotDescription d = model->description();
  d.planar();
  auto& pp = std::get<PlanarParams>(d.params);
  auto& act = pp.actuator;
  act.model = PlanarActuator::Model::regression;
  act.map.function = 7;
  act.map.coefficients = {0.5, 520.0, 25.0, 3.0, 2.0};
  for (PlanarChain& c : pp.chains) c.actuation = act.map;
  const ActuatorMap map(act, d.planar().chains[0].segment_length);
  ASSERT_TRUE(map.increasing());
  for (double dl : {-0.015, -0.003, -1e-9, 0.0, 2e-7, 0.004, 0.0155}) {
    double back = 1.0;
    ASSERT_TRUE(map.displacement(map.kappa(dl), back));
    EXPECT_NEAR(back, dl, 1e-12) << dl;
  }
  const auto reg = make_model(d);
  std::mt19937_64 rng(test::property_seed());
  int checked = 0;
  for (int n = 0; n < 500; ++n) {
    const Vec3 q = test::random_actuation(*reg, rng) * 0.6;
    const Solution f = reg->fk(FkRequest{q, FkInput::actuation, std::nullopt});
    if (f.status != Status::ok) continue;
    const Solution i = reg->ik(IkRequest{f.pose, q});
    ASSERT_EQ(i.status, Status::ok) << i.message;
    EXPECT_LT((i.actuation - q).cwiseAbs().maxCoeff(), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST_F(Planar, OutOfReachPoseIsUnreachable) {
  const Solution s = ik(Vec3(0.2, 0.0, 0.0));
  EXPECT_EQ(s.status, Status::unreachable);
  EXPECT_THAT(s.message, ::testing::HasSubstr("outside the reach of chain"));
}

TEST_F(Planar, BendingBeyondItsRangeIsALimitViolation) {
  // Drive all three segments past 90 deg; the resulting pose needs that bending on at least one chain.
  const Solution f = model->fk(FkRequest{Vec3(0.0175, 0.0175, 0.0175), FkInput::actuation, std::nullopt});
  ASSERT_EQ(f.status, Status::limit_violation) << f.message;
  EXPECT_EQ(f.limit.kind, LimitKind::actuation);
  RobotDescription d = model->description();
  std::get<PlanarParams>(d.params).max_bending = 60 * test::kDeg;
  const auto narrow = make_model(d);
  const Solution s = narrow->ik(IkRequest{Vec3(0.05, 0.0, 10 * test::kDeg), std::nullopt});  // needs 58 deg...
  EXPECT_EQ(s.status, Status::ok) << s.message;
  std::get<PlanarParams>(d.params).max_bending = 50 * test::kDeg;
  const Solution t = make_model(d)->ik(IkRequest{Vec3(0.05, 0.0, 10 * test::kDeg), std::nullopt});
  ASSERT_EQ(t.status, Status::limit_violation) << t.message;
  EXPECT_EQ(t.limit.kind, LimitKind::bending);
  EXPECT_EQ(t.limit.chain, 0);
  EXPECT_THAT(t.message, ::testing::HasSubstr("needs bending of chain 1"));
}

TEST_F(Planar, SerialSingularityMeasureVanishesAtTheWorkspaceBoundary) {
  const Vec3 inside(0.0, 0.0, 0.0), dir = Vec3(0.8, 0.6, 0.0);
  const Solution edge = ik(test::workspace_edge(*model, inside, dir, 0.5));
  ASSERT_NE(edge.status, Status::unreachable);
  EXPECT_LT(edge.singularity.min_b, 1e-4);
  EXPECT_TRUE(edge.singularity.near_singular);
}

}  // namespace
}  // namespace contimo
