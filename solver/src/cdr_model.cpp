#include "cdr_model.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "arc.hpp"
#include "root_scan.hpp"
#include "singularity.hpp"

namespace contimo {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec2 = Eigen::Vector2d;

std::string chain_name(int i) { return "chain " + std::to_string(i + 1); }

std::string vec_str(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

}  // namespace

CdrModel::CdrModel(RobotDescription description)
    : RobotModel(std::move(description)), p_(this->description().cdr()) {
  bending_cells_ = static_cast<int>(std::ceil(p_.max_bending / (kPi / kGrid))) + 1;
  for (int i = 0; i < 3; ++i) {
    Chain& ch = chains_[static_cast<std::size_t>(i)];
    const double b = p_.azimuth[static_cast<std::size_t>(i)], alpha = p_.chain_inclination[static_cast<std::size_t>(i)];
    const double ca = std::cos(alpha);
    ch.sin_alpha = std::sin(alpha);
    ch.inv_sin_alpha = 1.0 / ch.sin_alpha;
    ch.offset = p_.slider_offset[static_cast<std::size_t>(i)];
    ch.u = Vec3(ca * std::cos(b), ca * std::sin(b), ch.sin_alpha);
    const double r = p_.attach_radius[static_cast<std::size_t>(i)], f = p_.attach_angle[static_cast<std::size_t>(i)];
    ch.attach = Vec3(r * std::cos(f), r * std::sin(f), 0.0);
    ch.beta = b;
  }
  for (int k = 0; k <= kGrid; ++k) {
    Reach r = reach(kPi * k / kGrid);
    grid_rho_[static_cast<std::size_t>(k)] = r.rho;
    grid_h_[static_cast<std::size_t>(k)] = r.h;
    grid_rho2_[static_cast<std::size_t>(k)] = r.rho * r.rho;
  }
}

CdrModel::Reach CdrModel::reach(double t) const {
  const double L = p_.joint_length, D = p_.tube_length;
  const arc::Terms a = arc::terms(t);
  return {2 * L * a.versinc + D * a.s, 2 * L * a.sinc + D * a.c, 2 * L * a.dversinc + D * a.c, 2 * L * a.dsinc - D * a.s};
}

double CdrModel::chain_residual(const Vec3& c, const Chain& ch, double theta, double* derivative) const {
  // The slider height fixes its distance s = q + o along the guideway for a given theta: s sin(alpha) = c_z + h.
  Reach r = reach(theta);
  const double q = (c.z() + r.h) * ch.inv_sin_alpha;
  const Eigen::Vector2d d = c.head<2>() - q * ch.u.head<2>();
  if (derivative) *derivative = -2.0 * d.dot(ch.u.head<2>()) * r.dh * ch.inv_sin_alpha - 2.0 * r.rho * r.drho;
  return d.squaredNorm() - r.rho * r.rho;
}

void CdrModel::grid_values(const Vec3& c, const Chain& ch, int cells, std::array<double, kGrid + 1>& values) const {
  // Arithmetic only (h and rho^2 precomputed), in one vectorisable pass:
  // F_k = |c_xy - q_k u_xy|^2 - rho_k^2 with q_k = (c_z + h_k) / sin(alpha).
  const Eigen::Vector2d uxy = ch.u.head<2>();
  const double c2 = c.head<2>().squaredNorm(), cu = -2.0 * c.head<2>().dot(uxy), u2 = uxy.squaredNorm();
  for (std::size_t k = 0; k <= static_cast<std::size_t>(cells); ++k) {
    const double q = (c.z() + grid_h_[k]) * ch.inv_sin_alpha;
    values[k] = c2 + q * (cu + q * u2) - grid_rho2_[k];
  }
}

int CdrModel::chain_roots(int i, const Vec3& c, std::array<ChainRoot, kMaxRoots>& roots, int* iterations,
                          Search search, double q_seed) const {
  const Chain& ch = chains_[static_cast<std::size_t>(i)];
  // Within the bending limit (plus a cell, so a root just past it is seen) the scan is about half as long.
  const int cells = search == Search::bending_range ? std::min(kGrid, bending_cells_) : kGrid;
  std::array<double, kGrid + 1> values;
  grid_values(c, ch, cells, values);
  auto grid_f = [&](int k) { return values[static_cast<std::size_t>(k)]; };
  auto f = [&](double t, double* df) { return chain_residual(c, ch, t, df); };
  std::array<double, kMaxRoots> thetas;
  int n = 0;
  if (search == Search::near_seed) {
    // The seed's bending angle from its slider height: h(theta) = q sin(alpha) - c_z, h decreasing on [0, pi].
    const double h_seed = (q_seed + ch.offset) * ch.sin_alpha - c.z();
    int k = 0;
    while (k < kGrid && grid_h_[static_cast<std::size_t>(k + 1)] > h_seed) ++k;
    n = scan_roots_near(0.0, kPi, kGrid, grid_f, f, kPi * (k + 0.5) / kGrid, thetas.data(), iterations);
  } else {
    n = scan_roots(0.0, kPi * cells / kGrid, cells, grid_f, f, thetas.data(), kMaxRoots, iterations);
  }
  for (int r = 0; r < n; ++r) {
    const double t = thetas[static_cast<std::size_t>(r)];
    roots[static_cast<std::size_t>(r)] = {t, (c.z() + reach(t).h) / ch.sin_alpha - ch.offset};
  }
  return n;
}

int CdrModel::chain_roots_between(int i, const Vec3& c, double theta_lo, double theta_hi,
                                  std::array<ChainRoot, kMaxRoots>& roots) const {
  // chain_roots' bending_range scan, step for step (the same grid values and brackets), refining fewer roots.
  const Chain& ch = chains_[static_cast<std::size_t>(i)];
  const int cells = std::min(kGrid, bending_cells_);
  std::array<double, kGrid + 1> values;
  grid_values(c, ch, cells, values);
  auto grid_f = [&](int k) { return values[static_cast<std::size_t>(k)]; };
  auto f = [&](double t, double* df) { return chain_residual(c, ch, t, df); };
  auto wanted = [&](double lo, double hi) { return hi >= theta_lo && lo <= theta_hi; };
  std::array<double, kMaxRoots> thetas;
  const int n = scan_roots(0.0, kPi * cells / kGrid, cells, grid_f, f, thetas.data(), kMaxRoots, nullptr, wanted);
  int out = 0;
  for (int r = 0; r < n; ++r) {
    const double t = thetas[static_cast<std::size_t>(r)];
    if (std::isnan(t)) continue;
    roots[static_cast<std::size_t>(out++)] = {t, (c.z() + reach(t).h) / ch.sin_alpha - ch.offset};
  }
  return out;
}

void CdrModel::do_ik(const IkRequest& request, Solution& out) const {
  out.pose = request.target;
  out.seed_source = request.seed ? SeedSource::request : SeedSource::default_seed;
  const double q_span = p_.q_max - p_.q_min;
  std::array<ChainRoot, kMaxRoots> roots;
  Status status = Status::ok;
  for (int i = 0; i < 3; ++i) {
    const Chain& ch = chains_[static_cast<std::size_t>(i)];
    const Vec3 c = request.target + ch.attach;
    // Warm: the roots next to the seed; cold: those within the bending limit. If none of them is feasible,
    // every root on [0, pi] is looked at, so a limit violation reports the nearest infeasible one.
    int n = 0, best = -1;
    bool best_feasible = false;
    const double q_seed = request.seed ? (*request.seed)(i) : 0.0;
    for (const Search search : {Search::near_seed, Search::bending_range, Search::everywhere}) {
      if (search == Search::near_seed && !request.seed) continue;
      if (search == Search::bending_range && request.seed) continue;
      n = chain_roots(i, c, roots, &out.iterations, search, q_seed);
      best = -1;
      best_feasible = false;
      double best_score = 0.0;
      // Prefer feasible roots: nearest the seed, else the least bent. Otherwise the least violating one.
      for (int r = 0; r < n; ++r) {
        const ChainRoot& cr = roots[static_cast<std::size_t>(r)];
        const double q_excess = std::max({p_.q_min - cr.q, cr.q - p_.q_max, 0.0}) / q_span;
        const double t_excess = std::max(cr.theta - p_.max_bending, 0.0) / p_.max_bending;
        const bool feasible = q_excess == 0.0 && t_excess == 0.0;
        const double score = feasible ? (request.seed ? std::abs(cr.q - q_seed) : cr.theta) : q_excess + t_excess;
        if (best < 0 || (feasible && !best_feasible) || (feasible == best_feasible && score < best_score)) {
          best = r;
          best_score = score;
          best_feasible = feasible;
        }
      }
      if (best_feasible) break;
    }
    out.roots_per_chain[static_cast<std::size_t>(i)] = n;
    if (n == 0) {
      out.status = Status::unreachable;
      out.message = "target " + vec_str(request.target) + " m is outside the reach of " + chain_name(i) +
                    ": no bending angle in [0, pi] closes the chain";
      return;
    }
    const ChainRoot& cr = roots[static_cast<std::size_t>(best)];
    out.actuation(i) = cr.q;
    out.bending_angle(i) = cr.theta;
    const Eigen::Vector2d dxy = c.head<2>() - (cr.q + ch.offset) * ch.u.head<2>();
    // The bending plane is undefined for a straight translator; fall back to pointing at the axis.
    out.bending_plane(i) = dxy.norm() > 1e-12 ? std::atan2(dxy.y(), dxy.x()) : ch.beta + kPi;
    if (!best_feasible && status == Status::ok) {
      status = Status::limit_violation;
      const bool q_bad = cr.q < p_.q_min || cr.q > p_.q_max;
      out.limit = q_bad ? LimitInfo{LimitKind::actuation, i, cr.q, p_.q_min, p_.q_max}
                        : LimitInfo{LimitKind::bending, i, cr.theta, 0.0, p_.max_bending};
    }
  }
  out.curvature = out.bending_angle / p_.joint_length;
  double residual = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Chain& ch = chains_[static_cast<std::size_t>(i)];
    const Reach r = reach(out.bending_angle(i));
    const double dl = out.bending_plane(i);
    const Vec3 tip = (out.actuation(i) + ch.offset) * ch.u + Vec3(r.rho * std::cos(dl), r.rho * std::sin(dl), -r.h);
    residual = std::max(residual, (tip - request.target - ch.attach).norm());
  }
  out.residual = residual;
  out.status = status;
  if (status == Status::limit_violation) {
    const LimitInfo& l = out.limit;
    std::ostringstream s;
    s << "target " << vec_str(request.target) << " m needs " << to_string(l.kind) << " of " << chain_name(l.chain)
      << " = " << l.value << (l.kind == LimitKind::actuation ? " m" : " rad") << ", outside [" << l.lower << ", "
      << l.upper << "]";
    out.message = s.str();
  }
  finish(out);
}

