#include "kinetostatic_solver.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "lm.hpp"

namespace contimo {
namespace {

using kin::Dual;
using kin::Mode;
using kin::RodState;
using kin::Vec15;
using kin::Vec18;
constexpr double kPi = 3.14159265358979323846;

struct NoSample {
  template <class S>
  void operator()(int, const S&) const {}
};

std::string vec_str(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// (1 - cos t) / t and sin t / t, finite at t = 0.
double versinc(double t) { return std::abs(t) < 1e-6 ? 0.5 * t : (1.0 - std::cos(t)) / t; }
double sinc(double t) { return std::abs(t) < 1e-6 ? 1.0 - t * t / 6.0 : std::sin(t) / t; }

}  // namespace

KinetostaticSolver::KinetostaticSolver(const RobotDescription& d, const KinetostaticOptions& o)
    : p_(d.cdr()), options_(o), cc_(make_model(d)) {
  const CdrMaterial& m = p_.material;
  stiffness_ = m.backbones * m.youngs_modulus * kPi * std::pow(m.backbone_diameter, 4) / 64.0;
  rod_ = {p_.joint_length, p_.tube_length, 1.0 / stiffness_, m.rod_linear_density, m.tube_mass, o.steps_per_joint,
          o.integrator};
  force_scale_ = stiffness_ / (p_.joint_length * p_.joint_length);
  gravity_magnitude_ = m.gravity.norm();
  gravity_direction_ = gravity_magnitude_ > 0.0 ? Vec3(m.gravity / gravity_magnitude_) : Vec3(0.0, 0.0, -1.0);
  const double ca = std::cos(p_.inclination), sa = std::sin(p_.inclination);
  for (std::size_t i = 0; i < 3; ++i) {
    const double b = p_.azimuth[i], r = p_.attach_radius[i], f = p_.attach_angle[i];
    u_[i] = Vec3(ca * std::cos(b), ca * std::sin(b), sa);
    attach_[i] = Vec3(r * std::cos(f), r * std::sin(f), 0.0);
  }
}

kin::Loads KinetostaticSolver::loads(const Load& load, double fraction) const {
  kin::Loads l;
  if (load.gravity) {
    const Vec3 dir = load.gravity_direction ? Vec3(load.gravity_direction->normalized()) : gravity_direction_;
    l.gravity = fraction * gravity_magnitude_ * dir;
  }
  l.force = fraction * load.force + p_.material.platform_mass * l.gravity;
  return l;
}

template <int NL, bool PlaneFixed, class T, class Sample>
void KinetostaticSolver::shoot(const std::array<T, NL>& n0x, const std::array<T, NL>& n0y, const std::array<T, NL>& m0,
                               const std::array<T, NL>& delta, const Vec3& g, std::array<RodState<T>, NL>& tip,
                               std::array<T, NL>& phi_tube, Sample&& sample) const {
  // Gravity in the bending plane (e, Z); its component normal to the plane is carried by the slider (README).
  // With the plane fixed (no dual direction along delta) it is a plain constant.
  using G = std::conditional_t<PlaneFixed, double, T>;
  std::array<G, NL> gx;
  for (int i = 0; i < NL; ++i) {
    G s, c;
    if constexpr (PlaneFixed)
      kin::sincos(kin::value(delta[i]), s, c);
    else
      kin::sincos(delta[i], s, c);
    gx[i] = g.x() * c + g.y() * s;
  }
  kin::shoot<NL>(rod_, n0x, n0y, m0, gx, g.z(), tip, phi_tube, sample);
}

template <int N>
void KinetostaticSolver::evaluate_with_jacobian(const Vec18& X, const kin::Loads& loads, Vec15& R,
                                                kin::Mat15x18& J, kin::Tips* tips) const {
  // N = 4 directions: (n0x, n0y, m0, delta) of each translator; N = 3 when gravity is vertical, since delta then
  // enters only algebraically (through e) and its dual direction would stay zero.
  using D = Dual<N>;
  const double inv_l = 1.0 / p_.joint_length, inv_f = 1.0 / force_scale_;
  const Vec3 P = X.segment<3>(15);
  Vec3 balance = loads.force;
  J.setZero();
  std::array<D, 3> n0x, n0y, m0, delta, phi_tube;
  for (int i = 0; i < 3; ++i) {
    n0x[i] = D::variable(X(4 * i), 0);
    n0y[i] = D::variable(X(4 * i + 1), 1);
    m0[i] = D::variable(X(4 * i + 2), 2);
    delta[i] = N > 3 ? D::variable(X(4 * i + 3), N - 1) : D(X(4 * i + 3));
  }
  std::array<RodState<D>, 3> tip;
  shoot<3, N == 3>(n0x, n0y, m0, delta, loads.gravity, tip, phi_tube, NoSample{});
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const RodState<D>& t = tip[ui];
    if (tips) {
      tips->tip[ui] = RodState<double>{t.x.v, t.y.v, t.phi.v, t.nx.v, t.ny.v, t.m.v};
      tips->phi_tube[ui] = phi_tube[ui].v;
    }
    const double d = X(4 * i + 3);
    const Vec3 e(std::cos(d), std::sin(d), 0.0), de(-std::sin(d), std::cos(d), 0.0);
    const Vec3 base = X(12 + i) * u_[ui], target = P + attach_[ui];
    R(4 * i) = t.phi.v;
    R.segment<3>(4 * i + 1) = (base + t.x.v * e + Vec3(0.0, 0.0, t.y.v) - target) * inv_l;
    balance -= t.nx.v * e + Vec3(0.0, 0.0, t.ny.v);
    for (int k = 0; k < 4; ++k) {
      const bool has = k < N;
      const auto uk = static_cast<std::size_t>(has ? k : 0);
      J(4 * i, 4 * i + k) = has ? t.phi.d[uk] : 0.0;
      Vec3 dtip = has ? Vec3(t.x.d[uk] * e + Vec3(0.0, 0.0, t.y.d[uk])) : Vec3::Zero();
      Vec3 dn = has ? Vec3(t.nx.d[uk] * e + Vec3(0.0, 0.0, t.ny.d[uk])) : Vec3::Zero();
      if (k == 3) {
        dtip += t.x.v * de;
        dn += t.nx.v * de;
      }
      J.block<3, 1>(4 * i + 1, 4 * i + k) = dtip * inv_l;
      J.block<3, 1>(12, 4 * i + k) = -dn * inv_f;
    }
    J.block<3, 1>(4 * i + 1, 12 + i) = u_[ui] * inv_l;
    J.block<3, 3>(4 * i + 1, 15) = -inv_l * Mat3::Identity();
  }
  R.segment<3>(12) = balance * inv_f;
}

bool KinetostaticSolver::evaluate(const Vec18& X, const kin::Loads& loads, Vec15& R, kin::Mat15x18* J,
                                  kin::Tips* tips) const {
  if (J) {
    if (loads.gravity.x() == 0.0 && loads.gravity.y() == 0.0)
      evaluate_with_jacobian<3>(X, loads, R, *J, tips);
    else
      evaluate_with_jacobian<4>(X, loads, R, *J, tips);
    return R.allFinite() && J->allFinite();
  }
  const double inv_l = 1.0 / p_.joint_length, inv_f = 1.0 / force_scale_;
  const Vec3 P = X.segment<3>(15);
  Vec3 balance = loads.force;
  std::array<double, 3> n0x, n0y, m0, delta, phi_tube;
  for (int i = 0; i < 3; ++i) {
    n0x[i] = X(4 * i);
    n0y[i] = X(4 * i + 1);
    m0[i] = X(4 * i + 2);
    delta[i] = X(4 * i + 3);
  }
  std::array<RodState<double>, 3> tip;
  shoot<3>(n0x, n0y, m0, delta, loads.gravity, tip, phi_tube, NoSample{});
  if (tips) {
    tips->tip = tip;
    tips->phi_tube = phi_tube;
  }
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const RodState<double>& t = tip[ui];
    const Vec3 e(std::cos(delta[ui]), std::sin(delta[ui]), 0.0);
    const Vec3 base = X(12 + i) * u_[ui], target = P + attach_[ui];
    R(4 * i) = t.phi;
    R.segment<3>(4 * i + 1) = (base + t.x * e + Vec3(0.0, 0.0, t.y) - target) * inv_l;
    balance -= t.nx * e + Vec3(0.0, 0.0, t.ny);
  }
  R.segment<3>(12) = balance * inv_f;
  return R.allFinite();
}

