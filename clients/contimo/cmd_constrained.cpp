#include "cmd_constrained.hpp"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "contimo/constrained_ik.hpp"
#include "local_solvers.hpp"
#include "format.hpp"

namespace contimo::cli {

void add_constrained_option(CLI::App& ik, ConstrainedCliOptions& o) {
  ik.add_option("--constrained", o.policy,
                "Constrained IK (Ipopt: the daemon worker pool, or this process with --local): 'always' runs Ipopt, 'fallback' only when Newton's answer is out of "
                "reach or limits (default when given without a value)")
      ->expected(0, 1)
      ->default_str("fallback")
      ->check(CLI::IsMember({"always", "fallback", ""}));
  ik.add_option("--min-singularity", o.min_singularity, "Planar: keep the normalised serial measure above this");
  ik.add_flag("--no-interference", o.no_interference, "CDR: drop the tube interference constraint");
}

int run_constrained_ik(Backend& backend, const std::string& robot, const IkRequest& request,
                       const ConstrainedCliOptions& o, bool json, bool local) {
  ConstrainedIkRequest r;
  r.target = request.target;
  r.seed = request.seed;
  r.policy = o.policy == "always" ? ConstrainedPolicy::always : ConstrainedPolicy::fallback;
  r.options.min_singularity = o.min_singularity;
  r.options.interference = !o.no_interference;
  ConstrainedIkResult c;
  double us = 0.0;
  std::string name;
  if (local) {
    const RobotDescription d = backend.describe(robot);
    name = d.name;
    load_local_solvers();
    const auto t0 = std::chrono::steady_clock::now();
    c = local_constrained_ik(d, r);
    us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  } else {
    name = backend.describe(robot).name;  // as --local prints it (and an unknown robot fails the same way)
    c = backend.constrained_ik(robot, r, us);
  }
  if (json) {
    nlohmann::json j = nlohmann::json::parse(solution_json(name, "ik", c.solution, us));
    nlohmann::json active = nlohmann::json::array();
    for (const ActiveConstraint& a : c.active) active.push_back({{"name", a.name}, {"value", a.value}, {"bound", a.bound}});
    j["constrained"] = {{"policy", o.policy == "always" ? "always" : "fallback"}, {"distance_m", c.distance},
                        {"max_violation", c.max_violation}, {"active", active}, {"used_ipopt", c.used_ipopt()},
                        {"ipopt_status", c.ipopt ? c.ipopt->status_name : ""},
                        {"ipopt_iterations", c.ipopt ? c.ipopt->iterations : 0}};
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << solution_text(name, "ik (constrained)", c.solution, us);
    std::cout << "  constrained     distance " << c.distance << " m, largest violation " << c.max_violation
              << ", " << (c.ipopt ? "Ipopt " + c.ipopt->status_name + " in " + std::to_string(c.ipopt->iterations) +
                                             " iterations"
                                       : std::string("Newton's answer (no Ipopt needed)"))
              << "\n";
    for (const ActiveConstraint& a : c.active)
      std::cout << "  active          " << a.name << " = " << a.value << " (bound " << a.bound << ")\n";
  }
  return c.solution.status == Status::ok ? 0 : 1;
}

}  // namespace contimo::cli