Eigen::Vector2d CdrModel::bending_vector_guess(const Vec3& d) const {
  const double horiz = d.head<2>().norm();
  int best = 0;
  double best_err = 1e300;
  for (int k = 0; k <= kGrid; ++k) {
    const double er = grid_rho_[static_cast<std::size_t>(k)] - horiz, eh = grid_h_[static_cast<std::size_t>(k)] + d.z();
    if (er * er + eh * eh < best_err) {
      best_err = er * er + eh * eh;
      best = k;
    }
  }
  const double theta = kPi * best / kGrid;
  if (horiz < 1e-12) return Vec2(theta, 0.0);
  return theta * d.head<2>() / horiz;
}

// Newton on the bending vectors w_i = theta_i e(delta_i): smooth at theta = 0, unlike (theta, delta).
// Unknowns w_1..w_3 (6), equations P_1 = P_2 and P_1 = P_3 (6), where P_i = base_i + a w_i - h z.
bool CdrModel::newton_fk(const std::array<Vec3, 3>& base, std::array<Vec2, 3>& w, int& iterations,
                         double& residual) const {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  const double L = p_.joint_length, D = p_.tube_length, tol = description().solver.tolerance;
  auto tips = [&](const std::array<Vec2, 3>& ws, std::array<Vec3, 3>& P, std::array<Eigen::Matrix<double, 3, 2>, 3>* J) {
    for (std::size_t i = 0; i < 3; ++i) {
      const double t = ws[i].norm();
      const double sh = arc::sinc(0.5 * t);
      const double a = L * sh * sh + D * arc::sinc(t);  // rho / theta
      const double h = 2 * L * arc::sinc(t) + D * std::cos(t);
      P[i] = base[i] + Vec3(a * ws[i].x(), a * ws[i].y(), -h);
      if (J) {
        // da/dtheta / theta and dh/dtheta / theta, both finite at theta = 0.
        const double a_t = 0.5 * L * sh * arc::dsinc_over_t(0.5 * t) + D * arc::dsinc_over_t(t);
        const double h_t = 2 * L * arc::dsinc_over_t(t) - D * arc::sinc(t);
        Eigen::Matrix<double, 3, 2>& Ji = (*J)[i];
        Ji.topRows<2>() = a * Eigen::Matrix2d::Identity() + a_t * ws[i] * ws[i].transpose();
        Ji.row(2) = -h_t * ws[i].transpose();
      }
    }
  };
  auto res = [](const std::array<Vec3, 3>& P) {
    Vec6 F;
    F << P[0] - P[1], P[0] - P[2];
    return F;
  };
  std::array<Vec3, 3> P;
  std::array<Eigen::Matrix<double, 3, 2>, 3> Jc;
  tips(w, P, &Jc);
  Vec6 F = res(P);
  double fn = F.lpNorm<Eigen::Infinity>();
  const int max_it = description().solver.max_iterations;
  for (iterations = 0; iterations < max_it && fn > tol; ++iterations) {
    Mat6 J = Mat6::Zero();
    J.block<3, 2>(0, 0) = Jc[0];
    J.block<3, 2>(0, 2) = -Jc[1];
    J.block<3, 2>(3, 0) = Jc[0];
    J.block<3, 2>(3, 4) = -Jc[2];
    Vec6 step = J.partialPivLu().solve(-F);
    if (!step.allFinite()) break;
    // Keep each step within half a radian of bending so a poor seed cannot jump to a far branch.
    const double biggest = std::max({step.segment<2>(0).norm(), step.segment<2>(2).norm(), step.segment<2>(4).norm()});
    if (biggest > 0.5) step *= 0.5 / biggest;
    double s = 1.0;
    std::array<Vec2, 3> trial;
    for (int ls = 0; ls < 20; ++ls, s *= 0.5) {
      for (std::size_t i = 0; i < 3; ++i) trial[i] = w[i] + s * step.segment<2>(static_cast<Eigen::Index>(2 * i));
      tips(trial, P, nullptr);
      if (res(P).lpNorm<Eigen::Infinity>() < (1.0 - 1e-4 * s) * fn) break;
    }
    w = trial;
    tips(w, P, &Jc);
    F = res(P);
    const double fn_new = F.lpNorm<Eigen::Infinity>();
    if (!(fn_new < fn) && fn_new > tol) {  // no progress: stuck at a local minimum of |F|
      fn = fn_new;
      ++iterations;
      break;
    }
    fn = fn_new;
  }
  residual = fn;
  return fn <= tol && w[0].norm() <= kPi && w[1].norm() <= kPi && w[2].norm() <= kPi;
}