namespace {
// The free unknowns of a mode: X indices 0..11, then q (IK) or P (FK).
inline int free_index(Mode mode, int k) { return k < 12 ? k : (mode == Mode::ik ? k : k + 3); }
}  // namespace

kin::LmOutcome KinetostaticSolver::run(Mode mode, Vec18& X, const kin::Loads& loads, double mu,
                                      kin::Linearisation& last) const {
  Vec15 x, cap;
  for (int k = 0; k < 15; ++k) x(k) = X(free_index(mode, k));
  // Per-step caps: half of K_b/L^2 in force, of K_b/L in moment, 0.3 rad of plane, 3 cm of travel.
  for (int i = 0; i < 3; ++i) cap.segment<4>(4 * i) << 0.5 * force_scale_, 0.5 * force_scale_, 0.5 * stiffness_ / p_.joint_length, 0.3;
  cap.segment<3>(12).setConstant(0.03);
  Vec18 Xw = X;
  // The last evaluation with the Jacobian: when it is at the final X, finish() reuses it instead of repeating it.
  last.valid = false;
  last.gravity = loads.gravity;
  last.force = loads.force;
  auto eval = [&](const Vec15& z, Vec15& r, kin::Mat15* J) {
    for (int k = 0; k < 15; ++k) Xw(free_index(mode, k)) = z(k);
    if (!J) return evaluate(Xw, loads, r, nullptr);
    last.valid = evaluate(Xw, loads, last.R, &last.J, &last.tips);
    last.X = Xw;
    r = last.R;
    for (int k = 0; k < 15; ++k) J->col(k) = last.J.col(free_index(mode, k));
    return last.valid;
  };
  const kin::LmOutcome o = kin::levenberg_marquardt<15>(x, eval, cap, options_.max_iterations, options_.tolerance, mu);
  for (int k = 0; k < 15; ++k) X(free_index(mode, k)) = x(k);
  return o;
}

