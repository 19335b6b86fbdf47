#include "cdr_cells.hpp"

#include <algorithm>
#include <cmath>

#include "cdr_interference.hpp"

namespace contimo::cdr {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Slack on slider positions when ruling roots out: a refined root's q is computed by another expression than the
// grid's q_k and may differ from it in the last bits; 1 nm is far above that and far below any cell.
constexpr double kSlack = 1e-9;

// The cheap necessary conditions both methods share: the design cuboid, and every tip within the straight
// length 2L + D of its guideway segment.
bool outside_cheaply(const CdrParams& p, const std::array<Chain, 3>& chains, const Vec3& P) {
  if (p.interference.workspace_box) {
    // The design cuboid bounds the workspace itself (CDR paper §2.2), interference checks or not.
    Vec3 lo, hi;
    workspace_box(p, lo, hi);
    if ((P - lo).minCoeff() < 0.0 || (hi - P).minCoeff() < 0.0) return true;
  }
  const double reach = 2 * p.joint_length + p.tube_length;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 c = P + chains[i].attach;
    const double qs = std::clamp(c.dot(chains[i].u), p.q_min, p.q_max);
    if ((c - qs * chains[i].u).squaredNorm() > reach * reach) return true;
  }
  return false;
}

// The roots within the limits of every chain, then the interference checks over their combinations.
// What the fast method knows before refining roots: the bending angles a root within the limits can have, and
// the order to refine the chains in (the doubtful ones first, so a cell outside is found out soonest).
struct Shortcut {
  double theta_lo, theta_hi;
  std::array<std::size_t, 3> order;
};

// Without a shortcut, the reference; with one, only the roots bracketed within [theta_lo, theta_hi] are refined
// (the others are outside the limits: CellClassifier::set_height) and structurally_clear replaces
// structural_interference (the same answer inside the design cuboid). Same answers either way.
Cell evaluate(const CdrModel& m, const std::array<Chain, 3>& chains, const Vec3& P, bool interference,
              const Shortcut* fast) {
  const CdrParams& p = m.description().cdr();
  std::array<std::array<Vec2, CdrModel::kMaxRoots>, 3> w;
  std::array<std::array<double, CdrModel::kMaxRoots>, 3> q;
  std::array<int, 3> n{};
  std::array<CdrModel::ChainRoot, CdrModel::kMaxRoots> roots;
  for (std::size_t o = 0; o < 3; ++o) {
    const std::size_t i = fast ? fast->order[o] : o;
    const Vec3 c = P + chains[i].attach;
    const int found = fast ? m.chain_roots_between(static_cast<int>(i), c, fast->theta_lo, fast->theta_hi, roots)
                           : m.chain_roots(static_cast<int>(i), c, roots);
    for (int r = 0; r < found; ++r) {
      const auto& cr = roots[static_cast<std::size_t>(r)];
      if (cr.q < p.q_min || cr.q > p.q_max || cr.theta > p.max_bending) continue;
      const Eigen::Vector2d d = c.head<2>() - cr.q * chains[i].u.head<2>();
      const double dn = d.norm();
      w[i][static_cast<std::size_t>(n[i])] = dn > 1e-12 ? Eigen::Vector2d(cr.theta * d / dn) : Eigen::Vector2d::Zero();
      q[i][static_cast<std::size_t>(n[i])] = cr.q;
      ++n[i];
    }
    if (n[i] == 0) return Cell::outside;
  }
  if (!interference) return Cell::inside;
  // Any combination of feasible roots (working modes) whose tubes keep clear, and, with the structural model,
  // whose translators keep clear of each other and of the guideways, makes the cell feasible.
  const bool structural = p.interference.structural;
  for (int a = 0; a < n[0]; ++a)
    for (int b = 0; b < n[1]; ++b)
      for (int c = 0; c < n[2]; ++c) {
        const std::array<std::size_t, 3> k{static_cast<std::size_t>(a), static_cast<std::size_t>(b),
                                           static_cast<std::size_t>(c)};
        std::array<TubeAxis, 3> ax;
        for (std::size_t i = 0; i < 3; ++i)
          ax[i] = fast ? tube_line(p, chains[i], q[i][k[i]], w[i][k[i]]) : tube_axis(p, chains[i], q[i][k[i]], w[i][k[i]]);
        if (!(tube_clearance(p, ax[0], ax[1]) >= 0.0 && tube_clearance(p, ax[0], ax[2]) >= 0.0 &&
              tube_clearance(p, ax[1], ax[2]) >= 0.0))
          continue;
        if (!structural) return Cell::inside;
        const std::array<double, 3> qs{q[0][k[0]], q[1][k[1]], q[2][k[2]]};
        const std::array<Vec2, 3> ws{w[0][k[0]], w[1][k[1]], w[2][k[2]]};
        if (fast ? structurally_clear(p, chains, qs, ws)
                 : structural_interference(p, chains, qs, ws, P).kind == InterferenceKind::none)
          return Cell::inside;
      }
  return Cell::interferes;
}

}  // namespace