void CdrModel::do_fk(const FkRequest& request, Solution& out) const {
  const Vec3& q = request.input;
  out.actuation = q;
  out.seed_source = request.seed ? SeedSource::request : SeedSource::default_seed;
  out.roots_per_chain = {1, 1, 1};
  std::array<Vec3, 3> base;
  for (std::size_t i = 0; i < 3; ++i)
    base[i] = (q(static_cast<Eigen::Index>(i)) + chains_[i].offset) * chains_[i].u - chains_[i].attach;
  // Seed pose: the request's, else a symmetric guess below the sliders' centroid.
  Vec3 seed_pose;
  if (request.seed) {
    seed_pose = *request.seed;
  } else {
    const Vec3 centroid = (base[0] + base[1] + base[2]) / 3.0;
    double horiz = 0.0;
    for (const Vec3& b : base) horiz += (b - centroid).head<2>().norm() / 3.0;
    // Least bending whose reach covers the mean horizontal distance to the centroid.
    int k = 0;
    while (k < kGrid / 2 && grid_rho_[static_cast<std::size_t>(k)] < horiz) ++k;
    seed_pose = centroid - Vec3(0.0, 0.0, grid_h_[static_cast<std::size_t>(k)]);
  }
  std::array<Vec2, 3> w;
  for (std::size_t i = 0; i < 3; ++i) w[i] = bending_vector_guess(seed_pose - base[i]);
  int iterations = 0;
  double residual = 0.0;
  const bool converged = newton_fk(base, w, iterations, residual);
  out.iterations = iterations;
  out.residual = residual;
  Vec3 pose = Vec3::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = w[i].norm();
    const auto ii = static_cast<Eigen::Index>(i);
    out.bending_angle(ii) = t;
    out.bending_plane(ii) = t > 1e-12 ? std::atan2(w[i].y(), w[i].x()) : chains_[i].beta + kPi;
    const Reach r = reach(t);
    pose += (base[i] + Vec3(r.rho * std::cos(out.bending_plane(ii)), r.rho * std::sin(out.bending_plane(ii)), -r.h)) / 3.0;
  }
  out.pose = pose;
  out.curvature = out.bending_angle / p_.joint_length;
  if (!converged) {
    out.status = Status::not_converged;
    std::ostringstream s;
    s << "forward kinematics did not converge for q = " << vec_str(q) << " m after " << iterations
      << " iterations (residual " << residual << " m); give a seed pose near the expected one";
    out.message = s.str();
    finish(out);
    return;
  }
  out.status = Status::ok;
  for (int i = 0; i < 3; ++i) {
    if (q(i) < p_.q_min || q(i) > p_.q_max) {
      out.limit = {LimitKind::actuation, i, q(i), p_.q_min, p_.q_max};
      break;
    }
    if (out.bending_angle(i) > p_.max_bending) {
      out.limit = {LimitKind::bending, i, out.bending_angle(i), 0.0, p_.max_bending};
      break;
    }
  }
  if (out.limit.kind != LimitKind::none) {
    out.status = Status::limit_violation;
    std::ostringstream s;
    s << to_string(out.limit.kind) << " of " << chain_name(out.limit.chain) << " = " << out.limit.value
      << (out.limit.kind == LimitKind::actuation ? " m" : " rad") << " is outside [" << out.limit.lower << ", "
      << out.limit.upper << "]";
    out.message = s.str();
  }
  finish(out);
}

void CdrModel::finish(Solution& out) const {
  // Constraint normals: each chain's reach surface normal n_i; n_i . (dP - u_i dq_i) = 0.
  Mat3 a;
  Vec3 b;
  for (int i = 0; i < 3; ++i) {
    const Reach r = reach(out.bending_angle(i));
    const double dl = out.bending_plane(i);
    Vec3 n(r.dh * std::cos(dl), r.dh * std::sin(dl), r.drho);
    n /= n.norm();
    a.row(i) = n.transpose();
    b(i) = -n.dot(chains_[static_cast<std::size_t>(i)].u);
  }
  out.a = a;
  out.b = b.asDiagonal();
  out.singularity = measure_singularity(a, b, description().solver.singularity_threshold);
  out.jacobian = jacobian_from_constraints(out.a, out.b, out.singularity.inverse_condition_a);
  out.inverse_jacobian = inverse_jacobian_from_constraints(a, b, Vec3::Ones());
}

}  // namespace contimo
