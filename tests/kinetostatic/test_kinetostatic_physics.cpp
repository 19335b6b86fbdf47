// Kinetostatic model against physics: compliance, sag, the stiff and weightless limits, integrator order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "kin_support.hpp"

namespace contimo {
namespace {

KinetostaticResult fk_at(const KinetostaticModel& m, const Vec3& q, const Load& load,
                         const std::optional<ShootingState>& warm = std::nullopt) {
  KinetostaticFkRequest r;
  r.actuation = q;
  r.load = load;
  r.warm_start = warm;
  return m.fk(r);
}

const KinetostaticModel& shipped() {
  static const KinetostaticModel m(test::cdr_description());
  return m;
}

// Compliance by central differences of FK over the platform force, at the IK solution of a target under 1 kg.
TEST(KinetostaticPhysics, ComplianceIsSymmetricPositiveDefiniteAtTheEvaluationTargets) {
  const std::vector<Vec3> all = test::evaluation_targets();
  const int n = std::min<int>(test::property_count(8), static_cast<int>(all.size()));
  for (int c = 0; c < n; ++c) {
    const Vec3 target = all[static_cast<std::size_t>(c * static_cast<int>(all.size()) / n)];
    KinetostaticIkRequest r;
    r.target = target;
    r.load = test::kilogram();
    const KinetostaticResult s = shipped().ik(r);
    ASSERT_EQ(s.status, Status::ok) << target.transpose() << ": " << s.message;
    Mat3 C;
    const double h = 0.05;  // [N]: the response is smooth, FD error ~ h^2
    for (int k = 0; k < 3; ++k) {
      Load plus = r.load, minus = r.load;
      plus.force(k) += h;
      minus.force(k) -= h;
      const KinetostaticResult a = fk_at(shipped(), s.actuation, plus, s.state);
      const KinetostaticResult b = fk_at(shipped(), s.actuation, minus, s.state);
      ASSERT_EQ(a.status, Status::ok) << a.message;
      ASSERT_EQ(b.status, Status::ok) << b.message;
      C.col(k) = (a.pose - b.pose) / (2 * h);
    }
    SCOPED_TRACE(::testing::Message() << "target " << target.transpose() << "\nC [mm/N] =\n" << 1e3 * C);
    EXPECT_LT((C - C.transpose()).norm(), 1e-4 * C.norm());
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (C + C.transpose())).eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0);
    // The model's own (implicit-function) compliance agrees with the finite differences.
    EXPECT_LT((s.compliance - C).norm(), 1e-3 * C.norm());
  }
}

TEST(KinetostaticPhysics, SagGrowsWithTheLoadAndPointsWithIt) {
  const Vec3 q = Vec3(0.33, 0.36, 0.30);
  const KinetostaticResult unloaded = fk_at(shipped(), q, Load{});
  ASSERT_EQ(unloaded.status, Status::ok) << unloaded.message;
  for (const Vec3& dir : {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.6, 0.0, -0.8)}) {
    double last = 0.0, last_along = 0.0;
    std::optional<ShootingState> warm = unloaded.state;
    for (double f : {1.0, 2.0, 4.0, 8.0}) {
      Load l;
      l.force = f * dir;
      const KinetostaticResult s = fk_at(shipped(), q, l, warm);
      ASSERT_EQ(s.status, Status::ok) << s.message;
      const Vec3 sag = s.pose - unloaded.pose;
      SCOPED_TRACE(::testing::Message() << "direction " << dir.transpose() << ", " << f << " N, sag " << 1e3 * sag.transpose() << " mm");
      EXPECT_GT(sag.norm(), last);
      EXPECT_GT(sag.dot(dir), 0.0);  // positive work: compliance is positive definite, not isotropic
      EXPECT_GT(sag.dot(dir), last_along);  // the component along the load grows too
      last_along = sag.dot(dir);
      last = sag.norm();
      warm = s.state;
    }
  }
}

RobotDescription scaled(double stiffness_factor, bool weightless, double joint_length_factor = 1.0) {
  RobotDescription d = test::cdr_description();
  CdrParams& p = std::get<CdrParams>(d.params);
  p.material.youngs_modulus *= stiffness_factor;
  p.joint_length *= joint_length_factor;
  if (weightless) {
    p.material.rod_linear_density = p.material.tube_mass = p.material.platform_mass = 0.0;
  }
  return d;
}

// Without loads and weights the equations are homogeneous in (n, m) / K_b: shapes do not depend on K_b.
TEST(KinetostaticPhysics, WeightlessShapesDoNotDependOnStiffness) {
  const KinetostaticModel soft(scaled(1.0, true)), stiff(scaled(100.0, true));
  Load none;
  none.gravity = false;
  for (const Vec3& q : {Vec3(0.3, 0.3, 0.3), Vec3(0.19, 0.49, 0.49), Vec3(0.25, 0.40, 0.33)}) {
    const KinetostaticResult a = fk_at(soft, q, none), b = fk_at(stiff, q, none);
    ASSERT_EQ(a.status, Status::ok) << a.message;
    ASSERT_EQ(b.status, Status::ok) << b.message;
    EXPECT_LT((a.pose - b.pose).norm(), 1e-11);
    EXPECT_LT((a.bending_angle - b.bending_angle).norm(), 1e-9);
    EXPECT_NEAR(b.translators[0].tip_force.norm() / a.translators[0].tip_force.norm(), 100.0, 1e-6);
  }
}