bool KinetostaticSolver::cold_seed(Mode mode, const Vec3& given, const kin::Loads& loads, bool refine, Vec18& X,
                                   std::string& why) const {
  // Geometry from constant curvature: q, P, bending angles and planes.
  Solution cc = mode == Mode::ik ? cc_->ik(IkRequest{given, std::nullopt})
                                 : cc_->fk(FkRequest{given, FkInput::actuation, std::nullopt});
  if (cc.status != Status::ok && cc.status != Status::limit_violation) {
    why = std::string("the constant-curvature seed failed (") + to_string(cc.status) + "): " + cc.message;
    return false;
  }
  X.segment<3>(12) = cc.actuation;
  X.segment<3>(15) = cc.pose;
  const double L = p_.joint_length, D = p_.tube_length;
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double th = cc.bending_angle(i), delta = cc.bending_plane(i);
    const Vec3 e(std::cos(delta), std::sin(delta), 0.0);
    // Base wrench whose moment, for a constant internal force, is K_b th / L at the PJ's middle, -K_b th / L at
    // the DJ's and 0 at the tube's (the cc shape's antisymmetry); the axial part carries 1/3 of the platform load
    // and the translator's own weight.
    const Eigen::Vector2d pa(L * versinc(0.5 * th) * 0.5, -L * sinc(0.5 * th) * 0.5);
    const Eigen::Vector2d pl(L * versinc(th), -L * sinc(th));
    const Eigen::Vector2d pb = pl + 0.5 * D * Eigen::Vector2d(std::sin(th), -std::cos(th));
    const Eigen::Vector2d d = 2.0 * (pb - pa);
    const double beta = -2.0 * stiffness_ * th / (L * d.squaredNorm());
    Eigen::Vector2d n(beta * d.y(), -beta * d.x());
    const Vec3 carried = loads.force / 3.0 + (2.0 * L * rod_.rod_density + rod_.tube_mass) * loads.gravity;
    n += Eigen::Vector2d(carried.dot(e), carried.z());
    const double m0 = pb.x() * n.y() - pb.y() * n.x();
    Eigen::Vector3d w(n.x(), n.y(), m0);
    // Refinement (when asked): this translator alone, tip held at the cc tip, tangent vertical (3 x 3, plane
    // fixed). It costs more than the whole solve it prepares (tens of iterations: the cc tip is not an
    // equilibrium of one rod, so it converges slowly or stalls) and saved 0.2 of ~10 iterations over the
    // evaluation targets, so solve() uses it only when the plain seed fails.
    const Vec3 rel = cc.pose + attach_[ui] - cc.actuation(i) * u_[ui];
    const double xt = rel.dot(e), yt = rel.z();
    auto eval = [&](const Eigen::Vector3d& z, Eigen::Vector3d& r, Eigen::Matrix3d* J) {
      if (!J) {
        std::array<RodState<double>, 1> t;
        std::array<double, 1> phi_tube;
        shoot<1>(std::array<double, 1>{z(0)}, std::array<double, 1>{z(1)}, std::array<double, 1>{z(2)},
                 std::array<double, 1>{delta}, loads.gravity, t, phi_tube, NoSample{});
        r << t[0].phi, (t[0].x - xt) / L, (t[0].y - yt) / L;
        return r.allFinite();
      }
      using D3 = Dual<3>;  // the plane is fixed here: three directions
      std::array<RodState<D3>, 1> tip;
      std::array<D3, 1> phi_tube;
      shoot<1, true>(std::array<D3, 1>{D3::variable(z(0), 0)}, std::array<D3, 1>{D3::variable(z(1), 1)},
               std::array<D3, 1>{D3::variable(z(2), 2)}, std::array<D3, 1>{D3(delta)}, loads.gravity, tip, phi_tube,
               NoSample{});
      const RodState<D3>& t = tip[0];
      r << t.phi.v, (t.x.v - xt) / L, (t.y.v - yt) / L;
      for (std::size_t k = 0; k < 3; ++k) J->col(static_cast<Eigen::Index>(k)) << t.phi.d[k], t.x.d[k] / L, t.y.d[k] / L;
      return r.allFinite() && J->allFinite();
    };
    const Eigen::Vector3d cap(0.5 * force_scale_, 0.5 * force_scale_, 0.5 * stiffness_ / L);
    if (refine) kin::levenberg_marquardt<3>(w, eval, cap, options_.max_iterations, options_.tolerance, 1e-3);
    X.segment<4>(4 * i) << w(0), w(1), w(2), delta;
  }
  return true;
}

