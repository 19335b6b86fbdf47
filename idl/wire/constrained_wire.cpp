#include "contimo_wire/constrained_wire.hpp"

#include <cmath>

#include "contimo_wire/wire.hpp"

namespace contimo::wire {

bool wants_constrained(const contimo_msgs::Request& r) {
  return r.op() == contimo_msgs::OP_IK && !r.constrained().empty() &&
         r.constrained()[0].policy() != contimo_msgs::IK_NEWTON;
}

std::optional<std::string> validate_constrained(const contimo_msgs::Request& r) {
  if (r.constrained().empty()) return std::nullopt;
  if (r.op() != contimo_msgs::OP_IK) return std::string(to_string(r.op())) + ": a constrained section is for ik only";
  const contimo_msgs::ConstrainedSpec& c = r.constrained()[0];
  if (c.policy() < contimo_msgs::IK_NEWTON || c.policy() > contimo_msgs::IK_CONSTRAINED_ALWAYS)
    return "ik: constrained policy " + std::to_string(c.policy()) +
           " is none of 0 (newton), 1 (fallback), 2 (always)";
  if (!std::isfinite(c.min_singularity()) || c.min_singularity() < 0.0 || c.min_singularity() >= 1.0)
    return "ik: constrained min_singularity must be finite and in [0, 1)";
  if (!c.fault().empty()) {
    bool known = false;
    for (const char* f : known_faults) known = known || c.fault() == f;
    if (!known) return "ik: unknown fault '" + c.fault().substr(0, 32) + "' (crash, hang, exit0, garbage)";
  }
  return std::nullopt;
}

ConstrainedIkRequest to_constrained(const contimo_msgs::Request& r) {
  const IkRequest ik = to_ik(r);
  ConstrainedIkRequest q;
  q.target = ik.target;
  q.seed = ik.seed;
  if (r.constrained().empty()) return q;
  const contimo_msgs::ConstrainedSpec& c = r.constrained()[0];
  q.policy = c.policy() == contimo_msgs::IK_CONSTRAINED_ALWAYS ? ConstrainedPolicy::always : ConstrainedPolicy::fallback;
  q.options.min_singularity = c.min_singularity();
  q.options.interference = !c.interference_off();
  return q;
}

std::string constrained_fault(const contimo_msgs::Request& r) {
  return r.constrained().empty() ? std::string() : r.constrained()[0].fault();
}

void fill_constrained(const ConstrainedIkRequest& in, contimo_msgs::Request& out) {
  fill_ik(IkRequest{in.target, in.seed}, out);
  contimo_msgs::ConstrainedSpec c;
  c.policy(in.policy == ConstrainedPolicy::always ? contimo_msgs::IK_CONSTRAINED_ALWAYS
                                                  : contimo_msgs::IK_CONSTRAINED_FALLBACK);
  c.min_singularity(in.options.min_singularity);
  c.interference_off(!in.options.interference);
  out.constrained({c});
}

void fill_reply(const ConstrainedIkResult& in, contimo_msgs::Reply& out) {
  fill_reply(in.solution, out);
  contimo_msgs::ConstrainedResultMsg m;
  m.distance(in.distance);
  m.max_violation(in.max_violation);
  // The IDL bounds the list at 32 (a robot has far fewer constraints; keep the first ones if ever more).
  for (const ActiveConstraint& a : in.active) {
    if (m.active().size() >= 32) break;
    contimo_msgs::ActiveConstraintMsg am;
    am.name(a.name);
    am.value(a.value);
    am.bound(a.bound);
    m.active().push_back(am);
  }
  m.used_ipopt(in.used_ipopt());
  m.ipopt_status(in.ipopt ? in.ipopt->status_name : "");
  m.ipopt_iterations(in.ipopt ? in.ipopt->iterations : 0);
  out.constrained({m});
}

ConstrainedIkResult to_constrained_result(const contimo_msgs::Reply& r) {
  ConstrainedIkResult out;
  out.solution = to_solution(r);
  if (r.constrained().empty()) return out;
  const contimo_msgs::ConstrainedResultMsg& m = r.constrained()[0];
  out.distance = m.distance();
  out.max_violation = m.max_violation();
  for (const auto& a : m.active()) out.active.push_back({a.name(), a.value(), a.bound()});
  // The wire carries Ipopt's status by name only (the number is Ipopt's, of no use to a client).
  if (m.used_ipopt()) out.ipopt = IpoptDetails{0, m.ipopt_status(), m.ipopt_iterations()};
  return out;
}

}  // namespace contimo::wire