// Under load, stiffening the joints by k brings the platform to the weightless pose with an error ~ 1/k.
TEST(KinetostaticPhysics, StiffLimitApproachesTheWeightlessUnloadedPose) {
  const Vec3 q(0.25, 0.40, 0.33);
  Load none;
  none.gravity = false;
  const KinetostaticResult base = fk_at(KinetostaticModel(scaled(1.0, true)), q, none);
  ASSERT_EQ(base.status, Status::ok) << base.message;
  double last = 0.0;
  for (double k : {1.0, 10.0, 100.0, 1000.0}) {
    const KinetostaticResult s = fk_at(KinetostaticModel(scaled(k, false)), q, test::kilogram());
    ASSERT_EQ(s.status, Status::ok) << s.message;
    const double err = (s.pose - base.pose).norm();
    std::printf("1 kg, stiffness x %.0f: %.4f mm from the weightless unloaded pose\n", k, 1e3 * err);
    if (last > 0.0) {
      EXPECT_NEAR(last / err, 10.0, 1.5) << "k = " << k;  // first order in 1/k
    }
    last = err;
  }
}

// Constant curvature is what the formulation gives when the joints are short beside the tube: the internal force
// that reverses the moment across the tube varies the moment within a joint by O(L / D) (measured: the bending
// angles approach cc as (L / D)^2, the antisymmetric first-order part does not change a joint's total turn).
TEST(KinetostaticPhysics, WeightlessShapesApproachConstantCurvatureAsJointsShorten) {
  Load none;
  none.gravity = false;
  const Vec3 q(0.25, 0.40, 0.33);
  double last = 1e300;
  for (double f : {1.0, 0.5, 0.25, 0.125}) {
    const RobotDescription d = scaled(1.0, true, f);
    const KinetostaticResult s = fk_at(KinetostaticModel(d), q, none);
    const Solution cc = make_model(d)->fk(FkRequest{q, FkInput::actuation, std::nullopt});
    ASSERT_EQ(s.status, Status::ok) << s.message;
    ASSERT_EQ(cc.status, Status::ok) << cc.message;
    const double dev = (s.bending_angle - cc.bending_angle).cwiseAbs().maxCoeff();
    std::printf("weightless, L = %.1f mm (L/D = %.3f): largest |theta - theta_cc| %.3f deg, platform %.3f mm from cc\n",
                1e3 * d.cdr().joint_length, d.cdr().joint_length / d.cdr().tube_length, dev / test::kDeg,
                1e3 * (s.pose - cc.pose).norm());
    EXPECT_LT(dev, 0.75 * last) << "L factor " << f;
    EXPECT_LT(std::abs(s.translators[0].pj_bending - s.translators[0].dj_bending), 1e-9);  // parallel end disks
    last = dev;
  }
  EXPECT_LT(last, 1.0 * test::kDeg);
}

// Errors of the platform position at config 1 under 1 kg against classical RK4 with 640 steps per joint (converged
// to ~1e-13 m). RK4: halving the step divides the error by about 16; Butcher's RK6: by about 64. The default (RK6,
// 6 steps) must be at least as accurate as the former default, RK4 with 20 steps (6.8e-8 m).
TEST(KinetostaticPhysics, IntegratorOrders) {
  const Vec3 q(0.19, 0.49, 0.49);
  auto pose = [&](Integrator method, int steps) {
    KinetostaticOptions o;
    o.integrator = method;
    o.steps_per_joint = steps;
    return fk_at(KinetostaticModel(test::cdr_description(), o), q, test::kilogram()).pose;
  };
  const Vec3 ref = pose(Integrator::rk4, 640);
  auto error = [&](Integrator method, int steps) { return (pose(method, steps) - ref).norm(); };
  const double e10 = error(Integrator::rk4, 10), e20 = error(Integrator::rk4, 20), e40 = error(Integrator::rk4, 40);
  EXPECT_NEAR(e10 / e20, 16.0, 3.0);
  EXPECT_NEAR(e20 / e40, 16.0, 3.0);
  EXPECT_LT(e20, 1e-6);  // the former default, 20 steps: well under a micrometre
  const double s5 = error(Integrator::rk6, 5), s10 = error(Integrator::rk6, 10), s20 = error(Integrator::rk6, 20);
  EXPECT_NEAR(s5 / s10, 64.0, 12.0);
  EXPECT_NEAR(s10 / s20, 64.0, 12.0);
  const KinetostaticOptions defaults;
  const double e_default = error(defaults.integrator, defaults.steps_per_joint);
  EXPECT_LT(e_default, e20);
  std::printf("position error at config 1 under 1 kg: RK4 10/20/40 steps %.3g/%.3g/%.3g m, RK6 5/10/20 steps "
              "%.3g/%.3g/%.3g m, default %.3g m\n", e10, e20, e40, s5, s10, s20, e_default);
}

}  // namespace
}  // namespace contimo