KinetostaticResult KinetostaticSolver::solve(Mode mode, const Vec3& given, const Load& load,
                                             const std::optional<ShootingState>& warm, bool sample_shapes) const {
  KinetostaticResult out;
  Vec18 X;
  const kin::Loads full = loads(load, 1.0);
  kin::LmOutcome o;
  kin::Linearisation last;
  bool done = false;
  if (warm) {
    X << warm->rods, warm->actuation, warm->position;
    X.segment<3>(mode == Mode::ik ? 15 : 12) = given;
    o = run(mode, X, full, 1e-6, last);
    out.iterations += o.iterations;
    done = o.converged;
    if (done) out.seed_source = SeedSource::request;
  }
  std::string why;
  if (!done) {
    const kin::Loads none = loads(load, 0.0);
    // Cold: first the unloaded problem, whose equilibrium lies next to the cc seed (the plain one, then the
    // refined one if that fails); then the load, all at once, or in increments (halved on failure) when that does
    // not converge, each warm-started from the last.
    const bool loaded = full.gravity.squaredNorm() + full.force.squaredNorm() > 0.0;
    Vec18 seed;
    for (const bool refine : {false, true}) {
      if (!cold_seed(mode, given, none, refine, X, why)) {
        out.status = Status::unreachable;
        out.message = "no kinetostatic seed for " + vec_str(given) + ": " + why;
        return out;
      }
      X.segment<3>(mode == Mode::ik ? 15 : 12) = given;
      seed = X;
      o = run(mode, X, none, 1e-3, last);
      out.iterations += o.iterations;
      if (o.converged) break;
    }
    double fraction = 0.0, step = 1.0;
    while (loaded && o.converged && fraction < 1.0 && out.load_steps < options_.max_load_steps) {
      const double next = std::min(1.0, fraction + step);
      Vec18 trial = X;
      const kin::LmOutcome t = run(mode, trial, loads(load, next), 1e-6, last);
      out.iterations += t.iterations;
      ++out.load_steps;
      if (t.converged) {
        X = trial;
        fraction = next;
        step *= 2.0;
      } else {
        step *= 0.5;
      }
    }
    done = o.converged && (!loaded || fraction >= 1.0);
    if (!done && loaded) {
      // Last resort: the full load straight from the loaded cc seed.
      X = seed;
      cold_seed(mode, given, full, true, X, why);
      X.segment<3>(mode == Mode::ik ? 15 : 12) = given;
      o = run(mode, X, full, 1e-3, last);
      out.iterations += o.iterations;
      done = o.converged;
    }
  }
  finish(mode, X, load, last, sample_shapes, out);
  if (!done) {
    out.status = Status::not_converged;
    std::ostringstream s;
    s << "the kinetostatic " << (mode == Mode::ik ? "inverse" : "forward") << " problem did not converge for "
      << vec_str(given) << " m after " << out.iterations << " iterations and " << out.load_steps
      << " load steps (scaled residual " << o.residual << "); the load may exceed what the robot can hold there";
    out.message = s.str();
    out.seed_source = SeedSource::default_seed;
    return out;
  }
  out.status = Status::ok;
  for (int i = 0; i < 3 && out.limit.kind == LimitKind::none; ++i) {
    const double q = out.actuation(i), b = std::max(out.translators[static_cast<std::size_t>(i)].pj_bending,
                                                    out.translators[static_cast<std::size_t>(i)].dj_bending);
    if (q < p_.q_min || q > p_.q_max)
      out.limit = {LimitKind::actuation, i, q, p_.q_min, p_.q_max};
    else if (b > p_.max_bending)
      out.limit = {LimitKind::bending, i, b, 0.0, p_.max_bending};
  }
  if (out.limit.kind != LimitKind::none) {
    out.status = Status::limit_violation;
    std::ostringstream s;
    s << to_string(out.limit.kind) << " of chain " << out.limit.chain + 1 << " = " << out.limit.value
      << (out.limit.kind == LimitKind::actuation ? " m" : " rad") << " is outside [" << out.limit.lower << ", "
      << out.limit.upper << "]";
    out.message = s.str();
  }
  return out;
}

