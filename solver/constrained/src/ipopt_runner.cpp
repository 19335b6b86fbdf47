#include "ipopt_runner.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <mutex>

#include "ipopt_nlp.hpp"

namespace contimo::constrained {

IpoptNlp::IpoptNlp(const NlpProblem& problem, const std::vector<double>* x0, const std::vector<double>* zl,
                   const std::vector<double>* zu, const std::vector<double>* lambda)
    : problem_(problem), x0_(x0), zl0_(zl), zu0_(zu), lambda0_(lambda) {}

bool IpoptNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                            IndexStyleEnum& style) {
  n = problem_.n();
  m = problem_.m();
  nnz_jac = static_cast<Ipopt::Index>(problem_.structure().size());
  nnz_h = 0;  // limited-memory Hessian
  style = C_STYLE;
  return true;
}

bool IpoptNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                               Ipopt::Number* gl, Ipopt::Number* gu) {
  Eigen::VectorXd a, b, c, d;
  problem_.bounds(a, b, c, d);
  Eigen::Map<Eigen::VectorXd>(xl, n) = a;
  Eigen::Map<Eigen::VectorXd>(xu, n) = b;
  Eigen::Map<Eigen::VectorXd>(gl, m) = c;
  Eigen::Map<Eigen::VectorXd>(gu, m) = d;
  return true;
}

bool IpoptNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* zl,
                                  Ipopt::Number* zu, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) {
    if (x0_) std::copy(x0_->begin(), x0_->end(), x);
    else Eigen::Map<Eigen::VectorXd>(x, n) = problem_.start();
  }
  // Multipliers are only asked for with warm_start_init_point, which is set only when they are given.
  if (init_z) {
    if (!zl0_ || !zu0_) return false;
    std::copy(zl0_->begin(), zl0_->end(), zl);
    std::copy(zu0_->begin(), zu0_->end(), zu);
  }
  if (init_lambda) {
    if (!lambda0_ || static_cast<Ipopt::Index>(lambda0_->size()) != m) return false;
    std::copy(lambda0_->begin(), lambda0_->end(), lambda);
  }
  return true;
}

bool IpoptNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) {
  f = problem_.f(vec(x));
  return std::isfinite(f);
}

bool IpoptNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) {
  const Eigen::VectorXd gr = problem_.grad_f(vec(x));
  Eigen::Map<Eigen::VectorXd>(g, n) = gr;
  return gr.allFinite();
}

bool IpoptNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  const Eigen::VectorXd v = problem_.g(vec(x));
  Eigen::Map<Eigen::VectorXd>(g, m) = v;
  return v.allFinite();
}

bool IpoptNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                          Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) {
  const auto& s = problem_.structure();
  if (!values) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      rows[k] = s[k].first;
      cols[k] = s[k].second;
    }
    return true;
  }
  const Eigen::MatrixXd J = problem_.jac(vec(x));
  for (std::size_t k = 0; k < s.size(); ++k) values[k] = J(s[k].first, s[k].second);
  return J.allFinite();
}

void IpoptNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* xs,
                                 const Ipopt::Number* zl, const Ipopt::Number* zu, Ipopt::Index m,
                                 const Ipopt::Number*, const Ipopt::Number* lam, Ipopt::Number,
                                 const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  final_x.assign(xs, xs + n);
  final_zl.assign(zl, zl + n);
  final_zu.assign(zu, zu + n);
  final_lambda.assign(lam, lam + m);
  finalized = true;
}

namespace {

std::mutex& ipopt_lock() {
  static std::mutex m;
  return m;
}

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

}  // namespace

IpoptOutcome run_ipopt(const NlpProblem& problem, const IpoptSettings& settings, const WarmStart* warm) {
  const auto n = static_cast<std::size_t>(problem.n()), m = static_cast<std::size_t>(problem.m());
  const bool use_warm = warm && warm->x.size() == n && warm->z_lower.size() == n && warm->z_upper.size() == n &&
                        warm->lambda.size() == m;
  std::lock_guard<std::mutex> lock(ipopt_lock());
  Ipopt::SmartPtr<IpoptNlp> nlp = new IpoptNlp(problem, use_warm ? &warm->x : nullptr, use_warm ? &warm->z_lower : nullptr,
                                               use_warm ? &warm->z_upper : nullptr, use_warm ? &warm->lambda : nullptr);
  // One application per process, reused: building one registers every Ipopt option, a large part of the
  // fixed cost per solve. Every option that a solve may change is set again on each call.
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  static bool initialized = false;
  if (!Ipopt::IsValid(app)) app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetIntegerValue("max_iter", settings.max_iterations);
  o.SetNumericValue("tol", settings.tolerance);
  o.SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  o.SetNumericValue("acceptable_constr_viol_tol", settings.constraint_tolerance);
  o.SetNumericValue("bound_relax_factor", 0.0);  // the answer must satisfy the bounds exactly, not to 1e-8
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetStringValue("warm_start_init_point", use_warm ? "yes" : "no");
  o.SetNumericValue("warm_start_bound_push", use_warm ? 1e-9 : 1e-3);
  o.SetNumericValue("warm_start_mult_bound_push", use_warm ? 1e-9 : 1e-3);
  o.SetNumericValue("mu_init", use_warm ? 1e-6 : 0.1);
  IpoptOutcome out;
  out.warm_started = use_warm;
  // An empty file name: never read ./ipopt.opt from the working directory.
  if (!initialized && app->Initialize("") != Ipopt::Solve_Succeeded) {
    out.status_name = "Initialize_Failed";
    return out;
  }
  initialized = true;
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  out.status = static_cast<int>(st);
  out.status_name = status_name(st);
  out.success = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    out.iterations = stats->IterationCount();
  if (nlp->finalized) {
    out.x = Eigen::Map<const Eigen::VectorXd>(nlp->final_x.data(), problem.n());
    out.warm = {nlp->final_x, nlp->final_zl, nlp->final_zu, nlp->final_lambda};
  }
  return out;
}

}  // namespace contimo::constrained
