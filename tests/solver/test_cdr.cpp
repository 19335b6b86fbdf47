// Continuum Delta Robot: published figures of the CDR paper and behaviour at the special places of the model.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "cdr_model.hpp"
#include "contimo_test/robots.hpp"

namespace contimo {
namespace {

class Cdr : public ::testing::Test {
 protected:
  std::unique_ptr<RobotModel> model = test::shipped("cdr");
  Solution fk(const Vec3& q) const { return model->fk(FkRequest{q, FkInput::actuation, std::nullopt}); }
  Solution ik(const Vec3& p) const { return model->ik(IkRequest{p, std::nullopt}); }
};

TEST_F(Cdr, LargestBendingAngleAtThePaperConfigurationIs94_59Degrees) {
  const Solution s = fk(Vec3(0.190, 0.490, 0.490));
  ASSERT_EQ(s.status, Status::ok) << s.message;
  EXPECT_NEAR(s.bending_angle.maxCoeff() / test::kDeg, 94.59, 0.005);
}

TEST_F(Cdr, TheHundredEvaluationTargetsAreSolvableWithinLimits) {
  // CDR paper §4.2: circles C1..C4, diameters 150/300 mm at z = -175/-225 mm, every 15 deg.
  struct Circle {
    double diameter, z;
  };
  int solved = 0;
  for (const Circle c : {Circle{0.150, -0.175}, Circle{0.300, -0.175}, Circle{0.150, -0.225}, Circle{0.300, -0.225}}) {
    for (int k = 0; k <= 24; ++k) {
      const double a = 15.0 * k * test::kDeg;
      const Vec3 target(0.5 * c.diameter * std::cos(a), 0.5 * c.diameter * std::sin(a), c.z);
      const Solution s = ik(target);
      EXPECT_EQ(s.status, Status::ok) << target.transpose() << ": " << s.message;
      EXPECT_LT(s.residual, 1e-12);
      solved += s.status == Status::ok;
    }
  }
  EXPECT_EQ(solved, 100);
}

TEST_F(Cdr, StraightTranslatorStaysFinite) {
  // Put the platform so that translator 1 hangs straight below its slider (theta_1 = 0, delta_1 undefined).
  const CdrParams& p = model->description().cdr();
  const double q1 = 0.40, ca = std::cos(p.inclination), sa = std::sin(p.inclination);
  const Vec3 slider(q1 * ca, 0.0, q1 * sa);
  const Vec3 target = slider - Vec3(p.attach_radius[0], 0.0, 0.0) - Vec3(0, 0, 2 * p.joint_length + p.tube_length);
  const Solution s = ik(target);
  ASSERT_NE(s.status, Status::unreachable) << s.message;
  EXPECT_NEAR(s.bending_angle(0), 0.0, 1e-7);
  EXPECT_NEAR(s.actuation(0), q1, 1e-9);
  EXPECT_TRUE(s.jacobian.allFinite() && s.a.allFinite() && std::isfinite(s.bending_plane(0)));
  const Solution back = model->fk(FkRequest{s.actuation, FkInput::actuation, target});
  EXPECT_TRUE(back.status == Status::ok || back.status == Status::limit_violation) << back.message;
  EXPECT_LT((back.pose - target).norm(), 1e-9);
}

TEST_F(Cdr, FarTargetIsUnreachableWithAMessage) {
  const Solution s = ik(Vec3(0, 0, -2.0));
  EXPECT_EQ(s.status, Status::unreachable);
  EXPECT_THAT(s.message, ::testing::HasSubstr("outside the reach of chain 1"));
}

TEST_F(Cdr, TooLowTargetViolatesTheActuationLimitAndSaysWhich) {
  const Solution s = ik(Vec3(0, 0, -0.35));
  ASSERT_EQ(s.status, Status::limit_violation);
  EXPECT_EQ(s.limit.kind, LimitKind::actuation);
  EXPECT_LT(s.limit.value, model->description().cdr().q_min);
  EXPECT_THAT(s.message, ::testing::HasSubstr("needs actuation of chain"));
  EXPECT_LT(s.residual, 1e-12);  // the reported (infeasible) solution is still exact
}

TEST_F(Cdr, ActuationOutsideItsRangeIsReportedByFk) {
  const Solution s = fk(Vec3(0.30, 0.30, 0.55));
  EXPECT_EQ(s.status, Status::limit_violation) << s.message;
  EXPECT_EQ(s.limit.kind, LimitKind::actuation);
  EXPECT_EQ(s.limit.chain, 2);
}

TEST_F(Cdr, CurvatureInputIsRefused) {
  const Solution s = model->fk(FkRequest{Vec3(1, 1, 1), FkInput::curvature, std::nullopt});
  EXPECT_EQ(s.status, Status::invalid_request);
  EXPECT_THAT(s.message, ::testing::HasSubstr("curvature input is not defined"));
}

TEST_F(Cdr, SerialSingularityMeasureVanishesAtTheWorkspaceBoundary) {
  // Walk outwards until a chain loses its roots; at the last reachable point two roots merge and B is singular.
  const Vec3 inside(0.0, 0.0, -0.2), dir = Vec3(1.0, 0.3, -0.2).normalized();
  const Solution edge = ik(test::workspace_edge(*model, inside, dir, 1.0));
  ASSERT_NE(edge.status, Status::unreachable);
  EXPECT_LT(edge.singularity.min_b, 1e-4);
  EXPECT_TRUE(edge.singularity.near_singular);
  EXPECT_GT(ik(inside).singularity.min_b, 0.5);
}

TEST_F(Cdr, EveryRootOfAChainClosesIt) {
  const auto& cdr = dynamic_cast<const CdrModel&>(*model);
  std::array<CdrModel::ChainRoot, CdrModel::kMaxRoots> roots;
  const Vec3 target(0.05, -0.02, -0.19);
  for (int i = 0; i < 3; ++i) {
    const Solution s = ik(target);
    const Vec3 c = target + Vec3(0.02 * std::cos(2.0943951023931953 * i), 0.02 * std::sin(2.0943951023931953 * i), 0);
    // A cold IK reports the roots within the bending limit; the full scan may find more beyond it.
    EXPECT_EQ(cdr.chain_roots(i, c, roots, nullptr, CdrModel::Search::bending_range), s.roots_per_chain[static_cast<std::size_t>(i)]);
    const int n = cdr.chain_roots(i, c, roots);
    EXPECT_GE(n, s.roots_per_chain[static_cast<std::size_t>(i)]);
    for (int r = 0; r < n; ++r) {
      const CdrModel::Reach reach = cdr.reach(roots[static_cast<std::size_t>(r)].theta);
      EXPECT_GE(roots[static_cast<std::size_t>(r)].theta, 0.0);
      EXPECT_TRUE(std::isfinite(reach.rho) && std::isfinite(reach.h));
    }
  }
}

}  // namespace
}  // namespace contimo
