#pragma once
// Internal: the Ipopt TNLP adapter over an NlpProblem. Only ipopt_runner.cpp and its tests include it.

#include <IpTNLP.hpp>

#include "nlp_problem.hpp"

namespace contimo::constrained {

class IpoptNlp final : public Ipopt::TNLP {
 public:
  IpoptNlp(const NlpProblem& problem, const std::vector<double>* x0, const std::vector<double>* zl,
           const std::vector<double>* zu, const std::vector<double>* lambda);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* zl,
                          Ipopt::Number* zu, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* g) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* zl,
                         const Ipopt::Number* zu, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj, const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* cq) override;

  std::vector<double> final_x, final_zl, final_zu, final_lambda;  // the final point
  bool finalized = false;

 private:
  Eigen::VectorXd vec(const Ipopt::Number* v) const { return Eigen::Map<const Eigen::VectorXd>(v, problem_.n()); }
  const NlpProblem& problem_;
  const std::vector<double>*x0_, *zl0_, *zu0_, *lambda0_;
};

}  // namespace contimo::constrained
