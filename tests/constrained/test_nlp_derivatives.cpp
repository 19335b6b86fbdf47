// The NLPs' analytic gradients and constraint Jacobians against central finite differences, at random
// configurations of both robots (fixed seeds), and the declared sparsity covers every nonzero.
#include <gtest/gtest.h>

#include <random>

#include "contimo/robot_description.hpp"
#include "formulations.hpp"

namespace contimo::constrained {
namespace {

std::unique_ptr<RobotModel> load(const char* name) {
  return make_model(load_robot_file(std::string(CONTIMO_SOURCE_ROBOT_DIR) + "/" + name + ".json"));
}

void check(const NlpProblem& p, const Eigen::VectorXd& x) {
  const double h = 1e-6;
  const Eigen::MatrixXd J = p.jac(x);
  const Eigen::VectorXd gf = p.grad_f(x);
  Eigen::MatrixXd mask = Eigen::MatrixXd::Zero(p.m(), p.n());
  for (auto [r, c] : p.structure()) mask(r, c) = 1.0;
  for (int j = 0; j < p.n(); ++j) {
    Eigen::VectorXd a = x, b = x;
    a(j) += h;
    b(j) -= h;
    const Eigen::VectorXd fd = (p.g(a) - p.g(b)) / (2 * h);
    for (int i = 0; i < p.m(); ++i) {
      EXPECT_NEAR(J(i, j), fd(i), 1e-6 * std::max(1.0, std::abs(fd(i)))) << p.constraint_name(i) << " / x" << j;
      if (mask(i, j) == 0.0) {
        EXPECT_EQ(J(i, j), 0.0) << "undeclared nonzero " << i << "," << j;
      }
    }
    EXPECT_NEAR(gf(j), (p.f(a) - p.f(b)) / (2 * h), 1e-5 * std::max(1.0, std::abs(gf(j))));
  }
}

TEST(NlpDerivatives, CdrMatchesFiniteDifferencesWithInterferenceAndSingularity) {
  auto m = load("cdr");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> q(0.2, 0.48), w(-1.2, 1.2), pos(-0.1, 0.1);
  for (int k = 0; k < 20; ++k) {
    ConstrainedIkRequest r;
    r.target = Vec3(pos(rng), pos(rng), -0.2);
    r.seed = Vec3(q(rng), q(rng), q(rng));
    r.options.seed_weight = 0.3;  // large, so the seed term is checked too
    r.options.min_singularity = 0.05;
    Eigen::VectorXd x(12);
    x << pos(rng), pos(rng), -0.2, q(rng), q(rng), q(rng), w(rng), w(rng), w(rng), w(rng), w(rng), w(rng);
    if (k == 0) x.segment<6>(6) *= 1e-3;  // nearly straight translators: the measure is smooth at theta = 0
    check(*make_cdr_problem(m->description().cdr(), r, x), x);
  }
}

TEST(NlpDerivatives, PlanarMatchesFiniteDifferencesWithSingularityConstraint) {
  auto m = load("planar");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dl(-0.015, 0.015), pos(-0.06, 0.06), phi(-0.3, 0.3);
  for (int k = 0; k < 20; ++k) {
    ConstrainedIkRequest r;
    r.target = Vec3(pos(rng), pos(rng), phi(rng));
    r.seed = Vec3(dl(rng), dl(rng), dl(rng));
    r.options.seed_weight = 0.3;
    r.options.min_singularity = 0.05;
    Eigen::VectorXd x(6);
    x << pos(rng), pos(rng), phi(rng), dl(rng), dl(rng), dl(rng);
    check(*make_planar_problem(*m, r, x), x);
  }
}

}  // namespace
}  // namespace contimo::constrained