void KinetostaticSolver::finish(Mode mode, const Vec18& X, const Load& load, const kin::Linearisation& last,
                                bool sample_shapes, KinetostaticResult& out) const {
  (void)mode;
  const kin::Loads full = loads(load, 1.0);
  out.state.rods = X.head<12>();
  out.state.actuation = X.segment<3>(12);
  out.state.position = X.segment<3>(15);
  out.actuation = out.state.actuation;
  out.pose = out.state.position;
  // The residual and Jacobian at X: the solver's last exact linearisation when it was taken there (the same
  // numbers, bit for bit), else evaluated here.
  Vec15 R;
  kin::Mat15x18 J;
  kin::Tips tips;
  const bool reuse = last.valid && last.X == X && last.gravity == full.gravity && last.force == full.force;
  if (reuse) {
    R = last.R;
    J = last.J;
    tips = last.tips;
  } else {
    evaluate(X, full, R, &J, &tips);
  }
  Vec3 moment = load.moment;
  Vec3 balance = full.force;
  for (TranslatorResult& tr : out.translators) {
    tr.shape.clear();
    if (sample_shapes) tr.shape.reserve(static_cast<std::size_t>(2 * (rod_.steps + 1)));
  }
  std::array<double, 3> n0x, n0y, m0, delta;
  for (int i = 0; i < 3; ++i) {
    n0x[i] = X(4 * i);
    n0y[i] = X(4 * i + 1);
    m0[i] = X(4 * i + 2);
    delta[i] = X(4 * i + 3);
  }
  auto sample = [&](int i, const RodState<double>& s) {
    if (!sample_shapes) return;
    const auto ui = static_cast<std::size_t>(i);
    const Vec3 e(std::cos(delta[ui]), std::sin(delta[ui]), 0.0);
    out.translators[ui].shape.push_back(X(12 + i) * u_[ui] + s.x * e + Vec3(0.0, 0.0, s.y));
  };
  // The centrelines need one more integration, sampled; the tips are already at hand (and are not replaced, so
  // the results are the same with and without shapes).
  if (sample_shapes) {
    kin::Tips again;
    shoot<3>(n0x, n0y, m0, delta, full.gravity, again.tip, again.phi_tube, sample);
  }
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    TranslatorResult& tr = out.translators[ui];
    const Vec3 e(std::cos(delta[ui]), std::sin(delta[ui]), 0.0), normal = e.cross(Vec3::UnitZ());
    const RodState<double>& t = tips.tip[ui];
    const double phi_tube = tips.phi_tube[ui];
    // A 2-D moment m in the (e, Z) plane is the 3-D vector m (e x Z).
    tr.tip_force = -(t.nx * e + Vec3(0.0, 0.0, t.ny));
    tr.tip_moment = -t.m * normal;
    tr.base_force = X(4 * i) * e + Vec3(0.0, 0.0, X(4 * i + 1));
    tr.base_moment = X(4 * i + 2) * normal;
    tr.pj_bending = phi_tube;
    tr.dj_bending = phi_tube - t.phi;
    // Report a bending angle >= 0 with its plane, as constant curvature does.
    out.bending_angle(i) = std::abs(phi_tube);
    out.bending_plane(i) = wrap(phi_tube < 0.0 ? delta[ui] + kPi : delta[ui]);
    if (phi_tube < 0.0) {
      tr.pj_bending = -tr.pj_bending;
      tr.dj_bending = -tr.dj_bending;
    }
    moment += attach_[ui].cross(tr.tip_force) + tr.tip_moment;
    balance += tr.tip_force;
    out.residual.position = std::max(out.residual.position, R.segment<3>(4 * i + 1).norm() * p_.joint_length);
    out.residual.tangent = std::max(out.residual.tangent, std::abs(R(4 * i)));
  }
  out.residual.force = balance.norm();
  out.constraint_moment = -moment;
  // Implicit derivatives at the solution with P free: dP/dq = -(dR/dz)^-1 dR/dq, dP/dF = -(dR/dz)^-1 dR/dF.
  kin::Mat15 Jz;
  for (int k = 0; k < 15; ++k) Jz.col(k) = J.col(free_index(Mode::fk, k));
  Eigen::Matrix<double, 15, 6> rhs = Eigen::Matrix<double, 15, 6>::Zero();
  rhs.leftCols<3>() = J.middleCols<3>(12);
  rhs.block<3, 3>(12, 3) = Mat3::Identity() / force_scale_;
  const Eigen::Matrix<double, 15, 6> dz = -Jz.partialPivLu().solve(rhs);
  out.jacobian = dz.block<3, 3>(12, 0);
  out.compliance = dz.block<3, 3>(12, 3);
  // And dq/dP at constant load: the derivative of the inverse map, the inverse of dP/dq (the same implicit-function
  // derivative as solving the system with q free, without a second 15 x 15 factorisation).
  out.inverse_jacobian = out.jacobian.inverse();
}

}  // namespace contimo
