#include "contimo/constrained_ik.hpp"

#include <cmath>
#include <sstream>

#include "cdr_geometry.hpp"
#include "formulations.hpp"
#include "ipopt_runner.hpp"

namespace contimo {
namespace {

using constrained::NlpProblem;
using Eigen::VectorXd;

constexpr double kActiveSlack = 1e-6;  // a constraint this close to its bound [m or rad] is reported active

std::string vec_str(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

bool finite(const Vec3& v) { return v.allFinite(); }

double pose_distance(const RobotModel& m, const Vec3& pose, const Vec3& target) {
  if (m.type() == RobotType::cdr) return (pose - target).norm();
  const double rp = m.description().planar().mean(&PlanarChain::joint_radius);
  return Vec3(pose.x() - target.x(), pose.y() - target.y(), rp * (pose.z() - target.z())).norm();
}

// Largest violation of the problem's bounds and constraints at x, and the constraints at their bounds.
double violations(const NlpProblem& p, const VectorXd& x, std::vector<ActiveConstraint>* active) {
  VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  const VectorXd g = p.g(x);
  double worst = 0.0;
  auto check = [&](double v, double lo, double hi, const std::string& name, bool equality) {
    worst = std::max({worst, lo - v, v - hi});
    if (!active || equality) return;
    if (lo > -1e19 && v - lo < kActiveSlack) active->push_back({name + " lower", v, lo});
    else if (hi < 1e19 && hi - v < kActiveSlack) active->push_back({name + " upper", v, hi});
  };
  for (int j = 0; j < p.n(); ++j) check(x(j), xl(j), xu(j), p.variable_name(j), false);
  for (int i = 0; i < p.m(); ++i) check(g(i), gl(i), gu(i), p.constraint_name(i), gl(i) == gu(i));
  if (active)
    for (ActiveConstraint& a : *active) {
      // Interference lower bound is the only one-sided "at least" constraint; name it without "lower".
      if (a.name.rfind("interference", 0) == 0) a.name = a.name.substr(0, a.name.size() - 6);
      // Bending of the CDR is constrained as |w|^2: report the angle itself.
      if (a.name.rfind("bending", 0) == 0 && p.n() == 12) {
        a.value = std::sqrt(std::max(a.value, 0.0));
        a.bound = std::sqrt(a.bound);
        a.name = a.name.substr(0, a.name.size() - 6);
      }
    }
  return worst;
}

// Constraints the NLP has beyond the Newton solver's limits, checked at a Newton solution.
bool extra_constraints_hold(const RobotModel& m, const Solution& s, const ConstrainedOptions& o) {
  if (m.type() == RobotType::cdr && o.interference && tube_clearance(m, s).minCoeff() < 0.0) return false;
  if (o.interference && structural_interference(m, s).interferes()) return false;
  // Same measure as the NLP: the smallest normalised |B_ii|.
  return !(o.min_singularity > 0.0) || s.singularity.min_b >= o.min_singularity;
}

// A consistent configuration to start Ipopt from: FK of the actuation clamped into its range.
std::optional<Solution> start_configuration(const RobotModel& m, const Vec3& actuation, const Vec3& pose_guess) {
  const bool cdr = m.type() == RobotType::cdr;
  const double lo = cdr ? m.description().cdr().q_min : m.description().planar().actuator.min;
  const double hi = cdr ? m.description().cdr().q_max : m.description().planar().actuator.max;
  FkRequest fk;
  fk.input = actuation.cwiseMax(lo).cwiseMin(hi);
  fk.seed = pose_guess;
  Solution s = m.fk(fk);
  if (s.status == Status::ok || s.status == Status::limit_violation) return s;
  if (cdr) {
    fk.input = Vec3::Constant(0.5 * (lo + hi));  // home: mid-range actuation
    fk.seed.reset();
    s = m.fk(fk);
  } else {
    // Planar home: the centred pose (zero tendon displacement has no assembly with the shipped geometry).
    s = m.ik(IkRequest{Vec3::Zero(), std::nullopt});
  }
  if (s.status == Status::ok || s.status == Status::limit_violation) return s;
  return std::nullopt;
}

}  // namespace

ConstrainedIk::ConstrainedIk(const RobotModel& model) : model_(model) {}

ConstrainedIkResult ConstrainedIk::solve(const ConstrainedIkRequest& r) const {
  ConstrainedIkResult out;
  Solution& sol = out.solution;
  sol.robot = model_.type();
  const ConstrainedOptions& o = r.options;
  if (!finite(r.target) || (r.seed && !finite(*r.seed)) || !(o.tolerance > 0.0) || !(o.seed_weight >= 0.0) ||
      !(o.min_singularity >= 0.0 && o.min_singularity < 1.0) || o.max_iterations <= 0) {
    sol.status = Status::invalid_request;
    sol.message = "constrained IK needs a finite target and seed, tolerance > 0, seed_weight >= 0, "
                  "min_singularity in [0, 1) and max_iterations > 0";
    return out;
  }
  if (model_.type() == RobotType::cdr && !model_.description().cdr().uniform_guideways()) {
    // The NLP's guideways have one inclination and no slider offsets (cdr_geometry.hpp).
    sol.status = Status::invalid_request;
    sol.message = "constrained IK needs one guideway inclination and no slider offsets; this robot file gives them "
                  "per chain (a calibrated CDR)";
    return out;
  }
  const Solution newton = model_.ik(IkRequest{r.target, r.seed});
  if (r.policy == ConstrainedPolicy::fallback && newton.status == Status::ok &&
      extra_constraints_hold(model_, newton, o)) {
    out.solution = newton;
    return out;
  }

  // Start: the previous constrained solution if given, else Newton's actuation (or the seed) made feasible.
  const bool newton_has_q = newton.status == Status::ok || newton.status == Status::limit_violation;
  const Vec3 q0 = newton_has_q ? newton.actuation : r.seed.value_or(Vec3::Constant(1e9));
  std::optional<Solution> start = start_configuration(model_, q0, newton_has_q ? newton.pose : r.target);
  if (!start) {
    sol.status = Status::not_converged;
    sol.message = "no start configuration: forward kinematics failed even at mid-range actuation";
    return out;
  }
  const bool cdr = model_.type() == RobotType::cdr;
  const VectorXd x0 = cdr ? constrained::cdr_start(*start) : constrained::planar_start(*start);
  std::unique_ptr<NlpProblem> problem = cdr ? constrained::make_cdr_problem(model_.description().cdr(), r, x0)
                                            : constrained::make_planar_problem(model_, r, x0);
  constrained::IpoptSettings settings;
  settings.max_iterations = o.max_iterations;
  // Ipopt's warm start (the previous answer's primal-dual point, started with a small barrier parameter) is left
  // out when Newton reached the target: the cold start is then the target's own configuration, and a primal-dual
  // point from another target's answer costs more iterations than it saves. CDR solves of random reachable
  // targets (policy always) took 29.5 ms p50 warm against 11.9 ms cold that way (contimo-load --mix
  // constrained=1 --in-process, same run). Beyond reach, the previous answer on the boundary is the better start.
  const WarmStart* warm = r.warm_start.empty() || newton.status == Status::ok ? nullptr : &r.warm_start;
  const constrained::IpoptOutcome ip = constrained::run_ipopt(*problem, settings, warm);
  out.ipopt = IpoptDetails{ip.status, ip.status_name, ip.iterations, ip.warm_started};
  if (ip.x.size() != problem->n() || !ip.x.allFinite()) {
    sol.status = Status::not_converged;
    sol.message = "Ipopt returned no point (" + ip.status_name + ")";
    return out;
  }
  out.warm_start = ip.warm;
  out.max_violation = violations(*problem, ip.x, &out.active);

  // Report the configuration through FK of the answer's actuation, so every field is consistent with it.
  FkRequest fk;
  fk.input = ip.x.segment<3>(3);
  if (!cdr) fk.input = ip.x.tail<3>();
  fk.seed = Vec3(ip.x.head<3>());
  Solution s = model_.fk(fk);
  if (s.status != Status::ok && s.status != Status::limit_violation) {
    sol.status = Status::not_converged;
    sol.message = "forward kinematics of the constrained answer failed: " + s.message;
    return out;
  }
  s.seed_source = r.seed ? SeedSource::request : SeedSource::default_seed;
  s.limit = LimitInfo{};
  s.iterations = ip.iterations;
  out.distance = pose_distance(model_, s.pose, r.target);
  // No limit active yet out of reach: the chains' reach itself bounds the pose (a serial singularity, det B = 0).
  if (out.active.empty() && s.singularity.min_b < 1e-3)
    out.active.push_back({"reach (serial singularity)", s.singularity.min_b, 0.0});
  const bool feasible = out.max_violation <= 1e-8;
  // The NLP keeps the tubes clear but does not model the structural interferences (CDR-INTERFERENCE.md):
  // they are checked here, and an answer that hits one is refused by name.
  const StructuralInterference hit = o.interference ? structural_interference(model_, s) : StructuralInterference{};
  if (hit.interferes()) {
    s.status = Status::limit_violation;
    s.message = "the constrained answer interferes: " + hit.message();
    out.active.push_back({"interference " + hit.kind, hit.clearance, 0.0});
  } else if (feasible && out.distance <= o.tolerance) {
    s.status = Status::ok;
    s.message.clear();
  } else if (feasible && ip.success) {
    s.status = Status::nearest_feasible;
    std::ostringstream m;
    m << "target " << vec_str(r.target) << " is out of reach within the limits; the nearest feasible pose is "
      << out.distance << " m away";
    if (!out.active.empty()) {
      m << " (active:";
      for (const ActiveConstraint& a : out.active) m << " " << a.name << ";";
      m.seekp(-1, std::ios_base::end);
      m << ")";
    }
    s.message = m.str();
  } else {
    s.status = Status::not_converged;
    std::ostringstream m;
    m << "constrained IK did not converge (" << ip.status_name << ", largest violation " << out.max_violation << ")";
    s.message = m.str();
  }
  out.solution = std::move(s);
  return out;
}

}  // namespace contimo