Cell cell_reference(const CdrModel& m, const std::array<Chain, 3>& chains, const Vec3& P, bool interference) {
  if (outside_cheaply(m.description().cdr(), chains, P)) return Cell::outside;
  return evaluate(m, chains, P, interference, nullptr);
}

CellClassifier::CellClassifier(const CdrModel& m, bool interference)
    : m_(m), p_(m.description().cdr()), chains_(chains(p_)), interference_(interference) {
  // As CdrModel computes its chains' 1 / sin(alpha) (one inclination for all: the workspace requires it).
  inv_sin_ = 1.0 / std::sin(p_.chain_inclination[0]);
  h_at_limit_ = m.reach(std::min(p_.max_bending, kPi)).h;
}

void CellClassifier::set_height(double z) {
  // The slider position that bending angle theta needs at this platform height: q sin(alpha) = z + h(theta)
  // (tip height = slider height - h). h falls strictly with theta on (0, pi] (h' = 2L sinc' - D sin < 0), so q
  // falls with theta too, and the angles whose q lies in [q_min, q_max] form one interval.
  const auto& h = m_.grid_h();
  for (std::size_t k = 0; k < q_.size(); ++k) q_[k] = (z + h[k]) * inv_sin_;
  // No angle up to the bending limit within the travel: q(0) below q_min, or q(max bending) beyond q_max.
  empty_ = q_[0] < p_.q_min - kSlack || (z + h_at_limit_) * inv_sin_ > p_.q_max + kSlack;
  // A root within the limits lies in [theta_a, theta_b]: theta_a the last grid angle whose q is still above
  // q_max (or 0), theta_b the first whose q is below q_min or that is past the bending limit (or pi).
  int a = 0, b = CdrModel::kGrid;
  for (int k = 0; k <= CdrModel::kGrid; ++k)
    if (q_[static_cast<std::size_t>(k)] > p_.q_max + kSlack) a = k;
  for (int k = CdrModel::kGrid; k >= 0; --k)
    if (q_[static_cast<std::size_t>(k)] < p_.q_min - kSlack || kPi * k / CdrModel::kGrid >= p_.max_bending) b = k;
  b = std::max(a, b);
  theta_lo_ = kPi * a / CdrModel::kGrid - 1e-12;
  theta_hi_ = kPi * b / CdrModel::kGrid + 1e-12;
  // chain_roots brackets a root by a sign change (or a zero) of its grid values between neighbours k - 1, k, or
  // a pair of roots within [theta_{k-2}, theta_k] by a grid extremum at k - 1. A bracket holding a root in
  // [theta_a, theta_b] has k >= a and k - 2 <= b, so it involves only grid values from index a - 2 to b + 2.
  first_ = std::max(0, a - 2);
  last_ = std::min(CdrModel::kGrid, b + 2);
  // The grid angles that are themselves within the limits, with the slack on the safe side: a root between two
  // of them is within the limits whatever its refined value (refine_root stays inside its bracket).
  sure_from_ = CdrModel::kGrid + 1;
  sure_to_ = -1;
  for (int k = 0; k <= CdrModel::kGrid; ++k) {
    const double q = q_[static_cast<std::size_t>(k)];
    if (q <= p_.q_max - kSlack && q >= p_.q_min + kSlack && kPi * k / CdrModel::kGrid <= p_.max_bending - 1e-12) {
      sure_from_ = std::min(sure_from_, k);
      sure_to_ = k;
    }
  }
}

