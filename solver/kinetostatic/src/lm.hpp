#pragma once
// Levenberg-Marquardt for square systems of fixed size: Newton steps (LU of J) while they reduce the residual,
// halved up to three times when one does not, Marquardt-damped steps (J'J + mu diag J'J) after that. Every step
// is capped per unknown so a poor seed cannot jump to a far equilibrium.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>

namespace contimo::kin {

struct LmOutcome {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // infinity norm of the scaled residual at x
};

//! eval(x, r, J*) fills r (and J when not null) and returns false if they are not finite.
//! mu: initial damping; below 1e-5 a Newton step is tried first.
template <int N, class Eval>
LmOutcome levenberg_marquardt(Eigen::Matrix<double, N, 1>& x, Eval&& eval, const Eigen::Matrix<double, N, 1>& max_step,
                              int max_iterations, double tolerance, double mu) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  LmOutcome out;
  Vec r, r_trial, x_trial, h, newton = Vec::Zero();
  Mat J, J_trial;
  if (!eval(x, r, &J)) return out;
  out.residual = r.template lpNorm<Eigen::Infinity>();
  int trials = 0;
  // Fraction of the Newton step: a rejected Newton step is retried at half its length (down to 1/8) before
  // damping. A warm FK's first step often overshoots (43 % of the benchmark's); switching to Marquardt there
  // cost about one more iteration than shortening the step (5.8 instead of 6.2 per warm FK).
  double fraction = 1.0;
  while (out.residual > tolerance && out.iterations < max_iterations && trials < 4 * max_iterations) {
    ++trials;
    if (mu < 1e-5) {
      // A retry at a shorter fraction reuses the Newton step: J and r have not changed.
      if (fraction == 1.0) newton = -J.partialPivLu().solve(r);
      h = newton;
    } else {
      const Mat A = J.transpose() * J;
      Vec d = A.diagonal().cwiseMax(1e-12 * A.diagonal().maxCoeff());
      Mat damped = A;
      damped.diagonal() += mu * d;
      h = -damped.ldlt().solve(J.transpose() * r);
    }
    if (!h.allFinite()) {
      mu = mu < 1e-5 ? 1e-3 : mu * 10.0;
      continue;
    }
    const double scale = (h.cwiseAbs().cwiseQuotient(max_step)).maxCoeff();
    if (scale > 1.0) h /= scale;
    h *= fraction;
    x_trial = x + h;
    // The trial carries its Jacobian: most steps are accepted, and an accepted point then needs no second pass.
    if (eval(x_trial, r_trial, &J_trial) && r_trial.squaredNorm() < r.squaredNorm()) {
      x = x_trial;
      r = r_trial;
      J = J_trial;
      ++out.iterations;
      out.residual = r.template lpNorm<Eigen::Infinity>();
      mu = std::max(mu * 0.1, 1e-9);
      fraction = 1.0;
    } else if (mu < 1e-5 && fraction > 0.2) {
      fraction *= 0.5;
    } else {
      fraction = 1.0;
      mu = mu < 1e-5 ? 1e-3 : mu * 10.0;
      if (mu > 1e12) break;  // no descent even for tiny steps: a local minimum of |r|
    }
  }
  out.converged = out.residual <= tolerance;
  return out;
}

}  // namespace contimo::kin