CellClassifier::Reach CellClassifier::chain_reach(std::size_t i, const Vec3& c) const {
  // chain_roots' grid values F_k = |c_xy - q_k u_xy|^2 - rho_k^2, by the same expression, so the same bits.
  const Eigen::Vector2d uxy = chains_[i].u.head<2>();
  const double c2 = c.head<2>().squaredNorm(), cu = -2.0 * c.head<2>().dot(uxy), u2 = uxy.squaredNorm();
  const auto& rho2 = m_.grid_rho2();
  auto g = [&](int k) {
    const double q = q_[static_cast<std::size_t>(k)];
    return c2 + q * (cu + q * u2) - rho2[static_cast<std::size_t>(k)];
  };
  Reach out = Reach::none;
  // A root bracketed by grid angles k-1, k that both lie within the limits (q_{k-1} <= q_max, q_k >= q_min,
  // theta_k <= the bending limit: sure_from_ .. sure_to_) is within the limits whatever its refined value.
  auto bracket = [&](int k) {
    if (k - 1 >= sure_from_ && k <= sure_to_) return Reach::sure;
    return Reach::maybe;
  };
  double g0 = g(first_), g1 = g0;
  if (g0 == 0.0) out = Reach::maybe;
  for (int k = first_ + 1; k <= last_ && out != Reach::sure; ++k) {
    const double g2 = g(k);
    if (g2 == 0.0 || (g1 != 0.0 && (g1 < 0.0) != (g2 < 0.0))) {
      out = std::max(out, bracket(k));  // a sign change: a root
    } else if (k >= first_ + 2 && (g1 - g0) * (g2 - g1) < 0.0) {
      // An extremum at k - 1: chain_roots looks for a pair of roots near it only when this parabola test
      // (its own, repeated) says the function may cross zero there.
      const double curvature = g0 - 2.0 * g1 + g2;
      const double vertex = g1 - (g2 - g0) * (g2 - g0) / (8.0 * curvature);
      const bool towards_zero = (g1 > 0.0) == (curvature > 0.0);
      if (towards_zero && ((vertex < 0.0) != (g1 < 0.0) || std::abs(vertex) < 0.5 * std::abs(g1))) out = Reach::maybe;
    }
    g0 = g1;
    g1 = g2;
  }
  return out;
}

Cell CellClassifier::operator()(const Vec3& P) const {
  if (empty_ || outside_cheaply(p_, chains_, P)) return Cell::outside;
  Shortcut fast{theta_lo_, theta_hi_, {0, 1, 2}};
  std::size_t doubtful = 0;
  bool sure = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const Reach r = chain_reach(i, P + chains_[i].attach);
    if (r == Reach::none) return Cell::outside;
    sure = sure && r == Reach::sure;
    if (r == Reach::maybe) std::swap(fast.order[doubtful++], fast.order[i]);
  }
  // Every chain has a root within the limits: without interference checks that is all the cell needs.
  if (sure && !interference_) return Cell::inside;
  // Roots past the bending limit are dropped either way, so scanning only up to it (plus a cell) keeps every
  // root that matters: the same brackets, refined the same way. The platform is inside the design cuboid here
  // (outside_cheaply), so the structural checks are structural_interference's without its cuboid test.
  return evaluate(m_, chains_, P, interference_, &fast);
}

}  // namespace contimo::cdr
